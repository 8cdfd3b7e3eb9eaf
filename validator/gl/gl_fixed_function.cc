// GlBackend::set_fixed_function: the light, material and light-model state of a
// compatibility-profile context, which legacy GLSL reads as gl_LightSource[i], gl_FrontMaterial
// (and gl_FrontLightProduct[i], derived from the two) and gl_LightModel.ambient. The host's value
// is the shader's: a light's position and spot direction are given with the modelview matrix at
// identity (glLightfv transforms them by the modelview current at the call), so they reach the
// shader as sent — eye-space values, for a course that lights in eye space.
#include <glad/gl.h>

#include <cmath>
#include <regex>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

struct LightParameter {
  const char* member;
  GLenum pname;
  int components;
};

constexpr LightParameter kLightParameters[] = {
    {"ambient", GL_AMBIENT, 4},
    {"diffuse", GL_DIFFUSE, 4},
    {"specular", GL_SPECULAR, 4},
    {"position", GL_POSITION, 4},
    {"spotDirection", GL_SPOT_DIRECTION, 3},
    {"spotExponent", GL_SPOT_EXPONENT, 1},
    {"spotCutoff", GL_SPOT_CUTOFF, 1},
    {"spotCosCutoff", GL_SPOT_CUTOFF, 1},  // given as the cosine, set as its angle in degrees
    {"constantAttenuation", GL_CONSTANT_ATTENUATION, 1},
    {"linearAttenuation", GL_LINEAR_ATTENUATION, 1},
    {"quadraticAttenuation", GL_QUADRATIC_ATTENUATION, 1},
};

constexpr LightParameter kMaterialParameters[] = {
    {"ambient", GL_AMBIENT, 4},   {"diffuse", GL_DIFFUSE, 4},     {"specular", GL_SPECULAR, 4},
    {"emission", GL_EMISSION, 4}, {"shininess", GL_SHININESS, 1},
};

template <size_t N>
const LightParameter* find_parameter(const LightParameter (&table)[N], const std::string& m) {
  for (const auto& p : table)
    if (m == p.member) return &p;
  return nullptr;
}

// The value's floats as the parameter takes them: a vec3 colour gets alpha 1, a vec3 position
// w = 1 (the harness sends a vec4 where the spec declares one).
bool parameter_floats(const LightParameter& p, const UniformValue& v, GLfloat out[4]) {
  const int n = value_type_components(v.type);
  if (v.count != 1 || v.type == ValueType::Bool || v.type == ValueType::Int) return false;
  if (n != p.components && !(p.components == 4 && n == 3)) return false;
  for (int i = 0; i < 4; ++i) out[i] = i < n ? v.f[static_cast<size_t>(i)] : 1.0f;
  return true;
}

}  // namespace

bool GlBackend::set_fixed_function(const std::string& name, const UniformValue& value,
                                   bool* handled) {
  static const std::regex light(R"(gl_LightSource\[([0-7])\]\.(\w+))");
  static const std::regex material(R"(gl_FrontMaterial\.(\w+))");
  std::smatch m;
  const bool is_light = std::regex_match(name, m, light);
  const bool is_material = !is_light && std::regex_match(name, m, material);
  const bool is_model = name == "gl_LightModel.ambient";
  *handled = is_light || is_material || is_model;
  if (!*handled) return false;
  if (info_.api != ContextApi::Compatibility) return false;
  const LightParameter model_ambient{"ambient", GL_LIGHT_MODEL_AMBIENT, 4};
  const LightParameter* p = is_model   ? &model_ambient
                            : is_light ? find_parameter(kLightParameters, m[2].str())
                                       : find_parameter(kMaterialParameters, m[1].str());
  GLfloat v[4];
  if (p == nullptr || !parameter_floats(*p, value, v)) return false;
  drain_errors();
  if (is_model) {
    gl_->LightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
  } else if (is_material) {
    gl_->Materialfv(GL_FRONT_AND_BACK, p->pname, v);
  } else {
    const GLenum which = GL_LIGHT0 + static_cast<GLenum>(std::stoi(m[1].str()));
    if (std::string(p->member) == "spotCosCutoff")
      v[0] = static_cast<GLfloat>(std::acos(std::fmax(-1.0, std::fmin(1.0, double(v[0])))) * 180.0 /
                                  M_PI);
    // Position and spot direction are transformed by the modelview at the call: identity here.
    gl_->MatrixMode(GL_MODELVIEW);
    gl_->PushMatrix();
    gl_->LoadIdentity();
    gl_->Lightfv(which, p->pname, v);
    gl_->PopMatrix();
  }
  if (gl_->GetError() == GL_NO_ERROR) return true;
  drain_errors();
  return false;
}

}  // namespace fiatlux::gl
