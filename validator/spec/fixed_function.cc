// The fixed-function built-ins of legacy GLSL that a spec may bind (spec/internal/fixed_function.h):
// gl_LightSource[i] for a light, gl_FrontMaterial for the material, gl_LightModel.ambient for the
// global ambient. A compatibility context feeds them from glLightfv, glMaterialfv and
// glLightModelfv (gl/gl_fixed_function.cc), so each member has one meaning and one type.
#include "spec/internal/fixed_function.h"

#include <map>
#include <regex>
#include <vector>

namespace fiatlux::spec {
namespace {

struct BuiltinMember {
  const char* name;
  GlslType type;
};

// The members of gl_LightSource[i] a semantic may name (GLSL 1.20 §7.5, gl_LightSourceParameters).
std::vector<BuiltinMember> light_members_for(const std::string& semantic, LightKind kind) {
  using T = GlslType;
  if (semantic == "ambient" || semantic == "diffuse" || semantic == "specular")
    return {{semantic == "ambient"   ? "ambient"
             : semantic == "diffuse" ? "diffuse"
                                     : "specular",
             T::Vec4}};
  if (semantic == "position") return {{"position", T::Vec4}};
  if (semantic == "direction")  // a directional light's direction is its position at w = 0
    return kind == LightKind::Directional ? std::vector<BuiltinMember>{{"position", T::Vec4}}
                                          : std::vector<BuiltinMember>{{"spotDirection", T::Vec3}};
  if (semantic == "cutoff") return {{"spotCutoff", T::Float}, {"spotCosCutoff", T::Float}};
  if (semantic == "exponent") return {{"spotExponent", T::Float}};
  if (semantic == "attenuation")
    return {{"constantAttenuation", T::Float},
            {"linearAttenuation", T::Float},
            {"quadraticAttenuation", T::Float}};
  if (semantic == "constant") return {{"constantAttenuation", T::Float}};
  if (semantic == "linear") return {{"linearAttenuation", T::Float}};
  if (semantic == "quadratic") return {{"quadraticAttenuation", T::Float}};
  return {};  // "on", "outer_cutoff": the fixed function has none
}

// The members of gl_FrontMaterial (gl_MaterialParameters) the model's material binds.
std::vector<BuiltinMember> material_members_for(const std::string& semantic) {
  if (semantic == "shininess") return {{"shininess", GlslType::Float}};
  if (semantic == "ambient") return {{"ambient", GlslType::Vec4}};
  if (semantic == "diffuse") return {{"diffuse", GlslType::Vec4}};
  if (semantic == "specular") return {{"specular", GlslType::Vec4}};
  return {};
}

std::string choices(const std::vector<BuiltinMember>& ms) {
  std::string s;
  for (size_t i = 0; i < ms.size(); ++i)
    s += std::string(i == 0               ? ""
                     : i + 1 == ms.size() ? " or "
                                          : ", ") +
         "\"" + ms[i].name + "\" (" + glsl_type_name(ms[i].type) + ")";
  return s;
}

// One member of a built-in struct: the built-in member its semantic stands for, in its type.
Status check_member(const std::string& owner, const Field& m,
                    const std::vector<BuiltinMember>& allowed, const Conventions& c) {
  if (m.is_constant()) return ok_status();
  if (allowed.empty())
    return make_error(ErrorKind::Input, owner + " has no member for \"" + m.semantic + "\"",
                      m.where,
                      m.semantic == "on" ? "leave \"on\" out: a light without it is always on"
                                         : "the fixed function has no smooth cone: use a light "
                                           "uniform of the course's own");
  for (const auto& b : allowed) {
    if (m.name != b.name) continue;
    if (m.type != b.type)
      return make_error(ErrorKind::Input,
                        owner + "." + m.name + " is a " + glsl_type_name(b.type) + ", not a " +
                            glsl_type_name(m.type),
                        m.where, std::string("write \"type\": \"") + glsl_type_name(b.type) + "\"");
    if (m.name == std::string("spotCutoff") && c.cutoff_units != CutoffUnits::kDegrees)
      return make_error(ErrorKind::Input, owner + ".spotCutoff is in degrees", m.where,
                        "set \"conventions\": {\"cutoff_units\": \"degrees\"}");
    if (m.name == std::string("spotCosCutoff") && c.cutoff_units != CutoffUnits::kCosine)
      return make_error(ErrorKind::Input, owner + ".spotCosCutoff is the cutoff's cosine", m.where,
                        "set \"conventions\": {\"cutoff_units\": \"cosine\"}");
    return ok_status();
  }
  return make_error(ErrorKind::Input,
                    "\"" + m.semantic + "\" of " + owner + " is not its member \"" + m.name + "\"",
                    m.where, "name " + choices(allowed));
}

}  // namespace

std::optional<int> light_source_index(const std::string& name) {
  static const std::regex re(R"(gl_LightSource\[([0-7])\])");
  std::smatch m;
  if (!std::regex_match(name, m, re)) return std::nullopt;
  return std::stoi(m[1]);
}

bool fixed_function_struct(const std::string& name) {
  return name == "gl_FrontMaterial" || light_source_index(name).has_value();
}

Status check_fixed_function(const Spec& spec) {
  const Conventions& c = spec.conventions;
  if (spec.material.name == "gl_FrontMaterial")
    for (const auto& m : spec.material.members)
      if (auto s = check_member("gl_FrontMaterial", m, material_members_for(m.semantic), c); !s)
        return s;
  std::map<int, const Light*> by_index;
  for (const auto& light : spec.lights) {
    const auto index = light_source_index(light.uniform.name);
    if (!index) continue;
    if (auto [at, fresh] = by_index.emplace(*index, &light); !fresh)
      return make_error(ErrorKind::Input,
                        "the " + std::string(light_kind_name(light.kind)) + " and the " +
                            light_kind_name(at->second->kind) + " light are both " +
                            light.uniform.name,
                        light.uniform.where, "give each light its own gl_LightSource index");
    for (const auto& m : light.uniform.members)
      if (auto s =
              check_member(light.uniform.name, m, light_members_for(m.semantic, light.kind), c);
          !s)
        return s;
  }
  if (spec.global_ambient && spec.global_ambient->name == "gl_LightModel.ambient" &&
      spec.global_ambient->type != GlslType::Vec4)
    return make_error(ErrorKind::Input, "gl_LightModel.ambient is a vec4",
                      spec.global_ambient->where, "write \"type\": \"vec4\"");
  return ok_status();
}

}  // namespace fiatlux::spec
