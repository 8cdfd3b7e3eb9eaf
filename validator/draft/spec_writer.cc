// draft_spec's second half: the spec JSON (spec_writer.h).
#include "draft/spec_writer.h"

#include <set>

namespace fiatlux::draft::detail {

using nlohmann::ordered_json;
using spec::LightKind;

void write_spec(Mapping& mapped, const frontend::Reflection& reflection, const DraftOptions& options,
                DraftResult& out) {
  auto guess = [&](std::string msg, Location w = {}) { out.guesses.push_back({std::move(msg), w}); };
  auto unmapped = [&](std::string msg, Location w = {}) {
    out.unmapped.push_back({std::move(msg), w});
  };
  auto missing = [&](std::string msg, Location w = {}) { out.missing.push_back({std::move(msg), w}); };
  auto& groups = mapped.groups;
  auto& chosen = mapped.chosen;
  Group* material = mapped.material;
  const MemberMap& material_map = mapped.material_map;
  const auto& not_light_reason = mapped.not_light_reason;
  const ordered_json& conv = mapped.conv;
  const spec::Conventions& conventions = mapped.conventions;
  Group* global_ambient = mapped.global_ambient;

  ordered_json& s = out.spec;
  s["spec_version"] = 1;
  s["name"] = options.name;
  s["description"] = options.description.empty()
                         ? "Drafted by fiatlux spec init from " + options.vertex_file + " and " +
                               options.fragment_file + "; review the names and conventions."
                         : options.description;
  {
    static const std::vector<int> known = {110, 120, 130, 140, 150, 330, 400,
                                           410, 420, 430, 440, 450, 460};
    ordered_json versions = ordered_json::array();
    for (int v : known)
      if (v >= reflection.version) versions.push_back(v);
    if (versions.empty()) versions.push_back(460);
    s["glsl"]["versions"] = versions;
    s["glsl"]["profiles"] = ordered_json::array(
        {reflection.profile == "compatibility" ? "compatibility" : "core"});
  }
  s["files"]["vertex"] = options.vertex_file;
  s["files"]["fragment"] = options.fragment_file;
  for (const char* key : {"attributes", "transforms", "material", "lights"}) s[key] = ordered_json::object();

  // Attributes: vec3 vertex inputs.
  {
    std::set<const frontend::InterfaceVar*> taken;
    for (auto [semantic, syn] : {std::pair{"position", &kPositionAttr}, std::pair{"normal", &kNormalAttr}}) {
      const frontend::InterfaceVar* best = nullptr;
      int best_score = 0;
      for (const auto& a : reflection.attributes) {
        if (taken.count(&a)) continue;
        const int sc = match_score(a.name, *syn);
        if (sc == 0) continue;
        if (a.type.name != "vec3" || a.type.array_size != 0) {
          unmapped("vertex input " + a.name + " (" + a.type.str() + ") — named like the " +
                       semantic + ", but the model needs a vec3",
                   a.where);
          taken.insert(&a);
          continue;
        }
        if (sc > best_score) best = &a, best_score = sc;
      }
      if (!best) {
        // The location the bundled specs give it (position 0, normal 1), as a guess.
        const int want = std::string(semantic) == "position" ? 0 : 1;
        for (const auto& a : reflection.attributes)
          if (!taken.count(&a) && a.location == want && a.type.name == "vec3" && a.type.array_size == 0)
            best = &a;
        if (best)
          guess(std::string("attributes.") + semantic + " is '" + best->name + "': the vec3 input at location " +
                    std::to_string(want) + " (its name is not a known " + semantic + " name)",
                best->where);
      } else if (best_score == 1) {
        guess(std::string("attributes.") + semantic + " is '" + best->name + "' (a loose synonym)",
              best->where);
      }
      if (!best) {
        missing(std::string("attributes.") + semantic + ": no vec3 vertex input named like the " +
                semantic + " (" + (std::string(semantic) == "position" ? "position, pos, aPos, inPosition"
                                                                        : "normal, aNormal, inNormal") +
                ", ...)");
        continue;
      }
      taken.insert(best);
      ordered_json f = field_json(best->name, "vec3");
      if (best->location >= 0) f["location"] = best->location;
      s["attributes"][semantic] = f;
    }
    for (const auto& a : reflection.attributes)
      if (!taken.count(&a))
        unmapped("vertex input " + a.name + " (" + a.type.str() + ") — the model has only a position and a normal",
                 a.where);
  }

  // Transforms and the eye: top-level uniforms.
  for (const char* semantic : {"model", "view", "projection", "eye"}) {
    const bool eye = std::string(semantic) == "eye";
    const std::string want = eye ? "vec3" : "mat4";
    Group* best = nullptr;
    int best_score = 0;
    std::vector<std::string> also;
    for (auto& g : groups) {
      if (g.is_struct || g.used) continue;
      const int sc = match_score(g.name, transform_synonyms().at(semantic));
      if (sc == 0) continue;
      if (g.type.name != want || g.type.array_size != 0) continue;  // reported below as unmapped
      if (sc > best_score) {
        if (best) also.push_back(best->name);
        best = &g, best_score = sc;
      } else {
        also.push_back(g.name);
      }
    }
    if (!best) {
      if (eye && conventions.lights_in_view_space) continue;
      missing(std::string("transforms.") + semantic + ": no " + want + " uniform named like the " +
              (eye ? "camera position (eye, viewPos, cameraPos, camPos, eyePos, ...)"
                   : std::string(semantic) + " matrix (" + semantic + ", " +
                         std::string(1, static_cast<char>(std::toupper(semantic[0]))) + ", " +
                         semantic + "Matrix, u" + static_cast<char>(std::toupper(semantic[0])) +
                         (semantic + 1) + ", ...)"));
      continue;
    }
    best->used = true;
    if (best_score == 1)
      guess(std::string("transforms.") + semantic + " is '" + best->name + "' (a loose synonym)", best->where);
    for (const auto& a : also)
      guess(std::string("transforms.") + semantic + " is '" + best->name + "', not '" + a +
                "' (both are named like it)",
            best->where);
    s["transforms"][semantic] = field_json(best->name, want);
  }

  // The material.
  if (!material) {
    missing("material: no struct uniform with a shininess-like member or named like a material");
  } else {
    ordered_json m;
    m["name"] = material->name;
    for (const auto& r : spec::required_material_members()) {
      auto it = material_map.by_semantic.find(r.semantic);
      if (it == material_map.by_semantic.end()) {
        missing("material." + std::string(r.semantic) + ": '" + material->name + "' has no " +
                    spec::glsl_type_name(r.type) + " member named like it",
                material->where);
        continue;
      }
      if (material_map.score.at(r.semantic) == 1)
        guess("material." + std::string(r.semantic) + " is '" + it->second->name + "' (a loose synonym)",
              it->second->where);
      m["members"][r.semantic] = field_json(it->second->name, spec::glsl_type_name(r.type));
    }
    s["material"] = m;
    for (const auto& mem : material->members) {
      bool used = false;
      for (const auto& [k, v] : material_map.by_semantic) used = used || v == &mem;
      if (used) continue;
      auto mm = material_map.mismatch.find(mem.name);
      unmapped("uniform " + material->name + "." + mem.name + " (" + mem.type.str() + ") — " +
                   (mm != material_map.mismatch.end() ? mm->second
                                                      : std::string("no material semantic is named like it")),
               mem.where);
    }
  }

  // The lights.
  std::set<std::string> count_names;
  ordered_json lights_json = ordered_json::object();
  for (auto kind : {LightKind::Directional, LightKind::Point, LightKind::Spot}) {
    auto it = chosen.find(kind);
    if (it == chosen.end()) continue;
    LightCandidate& l = *it->second;
    const std::string path = std::string("lights.") + spec::light_kind_name(kind);
    ordered_json lj;
    lj["name"] = l.group->name;
    if (l.group->array_size > 0) {
      lj["array"]["size"] = std::min(l.group->array_size, 64);
      // An int count uniform: named like a count, naming this kind or the only array.
      int arrays = 0;
      for (auto& [k2, l2] : chosen) arrays += l2->group->array_size > 0;
      Group* count = nullptr;
      bool by_kind = false;
      for (auto& g : groups) {
        if (g.is_struct || g.used || g.type.name != "int" || g.type.array_size != 0) continue;
        const std::string n = normalize_name(g.name);
        const bool count_like = (n.rfind("num", 0) == 0 || n.rfind("nr", 0) == 0 ||
                                 n.rfind("n", 0) == 0 || contains(n, "count") || contains(n, "number")) &&
                                (contains(n, "light") || contains(n, "count") || contains(n, "num"));
        if (!count_like) continue;
        if (contains(n, kind_word(kind))) {
          count = &g, by_kind = true;
          break;
        }
        const bool names_other = contains(n, "point") || contains(n, "spot") || contains(n, "dir");
        if (!names_other && arrays == 1 && !count) count = &g;
      }
      if (count) {
        count->used = true;
        lj["array"]["count"] = field_json(count->name, "int");
        if (!by_kind)
          guess(path + " count is '" + count->name + "' (a count that names no kind; the only array)",
                count->where);
      }
    }
    ordered_json members = ordered_json::object();
    std::set<const Member*> used;
    for (const auto& r : spec::required_members(kind, conventions)) {
      auto m = l.members.by_semantic.find(r.semantic);
      if (m == l.members.by_semantic.end()) {
        if (r.optional) continue;
        std::string why = "'" + l.group->name + "' has no " + spec::glsl_type_name(r.type) +
                          " member named like it";
        const std::string sem = r.semantic;
        if (sem == "attenuation" && l.members.by_semantic.count("constant"))
          why += " (it has constant/linear/quadratic: \"attenuation\": \"quadratic\" takes those)";
        if ((sem == "constant" || sem == "linear" || sem == "quadratic") &&
            l.members.by_semantic.count("attenuation"))
          why += " (it has one attenuation member: the quadratic law needs three)";
        if (sem == "ambient" && conventions.global_ambient) why += " (nor a global one)";
        missing(path + "." + sem + ": " + why, l.group->where);
        continue;
      }
      used.insert(m->second);
      if (l.members.score[r.semantic] == 1)
        guess(path + "." + r.semantic + " is '" + m->second->name + "' (a loose synonym)", m->second->where);
      members[r.semantic] = field_json(m->second->name, spec::glsl_type_name(r.type));
    }
    lj["members"] = members;
    // Keep the bundled specs' order: name, array, members.
    ordered_json ordered;
    ordered["name"] = lj["name"];
    if (lj.contains("array")) ordered["array"] = lj["array"];
    ordered["members"] = lj["members"];
    lights_json[spec::light_kind_name(kind)] = ordered;
    for (const auto& mem : l.group->members) {
      if (used.count(&mem)) continue;
      auto mm = l.members.mismatch.find(mem.name);
      std::string why = mem.nested ? "a nested member: the model's members are plain"
                        : mm != l.members.mismatch.end() ? mm->second
                                                         : "no semantic of a " +
                                                               std::string(spec::light_kind_name(kind)) +
                                                               " light under these conventions is named like it";
      unmapped("uniform " + l.group->name + (l.group->array_size ? "[i]." : ".") + mem.name + " (" +
                   mem.type.str() + ") — " + why,
               mem.where);
    }
  }
  if (lights_json.empty())
    missing("lights: no struct uniform is a light (a struct with a direction is directional, with "
            "a position a point light, with a cutoff a spot light)");

  s["lights"] = lights_json;
  s["conventions"] = conv;
  if (global_ambient) s["global_ambient"] = field_json(global_ambient->name, "vec3");
  else if (conventions.global_ambient)
    missing("global_ambient: \"ambient\": \"global\" needs a top-level vec3 uniform named like an ambient light");
  s["tolerance"] = {{"safety_factor", 4.0}, {"absolute_floor", 1e-6}, {"acos_floor_rad", 2e-4}};
  s["accepted_variants"] =
      conventions.smooth_cone || options.like == "learnopengl"
          ? ordered_json::array({"specular_gated_by_ndotl", "reflect_by_hand"})
          : ordered_json::array({"specular_gated_by_ndotl", "reflect_by_hand", "cone_test_on_cosines"});

  // Whatever is left.
  for (auto& g : groups) {
    if (g.used) continue;
    std::string why;
    if (auto r = not_light_reason.find(&g); r != not_light_reason.end()) {
      why = r->second;
    } else if (g.is_struct) {
      why = "a struct the model has no place for";
    } else {
      for (const auto& [semantic, syn] : transform_synonyms()) {
        if (match_score(g.name, syn) > 0) {
          why = std::string("named like the ") + (semantic == "eye" ? "camera position" : semantic + " matrix") +
                ", but the model needs a " + (semantic == "eye" ? "vec3" : "mat4") +
                (g.type.str() == (semantic == "eye" ? "vec3" : "mat4") ? " (another uniform took it)"
                                                                        : ", not " + type_str(g.type));
          break;
        }
      }
      if (why.empty() && match_score(g.name, kGlobalAmbient) > 0)
        why = "named like a global ambient light, but the lights have their own ambient colours";
      if (why.empty()) why = "no semantic of the model is named like it";
    }
    std::string type = g.is_struct ? std::string("struct") + (g.array_size ? "[" + std::to_string(g.array_size) + "]" : "")
                                   : g.type.str();
    unmapped("uniform " + g.name + " (" + type + ") — " + why, g.where);
  }
}

}  // namespace fiatlux::draft::detail
