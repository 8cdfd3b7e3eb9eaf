// draft_spec's second half: the spec JSON (spec_writer.h).
#include "draft/internal/spec_writer.h"

#include <cctype>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace fiatlux::draft::detail {
// A word of `text` (not part of a longer name).
bool uses(const std::string& text, const std::string& word) {
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    auto name_char = [&](size_t i) {
      return std::isalnum(static_cast<unsigned char>(text[i])) != 0 || text[i] == '_';
    };
    const size_t end = at + word.size();
    if ((at == 0 || !name_char(at - 1)) && (end >= text.size() || !name_char(end))) return true;
  }
  return false;
}

namespace {

// A number the fragment shader assigns to a variable the pattern names (`float ambientStrength =
// 0.1;`), or the literal exponent of its first pow() for the shininess.
const char* const kShininessLiteral =
    R"((?:\bshin\w*\s*=\s*|\bpow\s*\([^;]*?,\s*)([0-9]+(?:\.[0-9]*)?)\s*[);])";
const char* const kAmbientLiteral = R"(\b\w*[Aa]mbient\w*\s*=\s*([0-9]*\.?[0-9]+)\s*;)";
const char* const kSpecularLiteral =
    R"(\b\w*[Ss]pec\w*(?:Strength|Intensity|Factor|Amount)\s*=\s*([0-9]*\.?[0-9]+)\s*;)";

std::optional<double> literal_in(const std::string& text, const char* pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return std::nullopt;
  const double v = std::stod(m[1]);
  return v > 0.0 ? std::optional(v) : std::nullopt;
}
std::string short_literal(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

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
  // The shader's own family from its version on: GLSL ES (an ES context), legacy GLSL 1.10-1.30
  // (a compatibility context, each version's own profile), or core.
  const int version = d.reflection.version;
  const bool es = version == 100 || d.reflection.profile == "es";
  const bool legacy = !es && version < 140 && d.reflection.profile != "core";
  static const std::vector<int> desktop = {140, 150, 330, 400, 410, 420, 430, 440, 450, 460};
  static const std::vector<int> legacy_versions = {110, 120, 130};
  static const std::vector<int> es_versions = {300, 310, 320};
  const auto& known = es       ? (version == 100 ? std::vector<int>{100} : es_versions)
                      : legacy ? legacy_versions
                               : desktop;
  ordered_json versions = ordered_json::array();
  for (int v : known)
    if (v >= version) versions.push_back(v);
  if (versions.empty()) versions.push_back(known.back());
  s["glsl"]["versions"] = versions;
  if (es) s["glsl"]["profiles"] = ordered_json::array({"es"});
  else if (!legacy)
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

const Synonyms kTexcoordAttr{
    {"texcoord", "texcoords", "uv", "texcoord0", "texturecoord", "texturecoords",
     "texturecoordinate", "texturecoordinates", "st", "vertextexcoord", "vtexcoord", "tex"},
    {"coord", "coords", "t"}};

// The vertex inputs beyond position and normal: a vec2 named like texture coordinates is
// "texcoord" (every vertex gets [0.5, 0.5], as the constant material maps need); any other float
// or vector input is kept under its own name with a constant "value" of ones, a guess the
// instructor corrects to what the host feeds.
void write_extra_attributes(DraftState& d, std::set<const frontend::InterfaceVar*>& taken) {
  ordered_json& s = d.out.spec;
  for (const auto& a : d.reflection.attributes) {
    if (taken.count(&a)) continue;
    const std::string t = a.type.name;
    const int n = t == "float" ? 1 : t == "vec2" ? 2 : t == "vec3" ? 3 : t == "vec4" ? 4 : 0;
    if (n == 0 || a.type.array_size != 0 || a.name.rfind("gl_", 0) == 0) {
      d.unmapped("vertex input " + a.name + " (" + a.type.str() +
                     ") — the host feeds only float and vector inputs a constant",
                 a.where);
      continue;
    }
    ordered_json f = field_json(a.name, t);
    if (a.location >= 0) f["location"] = a.location;
    if (n == 2 && !s["attributes"].contains("texcoord") && match_score(a.name, kTexcoordAttr) > 0) {
      s["attributes"]["texcoord"] = f;
      d.guess("attributes.texcoord is '" + a.name +
                  "': every vertex gets (0.5, 0.5), where the constant material maps are read",
              a.where);
      continue;
    }
    f["value"] = ordered_json(std::vector<double>(static_cast<size_t>(n), 1.0));
    s["attributes"][a.name] = f;
    d.guess("attributes." + a.name + " is a vertex input outside the model: every vertex gets " +
                "the constant 1" + (n > 1 ? "s" : "") + " (give the value the host feeds)",
            a.where);
  }
}

// Attributes: vec3 vertex inputs.
void write_attributes(DraftState& d) {
  ordered_json& s = d.out.spec;
  std::set<const frontend::InterfaceVar*> taken;
  for (auto [semantic, syn] :
       {std::pair{"position", &kPositionAttr}, std::pair{"normal", &kNormalAttr}}) {
    const frontend::InterfaceVar* best = pick_attribute(d, semantic, *syn, taken);
    // Legacy GLSL's built-in inputs, fed by the fixed-function arrays.
    const bool position = std::string(semantic) == "position";
    const char* builtin = position ? "gl_Vertex" : "gl_Normal";
    if (!best && (uses(d.options.vertex_source, builtin) ||
                  (position && uses(d.options.vertex_source, "ftransform")))) {
      s["attributes"][semantic] = field_json(builtin, "vec3");
      d.guess(std::string("attributes.") + semantic + " is the built-in " + builtin);
      continue;
    }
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
  write_extra_attributes(d, taken);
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
  if (!material->name.empty()) m["name"] = material->name;  // flat: no instance name
  for (const auto& r : spec::required_material_members()) {
    auto it = material_map.by_semantic.find(r.semantic);
    const std::string sem = r.semantic;
    if (it == material_map.by_semantic.end() && (sem == "ambient" || sem == "specular") &&
        material_map.by_semantic.count("diffuse")) {
      // LearnOpenGL's lighting maps (the ambient reads the diffuse map too) and its basic
      // lighting (one object colour for every term).
      it = material_map.by_semantic.find("diffuse");
      d.guess("material." + sem + " is '" + it->second->name +
                  "', the diffuse colour: the material has no " + sem + " member",
              it->second->where);
    }
    if (it == material_map.by_semantic.end() && sem == "shininess") {
      const double alpha = literal_in(d.options.fragment_source, kShininessLiteral).value_or(32.0);
      m["members"]["shininess"] = {{"constant", alpha}, {"fit", true}};
      d.guess("material.shininess is the constant " + short_literal(alpha) +
              ": no shininess uniform, the fragment shader's pow() exponent");
      continue;
    }
    if (it == material_map.by_semantic.end()) {
      d.missing("material." + std::string(r.semantic) + ": '" + material->name + "' has no " +
                    spec::glsl_type_name(r.type) + " member named like it",
                material->where);
      continue;
    }
    if (material_map.score.at(it->first) == 1 && it->first == r.semantic)
      d.guess("material." + std::string(r.semantic) + " is '" + it->second->name +
                  "' (a loose synonym)",
              it->second->where);
    m["members"][r.semantic] = field_json(it->second->name, it->second->type.name);
  }
  d.out.spec["material"] = m;
  for (const auto& mem : material->members) {
    bool used = false;
    for (const auto& [k, v] : material_map.by_semantic) used = used || v == &mem;
    if (used) continue;
    auto mm = material_map.mismatch.find(mem.name);
    d.unmapped("uniform " + (material->name.empty() ? "" : material->name + ".") + mem.name + " (" +
                   mem.type.str() + ") — " +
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

// A flat light's float named like an intensity (`sunIntensity`, `lightStrength`, `lightPower`):
// the shaders multiply its diffuse and specular colours by it, the spec's "times" (a guess). A
// struct's member cannot be a "times" uniform, which is a top-level float.
void light_intensity(DraftState& d, const LightCandidate& l, const std::string& path,
                     ordered_json& members, std::set<const Member*>& used) {
  if (!l.group->name.empty()) return;
  for (const auto& mem : l.group->members) {
    if (used.count(&mem) || mem.type.name != "float" || mem.type.array_size != 0) continue;
    const std::string n = normalize_name(mem.name);
    if (!contains(n, "intensity") && !contains(n, "strength") && !contains(n, "power") &&
        !contains(n, "brightness"))
      continue;
    bool any = false;
    for (const char* colour : {"diffuse", "specular"})
      if (members.contains(colour) && !members[colour].contains("constant")) {
        members[colour]["times"] = mem.name;
        any = true;
      }
    if (!any) continue;
    used.insert(&mem);
    d.guess(path + ": the diffuse and specular colours are multiplied by '" + mem.name +
                "' (named like an intensity)",
            mem.where);
    return;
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
    if (m == l.members.by_semantic.end() && std::string(r.semantic) == "specular" &&
        l.members.by_semantic.count("diffuse")) {
      // One colour per light (`light.color`, `lightColor`): the specular reads it too.
      m = l.members.by_semantic.find("diffuse");
      d.guess(path + ".specular is '" + m->second->name +
                  "', the diffuse colour: the light has no specular colour of its own",
              m->second->where);
    }
    const std::string coefficients[] = {"constant", "linear", "quadratic"};
    const auto* vec3 = l.members.by_semantic.count("attenuation_vec3")
                           ? l.members.by_semantic.at("attenuation_vec3")
                           : nullptr;
    if (m == l.members.by_semantic.end() && vec3 != nullptr) {
      const auto at = std::find(std::begin(coefficients), std::end(coefficients), r.semantic);
      if (at != std::end(coefficients)) {
        const int c = static_cast<int>(at - std::begin(coefficients));
        members[r.semantic] = field_json(vec3->name, "vec3");
        members[r.semantic]["component"] = c;
        used.insert(vec3);
        if (c == 0)
          d.guess(path + ": '" + vec3->name + "' holds (constant, linear, quadratic) in x, y, z",
                  vec3->where);
        continue;
      }
    }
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
      if (sem == "ambient" && !conventions.global_ambient &&
          l.members.by_semantic.count("diffuse")) {
        // One colour per light, its ambient a fraction of it (`ambientStrength * lightColor`).
        const Member* colour = l.members.by_semantic.at("diffuse");
        const double k = literal_in(d.options.fragment_source, kAmbientLiteral).value_or(0.1);
        members["ambient"] = field_json(colour->name, colour->type.name);
        members["ambient"]["scale"] = k;
        d.guess(path + ".ambient is " + short_literal(k) + " × '" + colour->name +
                    "': the light has no ambient colour of its own",
                colour->where);
        continue;
      }
      d.missing(path + "." + sem + ": " + why, l.group->where);
      continue;
    }
    used.insert(m->second);
    if (l.members.score[r.semantic] == 1)
      d.guess(path + "." + r.semantic + " is '" + m->second->name + "' (a loose synonym)",
              m->second->where);
    members[r.semantic] = field_json(m->second->name, m->second->type.name);
    // One colour per light, its specular a fraction (`specularStrength * lightColor`).
    if (std::string(r.semantic) == "specular" && m->first == "diffuse")
      if (auto k = literal_in(d.options.fragment_source, kSpecularLiteral)) {
        members["specular"]["scale"] = *k;
        d.guess(path + ".specular is " + short_literal(*k) + " × '" + m->second->name +
                    "', the fragment shader's specular strength",
                m->second->where);
      }
  }
  light_intensity(d, l, path, members, used);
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
  if (!l.group->name.empty()) ordered["name"] = lj["name"];  // flat: plain uniforms
  if (!l.selector.empty())
    ordered["selector"] = {{"name", l.selector}, {"value", l.selector_value}};
  if (lj.contains("array")) ordered["array"] = lj["array"];
  ordered["members"] = lj["members"];
  if (auto c = d.light_conv.find(kind); c != d.light_conv.end()) ordered["conventions"] = c->second;
  for (const auto& mem : l.group->members) {
    if (used.count(&mem)) continue;
    if (!l.selector.empty()) {  // a struct of every kind: a member another kind reads, or its kind
      bool mapped = mem.name == l.selector;
      for (const auto& [sem, m] : l.members.by_semantic) mapped |= m == &mem;
      if (mapped || l.kind != LightKind::Spot) continue;
    }
    auto mm = l.members.mismatch.find(mem.name);
    std::string why = mem.nested ? "a nested member: the model's members are plain"
                      : mm != l.members.mismatch.end()
                          ? mm->second
                          : "no semantic of a " + std::string(spec::light_kind_name(kind)) +
                                " light under these conventions is named like it";
    const std::string whole = l.group->name.empty()
                                  ? mem.name
                                  : l.group->name + (l.group->array_size ? "[i]." : ".") + mem.name;
    d.unmapped("uniform " + whole + " (" + mem.type.str() + ") — " + why, mem.where);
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

// A sampler the model has no place for (a shadow map, a decal, an environment map): "set" gives
// it a texture of 1s, which leaves the lighting as it is where the shaders multiply by it or
// compare a depth with it; a guess, printed.
bool set_neutral_sampler(DraftState& d, Group& g) {
  const std::string t = g.type.name;
  if (g.is_struct || t.rfind("sampler", 0) != 0 || g.type.array_size != 0) return false;
  d.out.spec["set"][g.name] = 1;
  d.guess("set." + g.name + " = 1: the " + t +
              " outside the model reads a texture of 1s (white, or a depth of 1); give the "
              "texel that leaves the lighting unchanged if it is another",
          g.where);
  g.used = true;
  return true;
}

// Whatever is left.
void note_leftovers(DraftState& d) {
  for (auto& g : d.groups) {
    if (g.used || set_neutral_sampler(d, g)) continue;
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
  write_transform_products(d);
  write_transforms(d);
  write_material(d);
  write_lights(d);
  write_tail(d);
  note_leftovers(d);
}

}  // namespace fiatlux::draft::detail
