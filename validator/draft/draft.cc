// Maps a reflected reference solution onto the model's semantics (draft.h).
#include "draft/draft.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <regex>

#include "draft/internal/flat.h"
#include "draft/internal/reflected.h"
#include "draft/internal/spec_writer.h"
#include "draft/internal/source_hints.h"
#include "spec/spec.h"

namespace fiatlux::draft {
namespace {

using namespace detail;

using nlohmann::ordered_json;
using spec::GlslType;
using spec::LightKind;

ordered_json conventions_like(const std::string& like) {
  ordered_json c;
  if (like == "learnopengl") {
    c["directional_dir"] = "toward_scene";
    c["spot_dir"] = "away_from_light";
    c["cutoff_units"] = "cosine";
    c["cone"] = "smooth";
    c["attenuation"] = "quadratic";
    c["ambient_attenuated"] = true;
    c["ambient_cut_by_cone"] = true;
    c["specular"] = "phong";
    c["light_space"] = "world";
    c["final_clamp"] = "allowed";
  } else {  // cse167: the slides'
    c["directional_dir"] = "toward_scene";
    c["spot_dir"] = "away_from_light";
    c["cutoff_units"] = "radians";
    c["cutoff"] = "half_angle";
    c["attenuation"] = "inverse_c_d2";
    c["ambient_attenuated"] = false;
    c["ambient_cut_by_cone"] = false;
    c["final_clamp"] = "allowed";
  }
  return c;
}

spec::Conventions to_conventions(const ordered_json& c) {
  spec::Conventions out;
  out.dir_light_dir_toward_scene = c.value("directional_dir", "toward_scene") == "toward_scene";
  out.cutoff_units = spec::parse_cutoff_units(c.value("cutoff_units", "radians"))
                         .value_or(spec::CutoffUnits::kRadians);
  out.smooth_cone = c.value("cone", "hard") == "smooth";
  out.set_attenuation(spec::parse_attenuation_law(c.value("attenuation", "inverse_c_d2"))
                          .value_or(model::AttenuationLaw::kInverseCD2));
  out.ambient_attenuated = c.value("ambient_attenuated", false);
  out.ambient_cut_by_cone = c.value("ambient_cut_by_cone", false);
  out.lights_in_view_space = c.value("light_space", "world") == "view";
  out.blinn_phong = c.value("specular", "phong") == "blinn_phong";
  out.global_ambient = c.value("ambient", "per_light") == "global";
  return out;
}

bool flat(const ordered_json& j) {
  if (j.is_object() || j.is_array()) {
    for (const auto& v : j)
      if (v.is_object() || v.is_array()) return false;
  }
  return true;
}

void format(const ordered_json& j, int indent, std::string& out) {
  if (j.is_array() && flat(j)) {
    out += "[";
    bool first = true;
    for (const auto& v : j) out += (first ? "" : ", ") + v.dump(), first = false;
    out += "]";
    return;
  }
  if (j.is_object() && flat(j) && !j.empty() && indent > 0) {
    std::string line = "{ ";
    bool first = true;
    for (const auto& [k, v] : j.items())
      line += (first ? "" : ", ") + ordered_json(k).dump() + ": " + v.dump(), first = false;
    line += " }";
    if (line.size() + static_cast<size_t>(indent) <= 96) {
      out += line;
      return;
    }
  }
  if (!j.is_object() && !j.is_array()) {
    out += j.dump();
    return;
  }
  if (j.empty()) {
    out += j.is_object() ? "{}" : "[]";
    return;
  }
  const std::string pad(static_cast<size_t>(indent + 2), ' ');
  out += j.is_object() ? "{\n" : "[\n";
  size_t i = 0;
  for (const auto& [k, v] : j.items()) {
    out += pad;
    if (j.is_object()) out += ordered_json(k).dump() + ": ";
    format(v, indent + 2, out);
    out += ++i < j.size() ? ",\n" : "\n";
  }
  out += std::string(static_cast<size_t>(indent), ' ') + (j.is_object() ? "}" : "]");
}

}  // namespace

std::string format_spec(const nlohmann::ordered_json& spec) {
  std::string out;
  format(spec, 0, out);
  return out + "\n";
}

std::string normalize_name(const std::string& name) {
  std::string n = name;
  auto strip_prefix = [&](const std::string& p) {
    if (n.size() > p.size() + 0 && n.compare(0, p.size(), p) == 0) {
      const char next = n[p.size()];
      if (p.back() == '_' || std::isupper(static_cast<unsigned char>(next))) {
        n = n.substr(p.size());
        return true;
      }
    }
    return false;
  };
  for (const char* p : {"u_", "a_", "in_", "v_", "i_"}) strip_prefix(p);
  for (const char* p : {"u", "a", "in", "i"}) {
    if (n.size() > 2 && strip_prefix(p)) break;
  }
  n = lower(n);
  n.erase(std::remove(n.begin(), n.end(), '_'), n.end());
  for (const char* suffix : {"matrix", "mtx", "mat"}) {
    const std::string s = suffix;
    if (n.size() > s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0 && n != "format") {
      n = n.substr(0, n.size() - s.size());
      break;
    }
  }
  return n;
}

namespace {

// A struct uniform that is no light: the material when it looks like one (the first such),
// otherwise noted with the reason.
void take_material_or_note(DraftState& d, Group& g, const MemberMap& mm) {
  const std::string nn = lower(g.name);
  const bool material_like = mm.by_semantic.count("shininess") || contains(nn, "material") ||
                             contains(nn, "mtl") || normalize_name(g.name) == "mat";
  if (material_like && !d.material) {
    d.material = &g;
    d.material_map = mm;
  } else {
    d.not_light_reason[&g] =
        material_like
            ? "a second material: the model has one (the material is '" + d.material->name + "')"
            : "a struct with no position, direction or cutoff member is no "
              "light, and without a shininess it is no material";
  }
}

// A spot-like struct with an int member named like a kind (`type`, `kind`, `lightType`) holds
// every kind (`uniform Light light;`): one light per kind, each saying its kind by that member.
// The values are those the fragment shader compares the member with, in order, for directional,
// point and spot (0, 1, 2 when it compares with fewer); a guess the check settles.
bool typed_light(DraftState& d, Group& g, const MemberMap& lm) {
  const Member* sel = nullptr;
  for (const auto& m : g.members) {
    const std::string n = normalize_name(m.name);
    if (m.type.name == "int" && m.type.array_size == 0 &&
        (n == "type" || n == "kind" || n == "lighttype" || n == "ltype" || n == "lightkind"))
      sel = &m;
  }
  if (!sel || g.array_size > 0) return false;
  std::vector<int> values;
  const std::regex compared("\\b" + sel->name + "\\s*==\\s*(\\d+)");
  const std::string& text = d.options.fragment_source;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), compared);
       it != std::sregex_iterator(); ++it) {
    const int v = std::stoi((*it)[1]);
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  std::sort(values.begin(), values.end());
  if (values.size() < 3) values = {0, 1, 2};
  const LightKind kinds[] = {LightKind::Directional, LightKind::Point, LightKind::Spot};
  for (int k = 0; k < 3; ++k) {
    LightCandidate c{kinds[k], &g, lm, false, {}, 0};
    c.selector = sel->name;
    c.selector_value = values[static_cast<size_t>(k)];
    d.lights.push_back(c);
  }
  d.guess("lights: '" + g.name + "' holds every kind, its '" + sel->name + "' " +
              std::to_string(values[0]) + ", " + std::to_string(values[1]) + ", " +
              std::to_string(values[2]) + " for directional, point and spot",
          sel->where);
  return true;
}

// Lights and the material: the struct uniforms, a light's kind told by its members (a cutoff:
// spot; a position alone: point; a direction alone: directional; both: spot when named so).
void map_structs(DraftState& d) {
  for (auto& g : d.groups) {
    if (!g.is_struct) continue;
    MemberMap lm = map_members(g, light_member_synonyms(), all_light_types());
    MemberMap mm = map_members(g, material_member_synonyms(), material_types(), true);
    const bool cut = lm.by_semantic.count("cutoff") || lm.by_semantic.count("outer_cutoff");
    const bool pos = lm.by_semantic.count("position") > 0;
    const bool dir = lm.by_semantic.count("direction") > 0;
    const std::string nn = lower(g.name);
    std::optional<LightKind> kind;
    bool by_name = false;
    if (cut) kind = LightKind::Spot;
    else if (pos && !dir) kind = LightKind::Point;
    else if (dir && !pos) kind = LightKind::Directional;
    else if (pos && dir) {
      if (contains(nn, "spot")) kind = LightKind::Spot, by_name = true;
      else
        d.not_light_reason[&g] =
            "a struct with both a position and a direction but no cutoff-like "
            "member is none of the model's lights";
    }
    if (kind) {
      if (*kind == LightKind::Spot && typed_light(d, g, lm)) continue;
      d.lights.push_back({*kind, &g, lm, by_name, {}, 0});
      continue;
    }
    if (d.not_light_reason.count(&g)) continue;
    take_material_or_note(d, g, mm);
  }
}

// One light per kind: the first, or the one whose instance name says the kind.
void choose_lights(DraftState& d) {
  for (auto& l : d.lights) {
    auto it = d.chosen.find(l.kind);
    if (it == d.chosen.end()) {
      d.chosen[l.kind] = &l;
      continue;
    }
    const bool named = contains(lower(l.group->name), kind_word(l.kind));
    const bool other_named = contains(lower(it->second->group->name), kind_word(l.kind));
    LightCandidate* loser = &l;
    if (named && !other_named) loser = it->second, it->second = &l;
    d.guess(std::string("two ") + spec::light_kind_name(l.kind) + " lights: took '" +
                it->second->group->name + "', left out '" + loser->group->name + "'",
            loser->group->where);
    d.not_light_reason[loser->group] = std::string("a second ") + spec::light_kind_name(l.kind) +
                                       " light: the spec has one entry per kind (an array of "
                                       "structs holds several)";
  }
  for (auto& [kind, l] : d.chosen) {
    l->group->used = true;
    const char* how = l->by_name_only ? " (from its name)" : "";
    std::string why = kind == LightKind::Spot    ? "it has a cutoff-like member"
                      : kind == LightKind::Point ? "it has a position and no direction"
                                                 : "it has a direction and no position";
    if (l->by_name_only) why = "its name says spot; it has no cutoff-like member";
    if (l->by_name_only)
      d.guess("'" + l->group->name + "' is the spot light" + how + ": " + why, l->group->where);
  }
  if (d.material) d.material->used = true;
}

// What the chosen lights' members say about the conventions.
struct MemberEvidence {
  bool any_ambient = false;    // some light has an ambient colour
  bool any_quadratic = false;  // some light has constant/linear/quadratic
  bool any_single = false;     // some light has a single attenuation member
  bool smooth = false;         // the spot has an outer cutoff
  // Each positional light's law by its members: "quadratic" for constant/linear/quadratic,
  // "inverse_c_d2" for one attenuation member, "none" for no attenuation member at all.
  std::map<LightKind, std::string> law;
};

MemberEvidence member_evidence(const DraftState& d) {
  MemberEvidence e;
  for (auto& [kind, l] : d.chosen) {
    e.any_ambient = e.any_ambient || l->members.by_semantic.count("ambient");
    if (kind == LightKind::Directional) continue;
    const bool q = l->members.by_semantic.count("constant") ||
                   l->members.by_semantic.count("linear") ||
                   l->members.by_semantic.count("quadratic") ||
                   l->members.by_semantic.count("attenuation_vec3");
    const bool single = l->members.by_semantic.count("attenuation") > 0;
    e.any_quadratic = e.any_quadratic || q;
    e.any_single = e.any_single || single;
    e.law[kind] = q ? "quadratic" : single ? "inverse_c_d2" : "none";
  }
  auto spot = d.chosen.find(LightKind::Spot);
  e.smooth = spot != d.chosen.end() && spot->second->members.by_semantic.count("outer_cutoff") > 0;
  return e;
}

// The global ambient: a top-level vec3 named like an ambient light, when no light has one.
Group* find_global_ambient(DraftState& d, const MemberEvidence& e) {
  if (e.any_ambient || d.chosen.empty()) return nullptr;
  for (auto& g : d.groups) {
    if (g.is_struct || g.used || g.type.array_size != 0 || g.type.name != "vec3") continue;
    if (match_score(g.name, kGlobalAmbient) > 0) return &g;
  }
  return nullptr;
}

// The names the fragment shader's text is read for (source_hints.h).
HintNames hint_names(DraftState& d) {
  HintNames hn;
  auto member_name = [&](LightKind k, const char* semantic) -> std::string {
    auto it = d.chosen.find(k);
    if (it == d.chosen.end()) return {};
    auto m = it->second->members.by_semantic.find(semantic);
    return m == it->second->members.by_semantic.end() ? std::string() : m->second->name;
  };
  for (auto& [kind, l] : d.chosen) {
    for (const char* s : {"ambient"})
      if (auto n = member_name(kind, s); !n.empty()) hn.ambient.push_back(n);
    for (const char* s : {"attenuation", "constant", "linear", "quadratic"})
      if (auto n = member_name(kind, s); !n.empty()) hn.attenuation.push_back(n);
    if (kind != LightKind::Directional && !l->group->name.empty())
      hn.other_lights.push_back(l->group->name);
  }
  if (d.global_ambient) hn.ambient.push_back(d.global_ambient->name);
  for (const char* s : {"cutoff", "outer_cutoff", "exponent"})
    if (auto n = member_name(LightKind::Spot, s); !n.empty()) hn.cone.push_back(n);
  for (const char* s : {"cutoff", "outer_cutoff"})
    if (auto n = member_name(LightKind::Spot, s); !n.empty()) hn.cutoff.push_back(n);
  if (d.chosen.count(LightKind::Directional)) {
    hn.directional = d.chosen[LightKind::Directional]->group->name;
    hn.direction = member_name(LightKind::Directional, "direction");
  }
  return hn;
}

// Conventions read without --like: the family the members resemble gives the defaults, the
// fragment shader's text overrides them; each one said as a guess, with its evidence.
class ConventionGuesser {
 public:
  ConventionGuesser(DraftState& d, const MemberEvidence& e, const SourceHints& hints)
      : d_(d),
        e_(e),
        hints_(hints),
        lo_family_(e.any_quadratic || e.smooth),
        family_(lo_family_ ? "learnopengl" : "cse167") {}

  void run() {
    lights();
    ambient_and_specular();
  }

 private:
  void say(const std::string& key, const std::string& value, const std::string& why) {
    auto e = hints_.evidence.find(key);
    d_.guess("conventions." + key + " = " + value + ": " +
             (e != hints_.evidence.end() ? e->second : why));
  }

  // directional_dir, spot_dir, cutoff_units, cone, attenuation.
  void lights() {
    ordered_json& conv = d_.conv;
    const bool smooth = e_.smooth;
    const bool toward_scene = hints_.dir_toward_scene.value_or(true);
    conv["directional_dir"] = toward_scene ? "toward_scene" : "toward_light";
    if (d_.chosen.count(LightKind::Directional))
      say("directional_dir", conv["directional_dir"],
          hints_.dir_toward_scene
              ? "the fragment shader " + std::string(toward_scene ? "negates" : "does not negate") +
                    " the directional light's direction"
              : "the direction's sign cannot be read from its name");
    conv["spot_dir"] = "away_from_light";
    std::string units = hints_.cutoff_units.value_or(smooth ? "cosine" : "radians");
    conv["cutoff_units"] = units;
    if (d_.chosen.count(LightKind::Spot))
      say("cutoff_units", units,
          hints_.cutoff_units
              ? "how the fragment shader uses the cutoff"
              : std::string("radians, degrees or a cosine cannot be read from a name; ") +
                    (smooth ? "an outer cutoff usually comes as cosines" : "the slides' radians"));
    conv["cone"] = smooth ? "smooth" : "hard";
    laws();
  }

  // The spec-wide law is the point light's (else the spot's); a positional light whose members
  // call for another law gets it in its own "conventions".
  void laws() {
    const auto& law = e_.law;
    std::string wide = law.count(LightKind::Point)  ? law.at(LightKind::Point)
                       : law.count(LightKind::Spot) ? law.at(LightKind::Spot)
                                                    : "inverse_c_d2";
    // No positional light with attenuation members at all: no attenuation (the check shows
    // whether the shaders hard-code one).
    d_.conv["attenuation"] = wide;
    if (wide == "none")
      say("attenuation", wide, "no light has an attenuation member: no fall-off with distance");
    if (e_.any_single && !e_.any_quadratic)
      say("attenuation", wide, "one attenuation member: 1/(c d^2) as in the slides, not 1/(c d)");
    for (auto [kind, own] : law) {
      if (own == wide) continue;
      d_.light_conv[kind]["attenuation"] = own;
      const std::string who = std::string("lights.") + spec::light_kind_name(kind);
      d_.guess(who + ".conventions.attenuation = " + own + ": " +
               (own == "none" ? "it has no attenuation member, the other light has"
                : own == "quadratic"
                    ? "it has constant/linear/quadratic, the other light one attenuation member"
                    : "it has one attenuation member, the other light constant/linear/quadratic"));
    }
  }

  // ambient_attenuated, ambient_cut_by_cone, specular, light_space, ambient, final_clamp.
  void ambient_and_specular() {
    ordered_json& conv = d_.conv;
    const bool att_ambient = hints_.ambient_attenuated.value_or(lo_family_);
    conv["ambient_attenuated"] = att_ambient;
    if (e_.any_quadratic || e_.any_single)
      say("ambient_attenuated", att_ambient ? "true" : "false",
          hints_.ambient_attenuated ? "from the fragment shader's products"
                                    : "not visible in the text; " + family_ + "'s default");
    const bool cut_ambient = hints_.ambient_cut_by_cone.value_or(lo_family_);
    conv["ambient_cut_by_cone"] = cut_ambient;
    if (d_.chosen.count(LightKind::Spot))
      say("ambient_cut_by_cone", cut_ambient ? "true" : "false",
          hints_.ambient_cut_by_cone ? "from the fragment shader's products and cone test"
                                     : "not visible in the text; " + family_ + "'s default");
    const bool blinn = hints_.blinn_phong.value_or(false);
    conv["specular"] = blinn ? "blinn_phong" : "phong";
    say("specular", conv["specular"],
        hints_.blinn_phong ? (blinn ? "a half vector normalize(l + v) in a dot product"
                                    : "the fragment shader reflects")
                           : "nothing in the text says; Phong");
    conv["light_space"] = "world";
    conv["ambient"] = d_.global_ambient ? "global" : "per_light";
    if (d_.global_ambient)
      say("ambient", "global",
          "no light has an ambient member and '" + d_.global_ambient->name +
              "' is a vec3 named like an ambient light");
    conv["final_clamp"] = "allowed";
  }

  DraftState& d_;
  const MemberEvidence& e_;
  const SourceHints& hints_;
  const bool lo_family_;
  const std::string family_;
};

// A --like convention the text contradicts is worth a look.
void note_like_contradictions(DraftState& d, const SourceHints& hints) {
  const spec::Conventions& conventions = d.conventions;
  auto contradict = [&](const std::optional<bool>& hint, bool have, const std::string& key) {
    if (hint && *hint != have)
      d.guess("conventions." + key + " is --like " + d.options.like + "'s " +
              (have ? "true" : "false") + ", but the fragment shader's text suggests " +
              (*hint ? "true" : "false"));
  };
  contradict(hints.ambient_attenuated, conventions.ambient_attenuated, "ambient_attenuated");
  if (d.chosen.count(LightKind::Spot))
    contradict(hints.ambient_cut_by_cone, conventions.ambient_cut_by_cone, "ambient_cut_by_cone");
  if (d.chosen.count(LightKind::Directional))
    contradict(hints.dir_toward_scene, conventions.dir_light_dir_toward_scene,
               "directional_dir (toward_scene)");
  contradict(hints.blinn_phong, conventions.blinn_phong, "specular (blinn_phong)");
}

}  // namespace

DraftResult draft_spec(const frontend::Reflection& reflection, const DraftOptions& options) {
  DraftResult out;
  DraftState d(reflection, options, out);
  d.groups = group_uniforms(reflection);

  // --- lights and the material: the struct uniforms ---
  map_structs(d);
  map_flat_material(d);
  map_flat_lights(d);
  choose_lights(d);

  // --- conventions ---
  const bool like = !options.like.empty();
  const MemberEvidence evidence = member_evidence(d);
  d.global_ambient = find_global_ambient(d, evidence);
  // What the text says (source_hints.h), for the conventions names cannot tell.
  const HintNames hn = hint_names(d);
  const SourceHints hints = options.fragment_source.empty()
                                ? SourceHints{}
                                : read_source_hints(options.fragment_source, hn);
  if (like) d.conv = conventions_like(options.like);
  else ConventionGuesser(d, evidence, hints).run();
  d.conventions = to_conventions(d.conv);
  for (const auto& [kind, own] : d.light_conv) {
    ordered_json merged = d.conv;
    for (auto it = own.begin(); it != own.end(); ++it) merged[it.key()] = it.value();
    d.light_conventions[kind] = to_conventions(merged);
  }
  if (!d.conventions.global_ambient) d.global_ambient = nullptr;
  if (d.global_ambient) d.global_ambient->used = true;

  // --- the spec, in the bundled specs' order (spec_writer.cc) ---
  write_spec(d);

  if (like) note_like_contradictions(d, hints);
  mark_guesses(out);
  return out;
}

}  // namespace fiatlux::draft
