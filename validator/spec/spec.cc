#include "spec/spec.h"

namespace fiatlux::spec {

const char* glsl_type_name(GlslType t) {
  switch (t) {
    case GlslType::Bool: return "bool";
    case GlslType::Int: return "int";
    case GlslType::Float: return "float";
    case GlslType::Vec2: return "vec2";
    case GlslType::Vec3: return "vec3";
    case GlslType::Vec4: return "vec4";
    case GlslType::Mat3: return "mat3";
    case GlslType::Mat4: return "mat4";
    case GlslType::Sampler2D: return "sampler2D";
  }
  return "float";
}

std::optional<GlslType> parse_glsl_type(const std::string& s) {
  for (auto t : {GlslType::Bool, GlslType::Int, GlslType::Float, GlslType::Vec2, GlslType::Vec3,
                 GlslType::Vec4, GlslType::Mat3, GlslType::Mat4, GlslType::Sampler2D}) {
    if (s == glsl_type_name(t)) return t;
  }
  return std::nullopt;
}

const char* light_kind_name(LightKind k) {
  switch (k) {
    case LightKind::Directional: return "directional";
    case LightKind::Point: return "point";
    case LightKind::Spot: return "spot";
  }
  return "directional";
}

const char* cutoff_units_name(CutoffUnits u) {
  switch (u) {
    case CutoffUnits::kRadians: return "radians";
    case CutoffUnits::kDegrees: return "degrees";
    case CutoffUnits::kCosine: return "cosine";
  }
  return "radians";
}

std::optional<CutoffUnits> parse_cutoff_units(const std::string& name) {
  for (auto u : {CutoffUnits::kRadians, CutoffUnits::kDegrees, CutoffUnits::kCosine})
    if (name == cutoff_units_name(u)) return u;
  return std::nullopt;
}

const char* attenuation_law_name(model::AttenuationLaw law) {
  switch (law) {
    case model::AttenuationLaw::kInverseCD2: return "inverse_c_d2";
    case model::AttenuationLaw::kInverseCD: return "inverse_c_d";
    case model::AttenuationLaw::kQuadratic: return "quadratic";
    case model::AttenuationLaw::kNone: return "none";
  }
  return "inverse_c_d2";
}

std::optional<model::AttenuationLaw> parse_attenuation_law(const std::string& name) {
  for (auto law : {model::AttenuationLaw::kInverseCD2, model::AttenuationLaw::kInverseCD,
                   model::AttenuationLaw::kQuadratic, model::AttenuationLaw::kNone})
    if (name == attenuation_law_name(law)) return law;
  return std::nullopt;
}

const std::vector<std::string>& attenuation_law_names() {
  static const std::vector<std::string> names = {"inverse_c_d2", "inverse_c_d", "quadratic",
                                                 "none"};
  return names;
}

const Field* StructUniform::member(const std::string& semantic) const {
  for (const auto& m : members)
    if (m.semantic == semantic) return &m;
  return nullptr;
}

std::string StructUniform::uniform_name(const Field& m, int index) const {
  if (flat()) return index >= 0 ? m.name + "[" + std::to_string(index) + "]" : m.name;
  return (index >= 0 ? name + "[" + std::to_string(index) + "]" : name) + "." + m.name;
}

bool Spec::one_kind_at_a_time() const {
  for (size_t i = 0; i < lights.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (!lights[i].uniform.flat() && lights[i].uniform.name == lights[k].uniform.name)
        return true;
  return false;
}

const Field* Spec::attribute(const std::string& semantic) const {
  for (const auto& f : attributes)
    if (f.semantic == semantic) return &f;
  return nullptr;
}

const Field* Spec::transform(const std::string& semantic) const {
  for (const auto& f : transforms)
    if (f.semantic == semantic) return &f;
  return nullptr;
}

const Light* Spec::light(LightKind kind) const {
  for (const auto& l : lights)
    if (l.kind == kind) return &l;
  return nullptr;
}

std::vector<GlslType> declarable_types(const std::string& semantic, GlslType model, bool material) {
  const bool colour = semantic == "ambient" || semantic == "diffuse" || semantic == "specular";
  if (colour && material) return {GlslType::Vec3, GlslType::Vec4, GlslType::Sampler2D};
  if (colour || semantic == "position" || semantic == "direction")
    return {GlslType::Vec3, GlslType::Vec4};
  if (semantic == "shininess" || semantic == "exponent") return {GlslType::Float, GlslType::Int};
  if (semantic == "on") return {GlslType::Bool, GlslType::Int};
  return {model};
}

const Conventions& Spec::conventions_for(LightKind kind) const {
  const Light* l = light(kind);
  return l && l->conventions ? *l->conventions : conventions;
}

const std::vector<RequiredMember>& required_material_members() {
  static const std::vector<RequiredMember> m = {{"ambient", GlslType::Vec3},
                                                {"diffuse", GlslType::Vec3},
                                                {"specular", GlslType::Vec3},
                                                {"shininess", GlslType::Float}};
  return m;
}

std::vector<RequiredMember> required_members(LightKind kind, const Conventions& c) {
  std::vector<RequiredMember> m = {{"on", GlslType::Bool, true}};
  if (kind != LightKind::Directional) m.push_back({"position", GlslType::Vec3});
  if (kind != LightKind::Point) m.push_back({"direction", GlslType::Vec3});
  if (kind == LightKind::Spot) {
    m.push_back({"cutoff", GlslType::Float});
    if (c.smooth_cone) m.push_back({"outer_cutoff", GlslType::Float});
    // The slides' hard cone has an exponent; a smooth cone usually has none.
    m.push_back({"exponent", GlslType::Float, c.smooth_cone});
  }
  if (!c.global_ambient) m.push_back({"ambient", GlslType::Vec3});
  m.push_back({"diffuse", GlslType::Vec3});
  m.push_back({"specular", GlslType::Vec3});
  if (kind != LightKind::Directional && c.attenuation_law != model::AttenuationLaw::kNone) {
    if (c.attenuation_law == model::AttenuationLaw::kQuadratic) {
      for (const char* k : {"constant", "linear", "quadratic"}) m.push_back({k, GlslType::Float});
    } else {
      m.push_back({"attenuation", GlslType::Float});
    }
  }
  return m;
}

}  // namespace fiatlux::spec
