// Names, value types and RenderBackend::create.
#include "gl/backend.h"

#include <string>

#include "gl/internal/factories.h"
#include "gl/stub_backend.h"

namespace fiatlux::gl {
namespace {

constexpr BackendKind kKinds[] = {BackendKind::Auto, BackendKind::Egl, BackendKind::EglDevice,
                                  BackendKind::OSMesa, BackendKind::Stub};

}  // namespace

const char* backend_kind_name(BackendKind k) {
  switch (k) {
    case BackendKind::Auto: return "auto";
    case BackendKind::Egl: return "egl";
    case BackendKind::EglDevice: return "egl-device";
    case BackendKind::OSMesa: return "osmesa";
    case BackendKind::Stub: return "stub";
  }
  return "?";
}

Expected<BackendKind> parse_backend_kind(const std::string& s) {
  std::string valid;
  for (BackendKind k : kKinds) {
    if (s == backend_kind_name(k)) return k;
    valid += (valid.empty() ? "" : ", ") + std::string(backend_kind_name(k));
  }
  return make_error(ErrorKind::Usage, "unknown backend '" + s + "' (valid: " + valid + ")");
}

const char* value_type_glsl(ValueType t) {
  switch (t) {
    case ValueType::Bool: return "bool";
    case ValueType::Int: return "int";
    case ValueType::Float: return "float";
    case ValueType::Vec2: return "vec2";
    case ValueType::Vec3: return "vec3";
    case ValueType::Vec4: return "vec4";
    case ValueType::Mat3: return "mat3";
    case ValueType::Mat4: return "mat4";
    case ValueType::Sampler2D: return "sampler2D";
    case ValueType::SamplerCube: return "samplerCube";
    case ValueType::Sampler2DShadow: return "sampler2DShadow";
  }
  return "?";
}

int value_type_components(ValueType t) {
  switch (t) {
    case ValueType::Bool:
    case ValueType::Int:
    case ValueType::Float: return 1;
    case ValueType::Vec2: return 2;
    case ValueType::Vec3: return 3;
    case ValueType::Vec4: return 4;
    case ValueType::Mat3: return 9;
    case ValueType::Mat4: return 16;
    case ValueType::Sampler2D:
    case ValueType::SamplerCube: return 4;
    case ValueType::Sampler2DShadow: return 1;
  }
  return 0;
}

bool sampler_value_type(unsigned gl_type, ValueType* out) {
  constexpr unsigned kSampler2D = 0x8B5E, kSamplerCube = 0x8B60, kSampler2DShadow = 0x8B62;
  switch (gl_type) {
    case kSampler2D: *out = ValueType::Sampler2D; return true;
    case kSamplerCube: *out = ValueType::SamplerCube; return true;
    case kSampler2DShadow: *out = ValueType::Sampler2DShadow; return true;
    default: return false;
  }
}

Expected<std::vector<BatchResult>> RenderBackend::draw_batch(const std::vector<BatchDraw>& draws,
                                                             bool /*tiles*/, size_t* failed) {
  std::vector<BatchResult> out(draws.size());
  for (size_t k = 0; k < draws.size(); ++k) {
    for (const auto& [name, value] : draws[k].uniforms)
      if (!set_uniform(draws[k].call.program, name, value)) out[k].unset.push_back(name);
    auto r = draw(draws[k].call);
    if (!r) {
      if (failed != nullptr) *failed = k;
      Error e = r.error();
      e.message = "draw " + std::to_string(k + 1) + " of " + std::to_string(draws.size()) + ": " +
                  e.message;
      return e;
    }
    out[k].readback = std::move(*r);
  }
  return out;
}

const char* context_api_words(ContextApi api) {
  switch (api) {
    case ContextApi::Core: return "OpenGL 3.3 core";
    case ContextApi::Compatibility: return "OpenGL compatibility-profile";
    case ContextApi::ES: return "OpenGL ES 3";
  }
  return "OpenGL";
}

const char* context_api_name(ContextApi a) {
  switch (a) {
    case ContextApi::Core: return "core";
    case ContextApi::Compatibility: return "compatibility";
    case ContextApi::ES: return "es";
  }
  return "?";
}

Expected<std::unique_ptr<RenderBackend>> RenderBackend::create(BackendKind kind, ContextApi api) {
  switch (kind) {
    case BackendKind::Stub: return make_stub_backend(stub_position_shader);
    case BackendKind::Egl: return create_egl_surfaceless(api);
    case BackendKind::EglDevice: return create_egl_device(api);
    case BackendKind::OSMesa: return create_osmesa(api);
    case BackendKind::Auto: break;
  }
  Expected<std::unique_ptr<RenderBackend>> egl = create_egl_surfaceless(api);
  if (egl) return egl;
  Expected<std::unique_ptr<RenderBackend>> osmesa = create_osmesa(api);
  if (osmesa) return osmesa;
  return make_error(ErrorKind::Unavailable, std::string("no headless ") + context_api_words(api) +
                                                " context: " + egl.error().message + "; " +
                                                osmesa.error().message);
}

}  // namespace fiatlux::gl
