// The host's side of the contract: every uniform the spec names, set from a probe's scene.
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

#include "harness/harness.h"

namespace fiatlux::harness {
namespace {

using gl::UniformValue;
using gl::ValueType;

UniformValue vec3(const glm::dvec3& v) {
  return {ValueType::Vec3,
          {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)},
          {},
          1};
}
UniformValue scalar(double v) { return {ValueType::Float, {static_cast<float>(v)}, {}, 1}; }
UniformValue boolean(bool b) { return {ValueType::Bool, {}, {b ? 1 : 0}, 1}; }
UniformValue integer(int i) { return {ValueType::Int, {}, {i}, 1}; }
UniformValue mat4(const glm::dmat4& m) {
  UniformValue u{ValueType::Mat4, {}, {}, 1};
  const double* p = glm::value_ptr(m);  // column-major, as glUniformMatrix4fv wants
  for (int i = 0; i < 16; ++i) u.f.push_back(static_cast<float>(p[i]));
  return u;
}

UniformValue mat3(const glm::dmat3& m) {
  UniformValue u{ValueType::Mat3, {}, {}, 1};
  const double* p = glm::value_ptr(m);
  for (int i = 0; i < 9; ++i) u.f.push_back(static_cast<float>(p[i]));
  return u;
}

// A model quantity in the type the spec says the shaders declare (spec::declarable_types): a
// colour as a vec4 (alpha 1) or as the texel of a sampler2D, a position or direction as a vec4 (w
// 1 or 0), a shininess or exponent as an int (the probes chose a whole number), an `on` flag as an
// int.
UniformValue declared(const spec::Field& f, UniformValue v, float w) {
  if (v.type == ValueType::Vec3 && f.type == spec::GlslType::Vec4) {
    v.type = ValueType::Vec4;
    v.f.push_back(w);
  } else if (v.type == ValueType::Vec3 && f.type == spec::GlslType::Sampler2D) {
    v.type = ValueType::Sampler2D;
    v.f.push_back(1.0f);
  } else if (v.type == ValueType::Float && f.type == spec::GlslType::Int) {
    return {ValueType::Int, {}, {static_cast<int>(std::lround(v.f[0]))}, 1};
  } else if (v.type == ValueType::Bool && f.type == spec::GlslType::Int) {
    v.type = ValueType::Int;
  }
  return v;
}

// A float quantity held in one component of a vec3 uniform (Field::component): the members
// sharing the uniform fill one value.
void component(const std::string& name, int c, double value,
               std::vector<std::pair<std::string, UniformValue>>& out) {
  for (auto& [k, v] : out)
    if (k == name && v.type == ValueType::Vec3) {
      v.f[static_cast<size_t>(c)] = static_cast<float>(value);
      return;
    }
  UniformValue v = vec3(glm::dvec3(0.0));
  v.f[static_cast<size_t>(c)] = static_cast<float>(value);
  out.emplace_back(name, v);
}

// A transform the program takes, from the probe's model, view and projection matrices (in
// double): one of them, a product, or a normal matrix, the inverse transpose of the model's (or
// the modelview's) upper 3×3, as a mat3 or in the upper 3×3 of a mat4.
UniformValue transform(const spec::Field& t, const probes::Probe& probe) {
  const glm::dmat4 m = probe.model_matrix, v = probe.camera.view(), p = probe.camera.projection();
  if (t.semantic == "model") return mat4(m);
  if (t.semantic == "view") return mat4(v);
  if (t.semantic == "projection") return mat4(p);
  if (t.semantic == "modelview") return mat4(v * m);
  if (t.semantic == "mvp") return mat4(p * v * m);
  if (t.semantic == "view_projection") return mat4(p * v);
  const glm::dmat3 n =
      glm::transpose(glm::inverse(glm::dmat3(t.semantic == "normal_matrix" ? m : v * m)));
  return t.type == spec::GlslType::Mat3 ? mat3(n) : mat4(glm::dmat4(n));
}

// A cone angle (radians) as the spec's host gives it: radians, degrees or its cosine.
double cone_angle(const spec::Spec& spec, double radians) {
  switch (spec.conventions.cutoff_units) {
    case spec::CutoffUnits::kRadians: return radians;
    case spec::CutoffUnits::kDegrees: return radians * 180.0 / M_PI;
    case spec::CutoffUnits::kCosine: return std::cos(radians);
  }
  return radians;
}

// World space, or view space when the spec's lights are given there (w = 1 for positions, 0 for
// directions).
glm::dvec3 in_light_space(const spec::Spec& spec, const glm::dmat4& view, const glm::dvec3& v,
                          double w) {
  if (!spec.conventions.lights_in_view_space) return v;
  return glm::dvec3(view * glm::dvec4(v, w));
}

// One light's members by semantic. `light` is null for an element the probe leaves off.
// A light the probe leaves out is sent as off with zero colours (not left at whatever an earlier
// probe set: uniforms persist in a program between draws), far away, with a finite attenuation,
// so that a spec without `on` flags still gets exactly nothing from it.
// A colour member as the host sends it: the quantity divided by the member's "scale" and by its
// "times" uniform's value (kIntensity), which is sent too. Constants are not sent; a uniform
// already sent (colours sharing one uniform; fit_scene made their quantities agree) is not sent
// again.
void colour(const spec::Field& m, const std::string& name, const glm::dvec3& quantity,
            std::vector<std::pair<std::string, UniformValue>>& out) {
  auto sent = [&](const std::string& n) {
    for (const auto& [k, v] : out)
      if (k == n) return true;
    return false;
  };
  if (m.is_constant() || sent(name)) return;
  const double factor = m.scale * (m.times.empty() ? 1.0 : spec::kIntensity);
  out.emplace_back(name, declared(m, vec3(quantity / factor), 1.0f));
  if (!m.times.empty() && !sent(m.times)) out.emplace_back(m.times, scalar(spec::kIntensity));
}

template <typename Light>
void light_members(const spec::StructUniform& u, int index, const Light* given,
                   const spec::Spec& spec, const glm::dmat4& view,
                   std::vector<std::pair<std::string, UniformValue>>& out) {
  Light absent{};
  absent.on = false;
  if constexpr (requires { absent.pos; }) absent.pos = glm::dvec3(0.0, 1.0e3, 0.0);
  const Light* light = given ? given : &absent;
  for (const auto& m : u.members) {
    if (m.is_constant()) continue;
    const std::string name = u.uniform_name(m, index);
    if (m.semantic == "on") {
      out.emplace_back(name, declared(m, boolean(light->on), 0.0f));
      continue;
    }
    // A scalar quantity: in the type declared, or in its component of a vec3.
    auto send = [&](double value) {
      if (m.component >= 0) component(name, m.component, value, out);
      else out.emplace_back(name, declared(m, scalar(value), 0.0f));
    };
    if constexpr (requires { light->dir; }) {
      if (m.semantic == "direction") {
        glm::dvec3 d = light->dir;
        if constexpr (requires { light->cutoff; }) {
          // The spot's axis always points away from the light.
        } else {
          if (!spec.conventions.dir_light_dir_toward_scene) d = -d;
        }
        out.emplace_back(name, declared(m, vec3(in_light_space(spec, view, d, 0.0)), 0.0f));
      }
    }
    if constexpr (requires { light->pos; }) {
      if (m.semantic == "position")
        out.emplace_back(name,
                         declared(m, vec3(in_light_space(spec, view, light->pos, 1.0)), 1.0f));
      if (m.semantic == "attenuation") send(light->attenuation);
      if (m.semantic == "constant") send(light->constant);
      if (m.semantic == "linear") send(light->linear);
      if (m.semantic == "quadratic") send(light->quadratic);
    }
    if constexpr (requires { light->cutoff; }) {
      if (m.semantic == "cutoff") send(cone_angle(spec, light->cutoff));
      if (m.semantic == "outer_cutoff") send(cone_angle(spec, light->outer_cutoff));
      if (m.semantic == "exponent") send(light->exponent);
    }
    if (m.semantic == "ambient") colour(m, name, light->ambient, out);
    if (m.semantic == "diffuse") colour(m, name, light->diffuse, out);
    if (m.semantic == "specular") colour(m, name, light->specular, out);
  }
}

template <typename Light>
void light_uniforms(const spec::Light& spec_light, const std::vector<Light>& lights,
                    const spec::Spec& spec, const glm::dmat4& view,
                    std::vector<std::pair<std::string, UniformValue>>& out) {
  const auto& u = spec_light.uniform;
  if (!u.array_size) {
    light_members(u, -1, lights.empty() ? nullptr : &lights.front(), spec, view, out);
    return;
  }
  for (int i = 0; i < *u.array_size; ++i) {
    const Light* l =
        static_cast<size_t>(i) < lights.size() ? &lights[static_cast<size_t>(i)] : nullptr;
    light_members(u, i, l, spec, view, out);
  }
  if (u.count) out.emplace_back(u.count->name, integer(static_cast<int>(lights.size())));
}

// The type the driver reports for `name` (GL_INT, GL_BOOL, ...), or 0 when it lists none.
unsigned active_type(const std::vector<gl::ActiveUniform>* active, const std::string& name) {
  if (!active) return 0;
  for (const auto& u : *active)
    if (u.name == name) return u.gl_type;
  return 0;
}

// The spec's "set": uniforms outside the model at their fixed values, in the type the program
// declares (an int or a bool is sent as one, whatever the spec wrote; otherwise floats).
void fixed_uniforms(const spec::Spec& spec, const std::vector<gl::ActiveUniform>* active,
                    std::vector<std::pair<std::string, UniformValue>>& out) {
  constexpr unsigned kGlInt = 0x1404, kGlBool = 0x8B56;
  for (const auto& f : spec.set) {
    UniformValue v;
    const unsigned type = active_type(active, f.name);
    ValueType sampler = ValueType::Sampler2D;
    if (gl::sampler_value_type(type, &sampler)) {  // a texture of that one texel
      v = {sampler, {}, {}, 1};
      for (double x : f.value) v.f.push_back(static_cast<float>(x));
      while (v.f.size() < 4) v.f.push_back(v.f.size() == 3 ? 1.0f : v.f.back());
    } else if (type == kGlInt && f.value.size() == 1) {
      v = integer(static_cast<int>(std::lround(f.value[0])));
    } else if (f.boolean || (type == kGlBool && f.value.size() == 1)) {
      v = boolean(f.value[0] != 0.0);
    } else {
      static const ValueType types[] = {ValueType::Float, ValueType::Vec2, ValueType::Vec3,
                                        ValueType::Vec4};
      v = {types[f.value.size() - 1], {}, {}, 1};
      for (double x : f.value) v.f.push_back(static_cast<float>(x));
    }
    out.emplace_back(f.name, v);
  }
}

size_t lights_of(const model::Scene& s, spec::LightKind k) {
  switch (k) {
    case spec::LightKind::Directional: return s.dir_lights.size();
    case spec::LightKind::Point: return s.point_lights.size();
    case spec::LightKind::Spot: return s.spot_lights.size();
  }
  return 0;
}

// A struct several kinds share (spec::Selector) holds the one kind the probe lights with: only
// that kind's values are sent, or, when the probe lights with none of them, the first kind's
// (off, black). Every other light is always sent.
bool sends_shared_struct(const spec::Spec& spec, const spec::Light& light,
                         const model::Scene& scene) {
  if (!light.uniform.selector) return true;
  if (lights_of(scene, light.kind) > 0) return true;
  bool first = true;
  for (const auto& other : spec.lights) {
    if (&other == &light || other.uniform.name != light.uniform.name) continue;
    if (lights_of(scene, other.kind) > 0) return false;
    if (&other < &light) first = false;
  }
  return first;
}

}  // namespace

std::vector<std::pair<std::string, UniformValue>> uniforms_for(
    const spec::Spec& spec, const probes::Probe& probe,
    const std::vector<gl::ActiveUniform>* active) {
  std::vector<std::pair<std::string, UniformValue>> out;
  for (const auto& t : spec.transforms) {
    if (t.semantic == "eye")
      out.emplace_back(
          t.name,
          declared(t, vec3(in_light_space(spec, probe.camera.view(), probe.scene.eye, 1.0)), 1.0f));
    else out.emplace_back(t.name, transform(t, probe));
  }
  if (spec.global_ambient)
    out.emplace_back(spec.global_ambient->name,
                     declared(*spec.global_ambient, vec3(probe.scene.global_ambient), 1.0f));
  const glm::dmat4 view = probe.camera.view();
  const auto& mat = probe.scene.material;
  for (const auto& m : spec.material.members) {
    const std::string name = spec.material.uniform_name(m);
    if (m.semantic == "ambient") colour(m, name, mat.ambient, out);
    if (m.semantic == "diffuse") colour(m, name, mat.diffuse, out);
    if (m.semantic == "specular") colour(m, name, mat.specular, out);
    if (m.semantic == "shininess" && !m.is_constant()) {
      if (m.component >= 0) component(name, m.component, mat.shininess, out);
      else out.emplace_back(name, declared(m, scalar(mat.shininess), 0.0f));
    }
  }
  fixed_uniforms(spec, active, out);
  for (const auto& light : spec.lights) {
    if (!sends_shared_struct(spec, light, probe.scene)) continue;
    if (const auto& sel = light.uniform.selector)
      out.emplace_back(light.uniform.name + "." + sel->name, integer(sel->value));
    switch (light.kind) {
      case spec::LightKind::Directional:
        light_uniforms(light, probe.scene.dir_lights, spec, view, out);
        break;
      case spec::LightKind::Point:
        light_uniforms(light, probe.scene.point_lights, spec, view, out);
        break;
      case spec::LightKind::Spot:
        light_uniforms(light, probe.scene.spot_lights, spec, view, out);
        break;
    }
  }
  return out;
}

}  // namespace fiatlux::harness
