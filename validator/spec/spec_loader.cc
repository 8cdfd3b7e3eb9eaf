// Loads a spec: nlohmann parses, json_positions indexes, SpecReader validates with positions.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>

#include "common/limits.h"
#include "common/source.h"
#include "common/strings.h"
#include "common/glsl_version.h"
#include "spec/spec.h"
#include "spec/scenes.h"
#include "spec/internal/fixed_function.h"
#include "spec/internal/spec_sections.h"
#include "spec/internal/spec_reader.h"

namespace fiatlux::spec {
namespace {

// The spec's top-level keys, and those it must have.
const std::vector<std::string> kTopLevelKeys = {"$schema",
                                                "spec_version",
                                                "name",
                                                "description",
                                                "glsl",
                                                "files",
                                                "attributes",
                                                "transforms",
                                                "material",
                                                "lights",
                                                "conventions",
                                                "global_ambient",
                                                "tolerance",
                                                "accepted_variants",
                                                "host",
                                                "points",
                                                "scoring",
                                                "partial",
                                                "partial_round_to",
                                                "partial_rounding",
                                                "scenes",
                                                "set",
                                                "defines",
                                                "highp_terms"};
const std::vector<std::string> kRequiredKeys = {"spec_version", "name",     "glsl",  "attributes",
                                                "transforms",   "material", "lights"};

using nlohmann::json;

// The model's float quantities, which a course may keep in a component of a vec3 ("component":
// `vec3 attenuation` holding k_c, k_l, k_q; `vec3 spotParams` holding cutoff and exponent).
bool coefficient_semantic(const std::string& s) {
  return s == "attenuation" || s == "constant" || s == "linear" || s == "quadratic" ||
         s == "cutoff" || s == "outer_cutoff" || s == "exponent" || s == "shininess";
}

bool is_identifier(const std::string& s) {
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}

class Loader {
 public:
  Loader(const SpecReader& r, Spec& spec) : r_(r), spec_(spec) {}

  Status load(const json& root) {
    if (auto s = r_.check_keys(root, "", kTopLevelKeys, kRequiredKeys); !s) return s;
    auto version = r_.get_int(root, "", "spec_version", 1, 1);
    if (!version) return version.error();
    auto name = r_.get_string(root, "", "name");
    if (!name) return name.error();
    spec_.name = *name;
    if (root.contains("description")) {
      auto d = r_.get_string(root, "", "description");
      if (!d) return d.error();
      spec_.description = *d;
    }
    if (auto s = glsl(root.at("glsl"), "/glsl"); !s) return s;
    if (root.contains("files")) {
      if (auto s = files(root.at("files"), "/files"); !s) return s;
    }
    // The conventions decide which members the lights need: read them first.
    if (root.contains("conventions")) {
      if (auto s = load_conventions(r_, root.at("conventions"), "/conventions", spec_); !s)
        return s;
    }
    if (auto s = attributes(root.at("attributes"), "/attributes"); !s) return s;
    if (auto s = transforms(root.at("transforms"), "/transforms"); !s) return s;
    if (auto s = struct_uniform(root.at("material"), "/material", required_material_members(),
                                spec_.material, /*allow_array=*/false);
        !s)
      return s;
    if (auto s = lights(root.at("lights"), "/lights"); !s) return s;
    if (auto s = global_ambient(root); !s) return s;
    if (root.contains("tolerance")) {
      if (auto s = load_tolerance(r_, root.at("tolerance"), "/tolerance", spec_); !s) return s;
    }
    if (root.contains("accepted_variants")) {
      if (auto s = load_variants(r_, root.at("accepted_variants"), "/accepted_variants", spec_); !s)
        return s;
    }
    if (root.contains("host")) {
      if (auto s = load_host(r_, root.at("host"), "/host", spec_); !s) return s;
    }
    if (auto s = root.contains("points") ? load_points(r_, root.at("points"), "/points", spec_)
                                         : ok_status();
        !s)
      return s;
    if (auto s = load_scoring(r_, root, spec_); !s) return s;
    if (root.contains("set")) {
      if (auto s = load_set(r_, root.at("set"), "/set", spec_.set); !s) return s;
    }
    if (root.contains("scenes")) {
      if (auto s = load_scenes(r_, root.at("scenes"), spec_); !s) return s;
    }
    if (root.contains("defines")) {
      if (auto s = defines(root.at("defines"), "/defines"); !s) return s;
    }
    if (root.contains("highp_terms")) {
      if (auto s = highp_terms(root.at("highp_terms"), "/highp_terms"); !s) return s;
    }
    if (auto s = check_fixed_function(spec_); !s) return s;
    return unique_names(spec_);
  }

 private:
  // The transforms the program takes: model, view, projection and eye, or in their place the
  // products a course passes (modelview, mvp, view_projection) and a normal matrix (mat3 or mat4,
  // of the model or of the modelview). Every one is optional but the program must reach clip
  // space, and see world space (lights in world space: the model matrix) or view space (the
  // modelview, or model and view). Lighting in view space needs no camera position.
  Status transforms(const json& j, const std::string& ptr) {
    const std::vector<std::string> all = {
        "model",           "view",          "projection",        "eye", "modelview", "mvp",
        "view_projection", "normal_matrix", "view_normal_matrix"};
    std::vector<std::string> optional = all;
    if (!spec_.conventions.lights_in_view_space)
      optional.erase(std::find(optional.begin(), optional.end(), "eye"));
    if (auto s = fields(j, ptr, all, spec_.transforms, false, optional); !s) return s;
    auto has = [&](const char* t) { return spec_.transform(t) != nullptr; };
    const bool clip = has("mvp") || (has("view_projection") && has("model")) ||
                      (has("projection") && (has("modelview") || (has("view") && has("model"))));
    const bool view = has("modelview") || (has("model") && has("view"));
    const bool lit = spec_.conventions.lights_in_view_space ? view : has("model");
    if (!clip || !lit)
      return r_.error_at(ptr,
                         !clip ? "the transforms do not take a vertex to clip space"
                         : spec_.conventions.lights_in_view_space
                             ? "lighting in view space needs \"modelview\", or "
                               "\"model\" and \"view\""
                             : "lighting in world space needs \"model\"",
                         "give \"model\", \"view\" and \"projection\", or the products the "
                         "program takes (\"modelview\", \"mvp\", \"view_projection\")");
    for (const auto& f : spec_.transforms) {
      const bool normal = f.semantic == "normal_matrix" || f.semantic == "view_normal_matrix";
      const bool ok = f.semantic == "eye" ? f.type == GlslType::Vec3 || f.type == GlslType::Vec4
                      : normal            ? f.type == GlslType::Mat3 || f.type == GlslType::Mat4
                                          : f.type == GlslType::Mat4;
      if (!ok)
        return r_.error_at(SpecReader::child(SpecReader::child(ptr, f.semantic), "type"),
                           "the model needs \"" + f.semantic + "\" to be a " +
                               (f.semantic == "eye" ? "vec3 or a vec4"
                                : normal            ? "mat3 or a mat4"
                                                    : "mat4") +
                               ", not a " + glsl_type_name(f.type));
    }
    return ok_status();
  }

  // "global_ambient": present exactly when "conventions": {"ambient": "global"}.
  Status global_ambient(const json& root) {
    if (spec_.conventions.global_ambient != root.contains("global_ambient")) {
      return spec_.conventions.global_ambient
                 ? r_.error_at("",
                               "\"conventions\": {\"ambient\": \"global\"} needs a top-level "
                               "\"global_ambient\" uniform",
                               "for example \"global_ambient\": {\"name\": \"ambientLight\", "
                               "\"type\": \"vec3\"}")
                 : r_.error_at(
                       "/global_ambient",
                       "\"global_ambient\" needs \"conventions\": {\"ambient\": \"global\"}",
                       "remove it, or set the convention");
    }
    if (root.contains("global_ambient")) {
      auto f = field(root.at("global_ambient"), "/global_ambient", "global_ambient", false);
      if (!f) return f.error();
      if (f->type != GlslType::Vec3 && f->type != GlslType::Vec4)
        return r_.error_at("/global_ambient/type",
                           "the global ambient light must be a vec3 or a vec4");
      spec_.global_ambient = *f;
    }
    return ok_status();
  }

  Status glsl(const json& j, const std::string& ptr) {
    if (auto s = r_.check_keys(j, ptr, {"versions", "profiles"}, {"versions"}); !s) return s;
    const auto& versions = j.at("versions");
    const std::string vptr = SpecReader::child(ptr, "versions");
    spec_.versions_where = r_.value_location(vptr);
    if (!versions.is_array() || versions.empty()) {
      return r_.error_at(vptr, "\"versions\" must be a non-empty array of #version numbers",
                         "for example [330, 400, 410, 420, 430, 440, 450, 460]");
    }
    for (size_t i = 0; i < versions.size(); ++i) {
      const std::string ip = vptr + "/" + std::to_string(i);
      const long long n = versions[i].is_number_integer() ? versions[i].get<long long>() : 0;
      if (!is_desktop_version(static_cast<int>(n)) && !is_es_version(static_cast<int>(n))) {
        return r_.error_at(ip, "not a GLSL version: " + versions[i].dump(),
                           "use one of 110 120 130 140 150 330 400 410 420 430 440 450 460 "
                           "(desktop GLSL) or 100 300 310 320 (GLSL ES)");
      }
      spec_.glsl_versions.push_back(static_cast<int>(n));
    }
    if (j.contains("profiles")) {
      const auto& p = j.at("profiles");
      const std::string pp = SpecReader::child(ptr, "profiles");
      if (!p.is_array()) return r_.error_at(pp, "\"profiles\" must be an array of strings");
      for (size_t i = 0; i < p.size(); ++i) {
        if (!p[i].is_string() || (p[i] != "core" && p[i] != "compatibility" && p[i] != "es")) {
          return r_.error_at(pp + "/" + std::to_string(i),
                             "a profile is \"core\", \"compatibility\" or \"es\"");
        }
        spec_.glsl_profiles.push_back(p[i].get<std::string>());
      }
    } else {
      // Each version in the profile its #version line means without a word: 330 core, 120
      // (legacy: compatibility), 100 and 300 es.
      for (int v : spec_.glsl_versions) {
        const std::string name = glsl_profile_name(profile_of(v, ""));
        if (std::find(spec_.glsl_profiles.begin(), spec_.glsl_profiles.end(), name) ==
            spec_.glsl_profiles.end())
          spec_.glsl_profiles.push_back(name);
      }
    }
    return ok_status();
  }

  Status defines(const json& j, const std::string& ptr) {
    if (!j.is_object()) {
      return r_.error_at(ptr, "\"defines\" must be an object of macro names and values",
                         "for example {\"NUM_POINT_LIGHTS\": 4}");
    }
    for (const auto& [name, value] : j.items()) {
      if (SpecReader::is_note_key(name)) continue;
      const std::string at = SpecReader::child(ptr, name);
      if (!is_macro_name(name)) {
        return r_.error_at(at, "not a macro name: \"" + name + "\"",
                           "a macro name is letters, digits and _, not starting with a digit, "
                           "and not starting with GL_");
      }
      std::string text;
      if (value.is_number_integer()) text = std::to_string(value.get<long long>());
      else if (value.is_number()) text = format_double(value.get<double>());
      else if (value.is_string() && value.get<std::string>().find('\n') == std::string::npos)
        text = value.get<std::string>();
      else return r_.error_at(at, "a define's value is a number or a one-line string");
      spec_.defines.push_back({name, text});
    }
    return ok_status();
  }

  static bool is_macro_name(const std::string& n) {
    if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0])) || n.rfind("GL_", 0) == 0)
      return false;
    return std::all_of(n.begin(), n.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
    });
  }

  Status files(const json& j, const std::string& ptr) {
    if (auto s = r_.check_keys(j, ptr, {"vertex", "fragment", "both", "extract"}, {}); !s) return s;
    if (j.contains("both") && (j.contains("vertex") || j.contains("fragment"))) {
      return r_.error_at(SpecReader::child(ptr, "both"),
                         "\"both\" names the one file holding both stages: give it, or "
                         "\"vertex\" and \"fragment\", not both");
    }
    for (auto [key, dest] :
         {std::pair{"vertex", &spec_.vertex_file}, std::pair{"fragment", &spec_.fragment_file},
          std::pair{"both", &spec_.vertex_file}}) {
      if (!j.contains(key)) continue;
      auto v = r_.get_string(j, ptr, key);
      if (!v) return v.error();
      if (v->find('/') != std::string::npos || *v == "." || *v == "..") {
        return r_.error_at(SpecReader::child(ptr, key),
                           "a submission's file name must be a plain name, not a path");
      }
      *dest = *v;
      if (std::string(key) == "both") spec_.fragment_file = *v;
    }
    if (j.contains("extract")) {
      auto e = r_.get_string(j, ptr, "extract");
      if (!e) return e.error();
      if (*e != "js" && *e != "html") {
        return r_.error_at(SpecReader::child(ptr, "extract"),
                           "\"extract\" is \"js\" (template literals of a script) or \"html\" "
                           "(x-shader script elements of a page)");
      }
      if (!j.contains("both")) {
        return r_.error_at(SpecReader::child(ptr, "extract"),
                           "\"extract\" reads the one file \"both\" names",
                           "add \"both\": \"main.js\" (the file's name in each submission)");
      }
      spec_.extract = *e;
    }
    return ok_status();
  }

  // {"semantic": {"name": ..., "type": ..., ["location": N]}}: every semantic in `required`, less
  // the `optional` ones, which may be left out.
  Status fields(const json& j, const std::string& ptr, const std::vector<std::string>& required,
                std::vector<Field>& out, bool attribute,
                const std::vector<std::string>& optional = {}) {
    std::vector<std::string> needed;
    for (const auto& s : required)
      if (std::find(optional.begin(), optional.end(), s) == optional.end()) needed.push_back(s);
    if (auto s = r_.check_keys(j, ptr, required, needed); !s) return s;
    for (const auto& semantic : required) {
      if (!j.contains(semantic)) continue;
      auto f = field(j.at(semantic), SpecReader::child(ptr, semantic), semantic, attribute);
      if (!f) return f.error();
      out.push_back(*f);
    }
    return ok_status();
  }

  // The vertex inputs: "position" and "normal", which the probes feed; "texcoord", the
  // coordinates the material's textures are read at (every vertex gets "value", by default
  // [0.5, 0.5]: the textures are constant); and any other input the shaders read, named by a key of
  // the course's choosing, with the "value" every vertex gets (a colour, a tangent).
  Status attributes(const json& j, const std::string& ptr) {
    if (!j.is_object()) return r_.error_at(ptr, "\"attributes\" must be an object");
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items())
      if (!SpecReader::is_note_key(k)) keys.push_back(k);
    if (auto s = r_.check_keys(j, ptr, keys, {"position", "normal"}); !s) return s;
    json model = json::object();
    for (const char* k : {"position", "normal"}) model[k] = j.at(k);
    if (auto s = fields(model, ptr, {"position", "normal"}, spec_.attributes, true); !s) return s;
    for (const auto& k : keys) {
      if (k == "position" || k == "normal") continue;
      const std::string p = SpecReader::child(ptr, k);
      auto f = field(j.at(k), p, k, true, {"value"});
      if (!f) return f.error();
      const int n = f->type == GlslType::Float  ? 1
                    : f->type == GlslType::Vec2 ? 2
                    : f->type == GlslType::Vec3 ? 3
                    : f->type == GlslType::Vec4 ? 4
                                                : 0;
      if (n == 0)
        return r_.error_at(SpecReader::child(p, "type"),
                           "a vertex input outside the model must be a float or a vector",
                           "the host feeds it a constant: use float, vec2, vec3 or vec4");
      const json* v = j.at(k).contains("value") ? &j.at(k).at("value") : nullptr;
      if (v == nullptr && k != "texcoord")
        return r_.error_at(p, "the vertex input \"" + k + "\" needs a \"value\"",
                           "give the constant every vertex gets, for example [1, 1, 1] for a "
                           "colour; the probes feed only \"position\" and \"normal\"");
      if (v == nullptr) {
        f->value.assign(static_cast<size_t>(n), 0.5);
      } else {
        const bool numbers = v->is_array() && v->size() == static_cast<size_t>(n) &&
                             std::all_of(v->begin(), v->end(), [](const json& x) {
                               return x.is_number() && std::isfinite(x.get<double>());
                             });
        if (!numbers && !(n == 1 && v->is_number()))
          return r_.error_at(SpecReader::child(p, "value"),
                             "\"value\" must hold " + std::to_string(n) + " finite number" +
                                 (n == 1 ? "" : "s") + " for a " + glsl_type_name(f->type));
        if (v->is_number()) f->value = {v->get<double>()};
        else
          for (const auto& x : *v) f->value.push_back(x.get<double>());
      }
      spec_.attributes.push_back(*f);
    }
    return ok_status();
  }

  Expected<Field> field(const json& j, const std::string& ptr, const std::string& semantic,
                        bool attribute, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> keys = {"name", "type", "required"};
    if (attribute) keys.push_back("location");
    keys.insert(keys.end(), extra.begin(), extra.end());
    if (auto s = r_.check_keys(j, ptr, keys, {"name", "type"}); !s) return s.error();
    Field f;
    f.semantic = semantic;
    f.where = r_.value_location(ptr);
    auto name = r_.get_string(j, ptr, "name");
    if (!name) return name.error();
    // gl_LightModel.ambient: legacy GLSL's global ambient, fed by glLightModelfv.
    const bool builtin = semantic == "global_ambient" && *name == "gl_LightModel.ambient";
    // "Camera.view": a member of a uniform block, as GL names it (the block's name, not its
    // instance's); the host fills the block's buffer. Struct members are checked further in
    // struct_uniform.
    static const std::regex block_member("[A-Za-z_][A-Za-z0-9_]*\\.[A-Za-z_][A-Za-z0-9_]*");
    if (!is_identifier(*name) && !builtin &&
        (attribute || !std::regex_match(*name, block_member))) {
      return r_.error_at(SpecReader::child(ptr, "name"),
                         "\"" + *name + "\" is not a GLSL identifier",
                         attribute ? "" : "a uniform block's member is written Block.member");
    }
    f.name = *name;
    auto type = r_.get_choice(
        j, ptr, "type",
        {"bool", "int", "float", "vec2", "vec3", "vec4", "mat3", "mat4", "sampler2D"});
    if (!type) return type.error();
    f.type = *parse_glsl_type(*type);
    if (attribute && j.contains("location")) {
      auto loc = r_.get_int(j, ptr, "location", 0, 15);
      if (!loc) return loc.error();
      f.location = *loc;
    }
    if (j.contains("required")) {
      auto req = r_.get_bool(j, ptr, "required");
      if (!req) return req.error();
      f.required = *req;
    }
    return f;
  }

  // A struct member: a uniform (a colour may add "scale" and "times"), or {"constant": ...} for a
  // quantity the shaders hard-code (colours, shininess, the attenuation coefficients, the
  // exponent).
  Expected<Field> member_field(const json& j, const std::string& ptr, const RequiredMember& m) {
    const std::string sem = m.semantic;
    const bool colour = sem == "ambient" || sem == "diffuse" || sem == "specular";
    const bool may_be_constant = colour || sem == "shininess" || sem == "attenuation" ||
                                 sem == "constant" || sem == "linear" || sem == "quadratic" ||
                                 sem == "exponent";
    if (j.is_object() && j.contains("constant")) {
      if (!may_be_constant)
        return r_.error_at(SpecReader::child(ptr, "constant"),
                           "\"" + sem + "\" cannot be a constant",
                           "constants are for colours, shininess, the attenuation coefficients "
                           "and the spot exponent; give it a uniform {\"name\", \"type\"}");
      std::vector<std::string> keys = {"constant"};
      if (sem == "shininess") keys.push_back("fit");
      if (auto s = r_.check_keys(j, ptr, keys, {"constant"}); !s) return s.error();
      return constant_field(j, ptr, m);
    }
    const bool coefficient = coefficient_semantic(sem);
    auto f = field(j, ptr, sem, false,
                   colour        ? std::vector<std::string>{"scale", "times"}
                   : coefficient ? std::vector<std::string>{"component"}
                                 : std::vector<std::string>{});
    if (!f) return f;
    if (j.contains("component")) {
      auto c = r_.get_int(j, ptr, "component", 0, 2);
      if (!c) return c.error();
      if (f->type != GlslType::Vec3)
        return r_.error_at(SpecReader::child(ptr, "type"),
                           "a \"component\" is one of a vec3 uniform's three",
                           "give the vec3 uniform's type, \"vec3\"");
      f->component = *c;
    }
    if (j.contains("scale")) {
      auto sc = r_.get_number(j, ptr, "scale", 0.0, 1e30);
      if (!sc) return sc.error();
      if (*sc <= 0.0)
        return r_.error_at(SpecReader::child(ptr, "scale"), "a scale must be above 0",
                           "write the number the shaders multiply the uniform by, such as 0.1");
      f->scale = *sc;
    }
    if (j.contains("times")) {
      auto t = r_.get_string(j, ptr, "times");
      if (!t) return t.error();
      if (!is_identifier(*t))
        return r_.error_at(SpecReader::child(ptr, "times"),
                           "\"" + *t + "\" is not a GLSL identifier",
                           "name the float uniform the colour is multiplied by");
      f->times = *t;
    }
    return f;
  }

  // {"constant": 32} or, for a colour, {"constant": [0.5, 0.5, 0.5]} (a number is grey).
  Expected<Field> constant_field(const json& j, const std::string& ptr, const RequiredMember& m) {
    Field f;
    f.semantic = m.semantic;
    f.type = m.type;
    f.where = r_.value_location(ptr);
    const std::string cp = SpecReader::child(ptr, "constant");
    const auto& c = j.at("constant");
    const bool vec = m.type == GlslType::Vec3;
    std::vector<double> v;
    if (c.is_number()) {
      v.assign(vec ? 3 : 1, c.get<double>());
    } else if (vec && c.is_array() && c.size() == 3 &&
               std::all_of(c.begin(), c.end(), [](const json& x) { return x.is_number(); })) {
      for (const auto& x : c) v.push_back(x.get<double>());
    } else {
      return r_.error_at(cp,
                         std::string("\"") + m.semantic + "\" needs a constant " +
                             (vec ? "colour: a number or three" : "number"),
                         vec ? "for example [0.5, 0.5, 0.5]" : "for example 32");
    }
    for (double x : v)
      if (!std::isfinite(x) || x < 0.0)
        return r_.error_at(cp, "a constant must be a finite number ≥ 0");
    if (m.semantic == std::string("shininess") && v[0] <= 0.0)
      return r_.error_at(cp, "a constant shininess must be above 0");
    f.constant = v;
    if (j.contains("fit")) {
      auto fit = r_.get_bool(j, ptr, "fit");
      if (!fit) return fit.error();
      f.fit = *fit;
    }
    return f;
  }

  // `allow_array`: a light, which may also carry its own "conventions" (read by lights()) and
  // whose members follow `conventions`.
  Status struct_uniform(const json& j, const std::string& ptr,
                        const std::vector<RequiredMember>& required, StructUniform& out,
                        bool allow_array, const Conventions* conventions = nullptr) {
    std::vector<std::string> keys = {"name", "members"};
    if (allow_array) keys.insert(keys.end(), {"array", "conventions", "selector"});
    if (auto s = r_.check_keys(j, ptr, keys, {"members"}); !s) return s;
    out.where = r_.value_location(ptr);
    if (j.contains("name")) {  // without one, flat: each member a top-level uniform of its name
      auto name = r_.get_string(j, ptr, "name");
      if (!name) return name.error();
      // gl_LightSource[i]: one of legacy GLSL's fixed-function lights (spec/fixed_function.cc).
      const bool light_source = light_source_index(*name).has_value();
      if (!is_identifier(*name) && !(light_source && allow_array)) {
        return r_.error_at(SpecReader::child(ptr, "name"),
                           "\"" + *name + "\" is not a GLSL identifier",
                           name->rfind("gl_LightSource", 0) == 0
                               ? "name one fixed-function light, gl_LightSource[0] to [7]"
                               : "");
      }
      if (light_source && j.contains("array"))
        return r_.error_at(SpecReader::child(ptr, "array"),
                           "\"" + *name + "\" is one light, not an array",
                           "give each kind of light its own gl_LightSource index");
      out.name = *name;
    }
    const std::string mptr = SpecReader::child(ptr, "members");
    std::vector<std::string> semantics;
    for (const auto& m : required) semantics.push_back(m.semantic);
    const auto& members = j.at("members");
    std::vector<std::string> needed;
    for (const auto& m : required)
      if (!m.optional) needed.push_back(m.semantic);
    if (auto s = r_.check_keys(members, mptr, semantics, needed); !s) {
      Error e = s.error();
      if (std::string why =
              convention_reason(conventions ? *conventions : spec_.conventions, e.message);
          !why.empty())
        e.hint = why + (e.hint.empty() ? "" : "; " + e.hint);
      return e;
    }
    for (const auto& m : required) {
      if (m.optional && !members.contains(m.semantic)) continue;
      const std::string fp = SpecReader::child(mptr, m.semantic);
      auto f = member_field(members.at(m.semantic), fp, m);
      if (!f) return f.error();
      if (!out.flat() && f->name.find('.') != std::string::npos)
        return r_.error_at(SpecReader::child(fp, "name"),
                           "\"" + f->name + "\" is not a member name of the struct",
                           "a struct's member is one identifier; Block.member names a plain "
                           "uniform (a flat material or light, a transform)");
      if (f->is_constant()) {
        out.members.push_back(*f);
        continue;
      }
      if (auto s = member_type(m, *f, fp, &out == &spec_.material); !s) return s;
      out.members.push_back(*f);
    }
    if (j.contains("array"))
      return light_array(j.at("array"), SpecReader::child(ptr, "array"), out);
    return ok_status();
  }

  // A member's declared type must be one spec::declarable_types allows for its quantity.
  Status member_type(const RequiredMember& m, const Field& f, const std::string& fp,
                     bool material) {
    const auto types = declarable_types(m.semantic, m.type, material);
    if (f.component >= 0 || std::find(types.begin(), types.end(), f.type) != types.end())
      return ok_status();
    auto a = [](GlslType t) {
      return std::string(t == GlslType::Int ? "an " : "a ") + glsl_type_name(t);
    };
    std::string names;
    for (size_t i = 0; i < types.size(); ++i)
      names += std::string(i == 0 ? "" : i + 1 == types.size() ? " or " : ", ") + a(types[i]);
    if (coefficient_semantic(m.semantic)) names += ", or one \"component\" of a vec3";
    return r_.error_at(
        SpecReader::child(fp, "type"),
        "the model needs \"" + std::string(m.semantic) + "\" to be " + names + ", not " + a(f.type),
        coefficient_semantic(m.semantic)
            ? "a float held in a vec3 names its \"component\" (0, 1 or 2)"
            : "");
  }

  // "array": {"size": N, "count": {"name", "type": "int"}?}: an array of lights.
  Status light_array(const json& a, const std::string& ap, StructUniform& out) {
    if (auto s = r_.check_keys(a, ap, {"size", "count"}, {"size"}); !s) return s;
    auto size = r_.get_int(a, ap, "size", 1, 64);
    if (!size) return size.error();
    out.array_size = *size;
    if (!a.contains("count")) return ok_status();
    auto c = field(a.at("count"), SpecReader::child(ap, "count"), "count", false);
    if (!c) return c.error();
    if (c->type != GlslType::Int)
      return r_.error_at(SpecReader::child(SpecReader::child(ap, "count"), "type"),
                         "a light count uniform must be an int");
    out.count = *c;
    return ok_status();
  }

  // "highp_terms": ["specular", ...]: terms a GLSL ES fragment shader must compute at highp.
  Status highp_terms(const json& j, const std::string& ptr) {
    if (!j.is_array())
      return r_.error_at(ptr, "\"highp_terms\" must be an array of term ids",
                         "for example [\"specular\"]");
    spec_.highp_where = r_.value_location(ptr);
    const auto& ids = scored_term_ids();
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string p = ptr + "/" + std::to_string(i);
      const std::string id = j[i].is_string() ? j[i].get<std::string>() : "";
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
        std::string all;
        for (const auto& t : ids) all += (all.empty() ? "" : ", ") + t;
        return r_.error_at(p, "\"" + id + "\" is not a term fiatlux checks", "one of " + all);
      }
      if (std::find(spec_.highp_terms.begin(), spec_.highp_terms.end(), id) ==
          spec_.highp_terms.end())
        spec_.highp_terms.push_back(id);
    }
    return ok_status();
  }

  Status lights(const json& j, const std::string& ptr) {
    if (auto s = r_.check_keys(j, ptr, {"directional", "point", "spot"}, {}); !s) return s;
    if (j.empty()) {
      return r_.error_at(ptr, "\"lights\" declares no light",
                         "declare at least one of \"directional\", \"point\", \"spot\"");
    }
    for (auto kind : {LightKind::Directional, LightKind::Point, LightKind::Spot}) {
      const char* key = light_kind_name(kind);
      if (!j.contains(key)) continue;
      Light light;
      light.kind = kind;
      const std::string lp = SpecReader::child(ptr, key);
      if (j.at(key).is_object() && j.at(key).contains("conventions")) {
        if (auto s = load_light_conventions(r_, j.at(key).at("conventions"),
                                            SpecReader::child(lp, "conventions"), spec_, light);
            !s)
          return s;
      }
      const Conventions& c = light.conventions ? *light.conventions : spec_.conventions;
      if (auto s = struct_uniform(j.at(key), lp, required_members(kind, c), light.uniform,
                                  /*allow_array=*/true, &c);
          !s)
        return s;
      if (j.at(key).contains("selector"))
        if (auto s = selector(j.at(key).at("selector"), SpecReader::child(lp, "selector"), light);
            !s)
          return s;
      spec_.lights.push_back(std::move(light));
    }
    lift_spot_cone();
    return ok_status();
  }

  // "selector": {"name": "type", "value": 1}: the int member that says which kind the struct is.
  Status selector(const json& j, const std::string& ptr, Light& light) {
    if (auto s = r_.check_keys(j, ptr, {"name", "value"}, {"name", "value"}); !s) return s;
    auto name = r_.get_string(j, ptr, "name");
    if (!name) return name.error();
    if (!is_identifier(*name))
      return r_.error_at(SpecReader::child(ptr, "name"),
                         "\"" + *name + "\" is not a GLSL identifier",
                         "name the struct's int member that selects the kind, such as \"type\"");
    auto value = r_.get_int(j, ptr, "value", -1000000, 1000000);
    if (!value) return value.error();
    if (light.uniform.flat())
      return r_.error_at(ptr, "a kind selector is a member of the light's struct",
                         "give the light its struct's instance name, \"name\"");
    for (const auto& m : light.uniform.members)
      if (!m.is_constant() && m.name == *name)
        return r_.error_at(SpecReader::child(ptr, "name"),
                           "\"" + *name + "\" is also the light's \"" + m.semantic + "\"",
                           "the selector is a member of its own");
    light.uniform.selector = Selector{*name, *value, r_.value_location(ptr)};
    return ok_status();
  }

  // The cone keys concern the spot alone: a spot's own are the spec's, so that every reader of
  // the spec-wide cone (the harness's cutoff encoding, the model) sees the spot's.
  void lift_spot_cone() {
    const Light* spot = spec_.light(LightKind::Spot);
    if (!spot || !spot->conventions) return;
    const Conventions& own = *spot->conventions;
    auto lift = [&](Conventions& c) {
      c.smooth_cone = own.smooth_cone;
      c.cutoff_units = own.cutoff_units;
      c.ambient_cut_by_cone = own.ambient_cut_by_cone;
    };
    lift(spec_.conventions);
    for (auto& l : spec_.lights)
      if (l.conventions) lift(*l.conventions);
  }

  const SpecReader& r_;
  Spec& spec_;
};

// nlohmann's message is "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
// error while parsing value - invalid literal; last read: 'x'"; keep the part after the position.
std::string syntax_message(const std::string& what) {
  auto colon = what.find(": ");
  std::string msg = colon == std::string::npos ? what : what.substr(colon + 2);
  return "JSON " + msg;
}

}  // namespace

const std::vector<std::string>& scored_term_ids() {
  static const std::vector<std::string> ids = {
      "ambient",          "diffuse", "specular",      "attenuation", "spot",    "on_flags",
      "normal_transform", "sum",     "interpolation", "elements",    "position"};
  return ids;
}

Expected<Spec> parse_spec(const std::string& path, const std::string& text) {
  if (auto deep = limits::json_depth_exceeded(text, limits::kMaxJsonDepth))
    return make_error(ErrorKind::Input,
                      "JSON nested more than " + std::to_string(limits::kMaxJsonDepth) +
                          " levels deep (arrays and objects)",
                      location_of_offset(path, text, *deep), "a spec needs only a few levels");
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is the 1-based offset of the last character read. When that closes a string
    // token, point at the token's opening quote instead: that is where the reader looks.
    size_t offset = e.byte > 0 ? std::min<size_t>(e.byte - 1, text.size()) : 0;
    if (offset < text.size() && text[offset] == '"' && offset > 0) {
      size_t open = offset - 1;
      while (open > 0 && !(text[open] == '"' && text[open - 1] != '\\')) --open;
      if (text[open] == '"') offset = open;
    }
    return make_error(ErrorKind::Input, syntax_message(e.what()),
                      location_of_offset(path, text, offset),
                      "fix the JSON syntax (a missing comma or quote is the usual cause)");
  } catch (const json::out_of_range& e) {  // 406, a number beyond a double: "1e309" (fuzz-found)
    const std::string what = e.what();
    const size_t q1 = what.find('\''), q2 = what.rfind('\'');
    const std::string number = q1 < q2 ? what.substr(q1 + 1, q2 - q1 - 1) : "";
    const size_t at = number.empty() ? std::string::npos : text.find(number);
    return make_error(ErrorKind::Input, "number '" + number + "' is out of range (beyond a double)",
                      at == std::string::npos ? Location{path} : location_of_offset(path, text, at),
                      "write a number a double can hold");
  }
  auto positions = index_json_positions(path, text);
  if (!positions) return positions.error();
  SpecReader reader(path, text, std::move(*positions));
  if (!root.is_object()) return reader.error_at("", "a spec must be a JSON object");
  Spec spec;
  spec.path = path;
  Loader loader(reader, spec);
  if (auto s = loader.load(root); !s) return s.error();
  return spec;
}

Expected<Spec> load_spec(const std::string& path) {
  auto file = load_text_file(path, "spec", SourceLimits{limits::kMaxSpecBytes, false});
  if (!file) return file.error();
  return parse_spec(path, file->text);
}

}  // namespace fiatlux::spec
