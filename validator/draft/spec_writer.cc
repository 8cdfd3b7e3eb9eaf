// draft_spec's second half: the spec JSON (spec_writer.h).
#include "draft/internal/spec_writer.h"

#include <set>

namespace fiatlux::draft::detail {
namespace {

using nlohmann::ordered_json;
using spec::LightKind;

// spec_version, name, description, glsl and files.
void write_header(DraftState& d) {
  const DraftOptions& options = d.options;
  ordered_json& s = d.out.spec;
  s["spec_version"] = 1;
  s["name"] = options.name;
  s["description"] = options.description.empty()
                         ? "Drafted by fiatlux spec init from " + options.vertex_file + " and " +
                               options.fragment_file + "; review the names and conventions."
                         : options.description;
  static const std::vector<int> known = {110, 120, 130, 140, 150, 330, 400,
                                         410, 420, 430, 440, 450, 460};
  ordered_json versions = ordered_json::array();
  for (int v : known)
    if (v >= d.reflection.version) versions.push_back(v);
  if (versions.empty()) versions.push_back(460);
  s["glsl"]["versions"] = versions;
  s["glsl"]["profiles"] =
      ordered_json::array({d.reflection.profile == "compatibility" ? "compatibility" : "core"});
  s["files"]["vertex"] = options.vertex_file;
  s["files"]["fragment"] = options.fragment_file;
  for (const char* key : {"attributes", "transforms", "material", "lights"})
    s[key] = ordered_json::object();
}

// The vec3 vertex input for `semantic`: the best-named one, else the one at the bundled specs'
// location (position 0, normal 1), as a guess; inputs named like it but of another type are
// noted and taken out.
const frontend::InterfaceVar* pick_attribute(DraftState& d, const char* semantic,
                                             const Synonyms& syn,
                                             std::set<const frontend::InterfaceVar*>& taken) {
  const frontend::InterfaceVar* best = nullptr;
  int best_score = 0;
  for (const auto& a : d.reflection.attributes) {
    if (taken.count(&a)) continue;
    const int sc = match_score(a.name, syn);
    if (sc == 0) continue;
    if (a.type.name != "vec3" || a.type.array_size != 0) {
      d.unmapped("vertex input " + a.name + " (" + a.type.str() + ") — named like the " + semantic +
                     ", but the model needs a vec3",
                 a.where);
      taken.insert(&a);
      continue;
    }
    if (sc > best_score) best = &a, best_score = sc;
  }
  if (!best) {
    // The location the bundled specs give it (position 0, normal 1), as a guess.
    const int want = std::string(semantic) == "position" ? 0 : 1;
    for (const auto& a : d.reflection.attributes)
      if (!taken.count(&a) && a.location == want && a.type.name == "vec3" && a.type.array_size == 0)
        best = &a;
    if (best)
      d.guess(std::string("attributes.") + semantic + " is '" + best->name +
                  "': the vec3 input at location " + std::to_string(want) +
                  " (its name is not a known " + semantic + " name)",
              best->where);
  } else if (best_score == 1) {
    d.guess(std::string("attributes.") + semantic + " is '" + best->name + "' (a loose synonym)",
            best->where);
  }
  return best;
}

// Attributes: vec3 vertex inputs.
void write_attributes(DraftState& d) {
  ordered_json& s = d.out.spec;
  std::set<const frontend::InterfaceVar*> taken;
  for (auto [semantic, syn] :
       {std::pair{"position", &kPositionAttr}, std::pair{"normal", &kNormalAttr}}) {
    const frontend::InterfaceVar* best = pick_attribute(d, semantic, *syn, taken);
    if (!best) {
      d.missing(std::string("attributes.") + semantic + ": no vec3 vertex input named like the " +
                semantic + " (" +
                (std::string(semantic) == "position" ? "position, pos, aPos, inPosition"
                                                     : "normal, aNormal, inNormal") +
                ", ...)");
      continue;
    }
    taken.insert(best);
    ordered_json f = field_json(best->name, "vec3");
    if (best->location >= 0) f["location"] = best->location;
    s["attributes"][semantic] = f;
  }
  for (const auto& a : d.reflection.attributes)
    if (!taken.count(&a))
      d.unmapped("vertex input " + a.name + " (" + a.type.str() +
                     ") — the model has only a position and a normal",
                 a.where);
}

// Transforms and the eye: top-level uniforms.
void write_transforms(DraftState& d) {
  for (const char* semantic : {"model", "view", "projection", "eye"}) {
    const bool eye = std::string(semantic) == "eye";
    const std::string want = eye ? "vec3" : "mat4";
    Group* best = nullptr;
    int best_score = 0;
    std::vector<std::string> also;
    for (auto& g : d.groups) {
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
      if (eye && d.conventions.lights_in_view_space) continue;
      d.missing(std::string("transforms.") + semantic + ": no " + want +
                " uniform named like the " +
                (eye ? "camera position (eye, viewPos, cameraPos, camPos, eyePos, ...)"
                     : std::string(semantic) + " matrix (" + semantic + ", " +
                           std::string(1, static_cast<char>(std::toupper(semantic[0]))) + ", " +
                           semantic + "Matrix, u" + static_cast<char>(std::toupper(semantic[0])) +
                           (semantic + 1) + ", ...)"));
      continue;
    }
    best->used = true;
    if (best_score == 1)
      d.guess(std::string("transforms.") + semantic + " is '" + best->name + "' (a loose synonym)",
              best->where);
    for (const auto& a : also)
      d.guess(std::string("transforms.") + semantic + " is '" + best->name + "', not '" + a +
                  "' (both are named like it)",
              best->where);
    d.out.spec["transforms"][semantic] = field_json(best->name, want);
  }
}

// The material: its required members, then the members it leaves out.
void write_material(DraftState& d) {
  const Group* material = d.material;
  const MemberMap& material_map = d.material_map;
  if (!material) {
    d.missing("material: no struct uniform with a shininess-like member or named like a material");
    return;
  }
  ordered_json m;
  m["name"] = material->name;
  for (const auto& r : spec::required_material_members()) {
    auto it = material_map.by_semantic.find(r.semantic);
    if (it == material_map.by_semantic.end()) {
      d.missing("material." + std::string(r.semantic) + ": '" + material->name + "' has no " +
                    spec::glsl_type_name(r.type) + " member named like it",
                material->where);
      continue;
    }
    if (material_map.score.at(r.semantic) == 1)
      d.guess("material." + std::string(r.semantic) + " is '" + it->second->name +
                  "' (a loose synonym)",
              it->second->where);
    m["members"][r.semantic] = field_json(it->second->name, spec::glsl_type_name(r.type));
  }
  d.out.spec["material"] = m;
  for (const auto& mem : material->members) {
    bool used = false;
    for (const auto& [k, v] : material_map.by_semantic) used = used || v == &mem;
    if (used) continue;
    auto mm = material_map.mismatch.find(mem.name);
    d.unmapped("uniform " + material->name + "." + mem.name + " (" + mem.type.str() + ") — " +
                   (mm != material_map.mismatch.end()
                        ? mm->second
                        : std::string("no material semantic is named like it")),
               mem.where);
  }
}

// An array light's count: an int uniform named like a count, naming this kind or the only array.
void write_light_count(DraftState& d, LightKind kind, const std::string& path, ordered_json& lj) {
  int arrays = 0;
  for (auto& [k2, l2] : d.chosen) arrays += l2->group->array_size > 0;
  Group* count = nullptr;
  bool by_kind = false;
  for (auto& g : d.groups) {
    if (g.is_struct || g.used || g.type.name != "int" || g.type.array_size != 0) continue;
    const std::string n = normalize_name(g.name);
    const bool count_like =
        (n.rfind("num", 0) == 0 || n.rfind("nr", 0) == 0 || n.rfind("n", 0) == 0 ||
         contains(n, "count") || contains(n, "number")) &&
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
      d.guess(path + " count is '" + count->name + "' (a count that names no kind; the only array)",
              count->where);
  }
}

// The light's members the conventions require; those it lacks are missing, with a hint when a
// member of the other attenuation law or a global ambient would have served.
ordered_json light_members(DraftState& d, LightCandidate& l, LightKind kind,
                           const std::string& path, std::set<const Member*>& used) {
  const spec::Conventions& conventions = d.conventions_for(kind);
  ordered_json members = ordered_json::object();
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
      d.missing(path + "." + sem + ": " + why, l.group->where);
      continue;
    }
    used.insert(m->second);
    if (l.members.score[r.semantic] == 1)
      d.guess(path + "." + r.semantic + " is '" + m->second->name + "' (a loose synonym)",
              m->second->where);
    members[r.semantic] = field_json(m->second->name, spec::glsl_type_name(r.type));
  }
  return members;
}

// One light entry (name, array, members); its members the spec does not take are noted.
ordered_json light_entry(DraftState& d, LightCandidate& l, LightKind kind) {
  const std::string path = std::string("lights.") + spec::light_kind_name(kind);
  ordered_json lj;
  lj["name"] = l.group->name;
  if (l.group->array_size > 0) {
    lj["array"]["size"] = std::min(l.group->array_size, 64);
    write_light_count(d, kind, path, lj);
  }
  std::set<const Member*> used;
  lj["members"] = light_members(d, l, kind, path, used);
  // Keep the bundled specs' order: name, array, members.
  ordered_json ordered;
  ordered["name"] = lj["name"];
  if (lj.contains("array")) ordered["array"] = lj["array"];
  ordered["members"] = lj["members"];
  if (auto c = d.light_conv.find(kind); c != d.light_conv.end()) ordered["conventions"] = c->second;
  for (const auto& mem : l.group->members) {
    if (used.count(&mem)) continue;
    auto mm = l.members.mismatch.find(mem.name);
    std::string why = mem.nested ? "a nested member: the model's members are plain"
                      : mm != l.members.mismatch.end()
                          ? mm->second
                          : "no semantic of a " + std::string(spec::light_kind_name(kind)) +
                                " light under these conventions is named like it";
    d.unmapped("uniform " + l.group->name + (l.group->array_size ? "[i]." : ".") + mem.name + " (" +
                   mem.type.str() + ") — " + why,
               mem.where);
  }
  return ordered;
}

void write_lights(DraftState& d) {
  ordered_json lights_json = ordered_json::object();
  for (auto kind : {LightKind::Directional, LightKind::Point, LightKind::Spot}) {
    auto it = d.chosen.find(kind);
    if (it == d.chosen.end()) continue;
    lights_json[spec::light_kind_name(kind)] = light_entry(d, *it->second, kind);
  }
  if (lights_json.empty())
    d.missing(
        "lights: no struct uniform is a light (a struct with a direction is directional, with "
        "a position a point light, with a cutoff a spot light)");
  d.out.spec["lights"] = lights_json;
}

// conventions, global_ambient, tolerance and accepted_variants.
void write_tail(DraftState& d) {
  ordered_json& s = d.out.spec;
  const spec::Conventions& conventions = d.conventions;
  s["conventions"] = d.conv;
  if (d.global_ambient) s["global_ambient"] = field_json(d.global_ambient->name, "vec3");
  else if (conventions.global_ambient)
    d.missing(
        "global_ambient: \"ambient\": \"global\" needs a top-level vec3 uniform named like an "
        "ambient light");
  s["tolerance"] = {{"safety_factor", 4.0}, {"absolute_floor", 1e-6}, {"acos_floor_rad", 2e-4}};
  s["accepted_variants"] = conventions.smooth_cone || d.options.like == "learnopengl"
                               ? ordered_json::array({"specular_gated_by_ndotl", "reflect_by_hand"})
                               : ordered_json::array({"specular_gated_by_ndotl", "reflect_by_hand",
                                                      "cone_test_on_cosines"});
}

// Why a uniform the spec does not take was left out.
std::string leftover_reason(const DraftState& d, const Group& g) {
  if (auto r = d.not_light_reason.find(&g); r != d.not_light_reason.end()) return r->second;
  if (g.is_struct) return "a struct the model has no place for";
  std::string why;
  for (const auto& [semantic, syn] : transform_synonyms()) {
    if (match_score(g.name, syn) > 0) {
      why = std::string("named like the ") +
            (semantic == "eye" ? "camera position" : semantic + " matrix") +
            ", but the model needs a " + (semantic == "eye" ? "vec3" : "mat4") +
            (g.type.str() == (semantic == "eye" ? "vec3" : "mat4") ? " (another uniform took it)"
                                                                   : ", not " + type_str(g.type));
      break;
    }
  }
  if (why.empty() && match_score(g.name, kGlobalAmbient) > 0)
    why = "named like a global ambient light, but the lights have their own ambient colours";
  if (why.empty()) why = "no semantic of the model is named like it";
  return why;
}

// Whatever is left.
void note_leftovers(DraftState& d) {
  for (auto& g : d.groups) {
    if (g.used) continue;
    const std::string why = leftover_reason(d, g);
    std::string type =
        g.is_struct
            ? std::string("struct") + (g.array_size ? "[" + std::to_string(g.array_size) + "]" : "")
            : g.type.str();
    d.unmapped("uniform " + g.name + " (" + type + ") — " + why, g.where);
  }
}

}  // namespace

void write_spec(DraftState& d) {
  write_header(d);
  write_attributes(d);
  write_transforms(d);
  write_material(d);
  write_lights(d);
  write_tail(d);
  note_leftovers(d);
}

}  // namespace fiatlux::draft::detail
