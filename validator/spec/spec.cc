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
  }
  return "float";
}

std::optional<GlslType> parse_glsl_type(const std::string& s) {
  for (auto t : {GlslType::Bool, GlslType::Int, GlslType::Float, GlslType::Vec2, GlslType::Vec3,
                 GlslType::Vec4, GlslType::Mat3, GlslType::Mat4}) {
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

const Field* StructUniform::member(const std::string& semantic) const {
  for (const auto& m : members)
    if (m.semantic == semantic) return &m;
  return nullptr;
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

const std::vector<RequiredMember>& required_material_members() {
  static const std::vector<RequiredMember> m = {{"ambient", GlslType::Vec3},
                                                {"diffuse", GlslType::Vec3},
                                                {"specular", GlslType::Vec3},
                                                {"shininess", GlslType::Float}};
  return m;
}

const std::vector<RequiredMember>& required_members(LightKind kind) {
  static const std::vector<RequiredMember> dir = {
      {"on", GlslType::Bool},      {"direction", GlslType::Vec3}, {"ambient", GlslType::Vec3},
      {"diffuse", GlslType::Vec3}, {"specular", GlslType::Vec3}};
  static const std::vector<RequiredMember> point = {
      {"on", GlslType::Bool},       {"position", GlslType::Vec3}, {"ambient", GlslType::Vec3},
      {"diffuse", GlslType::Vec3},  {"specular", GlslType::Vec3},
      {"attenuation", GlslType::Float}};
  static const std::vector<RequiredMember> spot = {
      {"on", GlslType::Bool},          {"position", GlslType::Vec3}, {"direction", GlslType::Vec3},
      {"cutoff", GlslType::Float},     {"exponent", GlslType::Float}, {"ambient", GlslType::Vec3},
      {"diffuse", GlslType::Vec3},     {"specular", GlslType::Vec3},
      {"attenuation", GlslType::Float}};
  switch (kind) {
    case LightKind::Directional: return dir;
    case LightKind::Point: return point;
    case LightKind::Spot: return spot;
  }
  return dir;
}

}  // namespace fiatlux::spec
