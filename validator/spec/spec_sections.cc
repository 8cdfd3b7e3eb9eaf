// The spec's optional sections — conventions, tolerance, accepted variants, host, points — each
// read by one function with the same positions and messages as the rest of the loader.
#include "spec/internal/spec_sections.h"

#include <algorithm>
#include <regex>
#include <tuple>

namespace fiatlux::spec {
namespace {

using nlohmann::json;

const std::vector<std::string> kAcceptedVariantIds = {
    "specular_gated_by_ndotl",  // specular only where n·l > 0 (the textbook form)
    "reflect_by_hand",          // r = 2(n·l)n − l instead of reflect(−l, n): the same function
    "cone_test_on_cosines",     // cos(angle) ≥ cos(cutoff) instead of acos: the same test
};

bool is_c_identifier(const std::string& s) {
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}

}  // namespace

// Which members a light needs depends on the conventions (spec.cc, required_members): when a
// member is missing or unknown because of one, the hint says which.
std::string convention_reason(const Conventions& c, const std::string& message) {
  auto about = [&](const char* key) {
    return message.find(std::string("key \"") + key + "\"") != std::string::npos;
  };
  const bool quadratic = c.attenuation_law == model::AttenuationLaw::kQuadratic;
  const bool none = c.attenuation_law == model::AttenuationLaw::kNone;
  if (none && (about("attenuation") || about("constant") || about("linear") || about("quadratic")))
    return "the light's \"attenuation\": \"none\" law has no attenuation members";
  if (about("ambient") && c.global_ambient)
    return "with \"ambient\": \"global\" in the conventions the lights have no ambient "
           "member: the top-level \"global_ambient\" uniform holds it";
  if (about("attenuation") && quadratic)
    return "the conventions' \"attenuation\": \"quadratic\" law takes \"constant\", "
           "\"linear\" and \"quadratic\" instead of \"attenuation\"";
  if ((about("constant") || about("linear") || about("quadratic")) && !quadratic)
    return "\"constant\", \"linear\" and \"quadratic\" belong to the conventions' "
           "\"attenuation\": \"quadratic\"";
  if (about("outer_cutoff"))
    return c.smooth_cone ? "the conventions' \"cone\": \"smooth\" needs the outer cutoff"
                         : "an outer cutoff belongs to the conventions' \"cone\": \"smooth\"";
  return "";
}

namespace {

const std::vector<std::string>& convention_keys() {
  static const std::vector<std::string> k = {"directional_dir",
                                             "spot_dir",
                                             "cutoff_units",
                                             "cutoff",
                                             "cone",
                                             "attenuation",
                                             "ambient_attenuated",
                                             "ambient_cut_by_cone",
                                             "final_clamp",
                                             "light_space",
                                             "specular",
                                             "ambient"};
  return k;
}

// Reads the keys of a conventions object that are present into `c` (the keys checked already).
Status read_conventions(const SpecReader& r, const json& j, const std::string& ptr,
                        Conventions& c) {
  auto choice = [&](const char* key, std::vector<std::string> choices, auto&& apply) -> Status {
    if (!j.contains(key)) return ok_status();
    auto v = r.get_choice(j, ptr, key, choices);
    if (!v) return v.error();
    apply(*v);
    return ok_status();
  };
  if (auto s =
          choice("directional_dir", {"toward_scene", "toward_light"},
                 [&](const std::string& v) { c.dir_light_dir_toward_scene = v == "toward_scene"; });
      !s)
    return s;
  if (auto s = choice("spot_dir", {"away_from_light"}, [&](const std::string&) {}); !s) return s;
  if (auto s = choice("cutoff_units", {"radians", "degrees", "cosine"},
                      [&](const std::string& v) { c.cutoff_units = *parse_cutoff_units(v); });
      !s)
    return s;
  if (auto s = choice("cone", {"hard", "smooth"},
                      [&](const std::string& v) { c.smooth_cone = v == "smooth"; });
      !s)
    return s;
  if (auto s = choice("light_space", {"world", "view"},
                      [&](const std::string& v) { c.lights_in_view_space = v == "view"; });
      !s)
    return s;
  if (auto s = choice("specular", {"phong", "blinn_phong"},
                      [&](const std::string& v) { c.blinn_phong = v == "blinn_phong"; });
      !s)
    return s;
  if (auto s = choice("ambient", {"per_light", "global"},
                      [&](const std::string& v) { c.global_ambient = v == "global"; });
      !s)
    return s;
  if (auto s = choice("cutoff", {"half_angle"}, [&](const std::string&) {}); !s) return s;
  if (auto s = choice("attenuation", attenuation_law_names(),
                      [&](const std::string& v) { c.set_attenuation(*parse_attenuation_law(v)); });
      !s)
    return s;
  if (auto s = choice("final_clamp", {"allowed", "forbidden"},
                      [&](const std::string& v) { c.final_clamp_allowed = v == "allowed"; });
      !s)
    return s;
  for (auto [key, dest] : {std::pair{"ambient_attenuated", &c.ambient_attenuated},
                           std::pair{"ambient_cut_by_cone", &c.ambient_cut_by_cone}}) {
    if (!j.contains(key)) continue;
    auto b = r.get_bool(j, ptr, key);
    if (!b) return b.error();
    *dest = *b;
  }
  return ok_status();
}

}  // namespace

Status load_conventions(const SpecReader& r, const json& j, const std::string& ptr, Spec& spec) {
  if (auto s = r.check_keys(j, ptr, convention_keys(), {}); !s) return s;
  return read_conventions(r, j, ptr, spec.conventions);
}

const std::vector<std::string>& light_convention_keys(LightKind kind) {
  static const std::vector<std::string> none,
      point = {"attenuation", "ambient_attenuated"},
      spot = {"attenuation", "ambient_attenuated", "cone", "cutoff_units", "ambient_cut_by_cone"};
  return kind == LightKind::Spot ? spot : kind == LightKind::Point ? point : none;
}

Status load_light_conventions(const SpecReader& r, const json& j, const std::string& ptr,
                              const Spec& spec, Light& light) {
  const auto& allowed = light_convention_keys(light.kind);
  if (allowed.empty())
    return r.error_at(ptr, "a directional light has no conventions of its own",
                      "a directional light is neither attenuated nor cut by a cone: set the "
                      "spec-wide \"conventions\" instead");
  if (auto s = r.expect_object(j, ptr); !s) return s;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& all = convention_keys();
    const bool spec_wide = std::find(all.begin(), all.end(), it.key()) != all.end();
    if (!spec_wide || std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end())
      continue;
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    return make_error(ErrorKind::Input,
                      "\"" + it.key() + "\" is one convention for every light, not a " +
                          light_kind_name(light.kind) + " light's own",
                      r.key_location(SpecReader::child(ptr, it.key())),
                      "set it in the spec-wide \"conventions\"; a " +
                          std::string(light_kind_name(light.kind)) + " light's own may set " +
                          list);
  }
  if (auto s = r.check_keys(j, ptr, allowed, {}); !s) return s;
  Conventions c = spec.conventions;
  if (auto s = read_conventions(r, j, ptr, c); !s) return s;
  for (auto it = j.begin(); it != j.end(); ++it) light.own_conventions.push_back(it.key());
  light.conventions = c;
  return ok_status();
}

Status load_tolerance(const SpecReader& r, const json& j, const std::string& ptr, Spec& spec) {
  if (auto s = r.check_keys(j, ptr, {"safety_factor", "absolute_floor", "acos_floor_rad"}, {}); !s)
    return s;
  auto& t = spec.tolerance;
  for (auto [key, dest, lo, hi] : {std::tuple{"safety_factor", &t.safety_factor, 1.0, 1000.0},
                                   std::tuple{"absolute_floor", &t.absolute_floor, 0.0, 0.1},
                                   std::tuple{"acos_floor_rad", &t.acos_floor_rad, 0.0, 0.1}}) {
    if (!j.contains(key)) continue;
    auto v = r.get_number(j, ptr, key, lo, hi);
    if (!v) return v.error();
    *dest = *v;
  }
  return ok_status();
}

Status load_variants(const SpecReader& r, const json& j, const std::string& ptr, Spec& spec) {
  if (!j.is_array()) return r.error_at(ptr, "\"accepted_variants\" must be an array of ids");
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string ip = ptr + "/" + std::to_string(i);
    if (!j[i].is_string() || std::find(kAcceptedVariantIds.begin(), kAcceptedVariantIds.end(),
                                       j[i]) == kAcceptedVariantIds.end()) {
      std::string list;
      for (const auto& v : kAcceptedVariantIds) list += (list.empty() ? "" : ", ") + v;
      return r.error_at(ip, "unknown accepted variant " + j[i].dump(), "known: " + list);
    }
    spec.accepted_variants.push_back(j[i].get<std::string>());
  }
  return ok_status();
}

// "host": {"uniform_setters": ["setVec3", ...]}: the wrappers `lint --host` reads names from.
Status load_host(const SpecReader& r, const json& j, const std::string& ptr, Spec& spec) {
  if (auto s = r.check_keys(j, ptr, {"uniform_setters"}, {}); !s) return s;
  if (!j.contains("uniform_setters")) return ok_status();
  const std::string sp = SpecReader::child(ptr, "uniform_setters");
  const auto& list = j.at("uniform_setters");
  if (!list.is_array()) return r.error_at(sp, "\"uniform_setters\" must be an array of names");
  spec.host.uniform_setters.clear();
  for (size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_string() || !is_c_identifier(list[i].get<std::string>()))
      return r.error_at(sp + "/" + std::to_string(i), "a uniform setter is a C++ function name",
                        "for example \"setVec3\" (no class, no parentheses)");
    spec.host.uniform_setters.push_back(list[i].get<std::string>());
  }
  return ok_status();
}

// "points": {"diffuse": 2, ...}: a weight ≥ 0 per term id, for the graders' formats.
Status load_points(const SpecReader& r, const json& j, const std::string& ptr, Spec& spec) {
  if (auto s = r.check_keys(j, ptr, scored_term_ids(), {}); !s) return s;
  for (const auto& id : scored_term_ids()) {
    if (!j.contains(id)) continue;
    auto v = r.get_number(j, ptr, id, 0.0, 1000.0);
    if (!v) return v.error();
    spec.points[id] = *v;
  }
  return ok_status();
}

// "scoring": "per_mistake" | "per_term", "partial": "none" | "samples", "partial_round_to": a
// step > 0, "partial_rounding": "down" | "nearest" | "up" (report/score.h).
Status load_scoring(const SpecReader& r, const json& root, Spec& spec) {
  if (root.contains("scoring")) {
    auto v = r.get_choice(root, "", "scoring", {"per_mistake", "per_term"});
    if (!v) return v.error();
    spec.scoring.mode = *v;
  }
  if (root.contains("partial")) {
    auto v = r.get_choice(root, "", "partial", {"none", "samples"});
    if (!v) return v.error();
    spec.scoring.partial = *v;
  }
  if (root.contains("partial_round_to")) {
    auto v = r.get_number(root, "", "partial_round_to", 0.0, 1000.0);
    if (!v) return v.error();
    if (*v <= 0)
      return r.error_at("/partial_round_to", "\"partial_round_to\" must be above 0",
                        "for example 0.01 (hundredths of a point) or 0.5");
    spec.scoring.round_to = *v;
  }
  if (root.contains("partial_rounding")) {
    auto v = r.get_choice(root, "", "partial_rounding", {"down", "nearest", "up"});
    if (!v) return v.error();
    spec.scoring.rounding = *v;
  }
  const bool rounding_given =
      root.contains("partial_round_to") || root.contains("partial_rounding");
  if (rounding_given && spec.scoring.partial != "samples")
    return r.error_at(root.contains("partial_round_to") ? "/partial_round_to" : "/partial_rounding",
                      "partial credit's rounding needs \"partial\": \"samples\"",
                      "add \"partial\": \"samples\", or remove the rounding");
  return ok_status();
}

Status load_set(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                std::vector<FixedUniform>& out) {
  if (auto s = r.expect_object(j, ptr); !s) return s;
  static const std::regex identifier(
      "[A-Za-z_][A-Za-z0-9_]*(\\[[0-9]+\\])?(\\.[A-Za-z_][A-Za-z0-9_]*)*");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (SpecReader::is_note_key(it.key())) continue;
    const std::string vp = SpecReader::child(ptr, it.key());
    FixedUniform f;
    f.name = it.key();
    f.where = r.key_location(vp);
    if (!std::regex_match(f.name, identifier))
      return r.error_at(vp, "\"" + f.name + "\" is not a uniform name",
                        "a GLSL identifier, as the shaders declare it");
    const auto& v = it.value();
    if (v.is_boolean()) {
      f.boolean = true;
      f.value = {v.get<bool>() ? 1.0 : 0.0};
    } else if (v.is_number()) {
      f.value = {v.get<double>()};
    } else if (v.is_array() && !v.empty() && v.size() <= 4 &&
               std::all_of(v.begin(), v.end(),
                           [](const nlohmann::json& x) { return x.is_number(); })) {
      for (const auto& x : v) f.value.push_back(x.get<double>());
    } else {
      return r.error_at(vp, "a fixed uniform's value is a number, a bool or up to 4 numbers",
                        "for example \"mode\": 3, \"useTexture\": false or \"tint\": [1, 1, 1]");
    }
    out.push_back(std::move(f));
  }
  return ok_status();
}

}  // namespace fiatlux::spec
