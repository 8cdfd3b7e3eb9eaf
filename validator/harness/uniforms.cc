// The host's side of the contract: every uniform the spec names, set from a probe's scene.
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

#include "harness/harness.h"

namespace fiatlux::harness {
namespace {

using gl::UniformValue;
using gl::ValueType;

UniformValue vec3(const glm::dvec3& v) {
  return {ValueType::Vec3, {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}, {}, 1};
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
template <typename Light>
void light_members(const spec::StructUniform& u, const std::string& base, const Light* given,
                   const spec::Spec& spec, const glm::dmat4& view,
                   std::vector<std::pair<std::string, UniformValue>>& out) {
  Light absent{};
  absent.on = false;
  if constexpr (requires { absent.pos; }) absent.pos = glm::dvec3(0.0, 1.0e3, 0.0);
  const Light* light = given ? given : &absent;
  for (const auto& m : u.members) {
    const std::string name = base + "." + m.name;
    if (m.semantic == "on") {
      out.emplace_back(name, boolean(light->on));
      continue;
    }
    if constexpr (requires { light->dir; }) {
      if (m.semantic == "direction") {
        glm::dvec3 d = light->dir;
        if constexpr (requires { light->cutoff; }) {
          // The spot's axis always points away from the light.
        } else {
          if (!spec.conventions.dir_light_dir_toward_scene) d = -d;
        }
        out.emplace_back(name, vec3(in_light_space(spec, view, d, 0.0)));
      }
    }
    if constexpr (requires { light->pos; }) {
      if (m.semantic == "position")
        out.emplace_back(name, vec3(in_light_space(spec, view, light->pos, 1.0)));
      if (m.semantic == "attenuation") out.emplace_back(name, scalar(light->attenuation));
      if (m.semantic == "constant") out.emplace_back(name, scalar(light->constant));
      if (m.semantic == "linear") out.emplace_back(name, scalar(light->linear));
      if (m.semantic == "quadratic") out.emplace_back(name, scalar(light->quadratic));
    }
    if constexpr (requires { light->cutoff; }) {
      if (m.semantic == "cutoff") out.emplace_back(name, scalar(cone_angle(spec, light->cutoff)));
      if (m.semantic == "outer_cutoff")
        out.emplace_back(name, scalar(cone_angle(spec, light->outer_cutoff)));
      if (m.semantic == "exponent") out.emplace_back(name, scalar(light->exponent));
    }
    if (m.semantic == "ambient") out.emplace_back(name, vec3(light->ambient));
    if (m.semantic == "diffuse") out.emplace_back(name, vec3(light->diffuse));
    if (m.semantic == "specular") out.emplace_back(name, vec3(light->specular));
  }
}

template <typename Light>
void light_uniforms(const spec::Light& spec_light, const std::vector<Light>& lights,
                    const spec::Spec& spec, const glm::dmat4& view,
                    std::vector<std::pair<std::string, UniformValue>>& out) {
  const auto& u = spec_light.uniform;
  if (!u.array_size) {
    light_members(u, u.name, lights.empty() ? nullptr : &lights.front(), spec, view, out);
    return;
  }
  for (int i = 0; i < *u.array_size; ++i) {
    const Light* l = static_cast<size_t>(i) < lights.size() ? &lights[static_cast<size_t>(i)] : nullptr;
    light_members(u, u.name + "[" + std::to_string(i) + "]", l, spec, view, out);
  }
  if (u.count) out.emplace_back(u.count->name, integer(static_cast<int>(lights.size())));
}

}  // namespace

std::vector<std::pair<std::string, UniformValue>> uniforms_for(const spec::Spec& spec,
                                                               const probes::Probe& probe) {
  std::vector<std::pair<std::string, UniformValue>> out;
  for (const auto& t : spec.transforms) {
    if (t.semantic == "model") out.emplace_back(t.name, mat4(probe.model_matrix));
    if (t.semantic == "view") out.emplace_back(t.name, mat4(probe.camera.view()));
    if (t.semantic == "projection") out.emplace_back(t.name, mat4(probe.camera.projection()));
    if (t.semantic == "eye")
      out.emplace_back(t.name, vec3(in_light_space(spec, probe.camera.view(), probe.scene.eye, 1.0)));
  }
  if (spec.global_ambient) out.emplace_back(spec.global_ambient->name, vec3(probe.scene.global_ambient));
  const glm::dmat4 view = probe.camera.view();
  const auto& mat = probe.scene.material;
  for (const auto& m : spec.material.members) {
    const std::string name = spec.material.name + "." + m.name;
    if (m.semantic == "ambient") out.emplace_back(name, vec3(mat.ambient));
    if (m.semantic == "diffuse") out.emplace_back(name, vec3(mat.diffuse));
    if (m.semantic == "specular") out.emplace_back(name, vec3(mat.specular));
    if (m.semantic == "shininess") out.emplace_back(name, scalar(mat.shininess));
  }
  for (const auto& light : spec.lights) {
    switch (light.kind) {
      case spec::LightKind::Directional: light_uniforms(light, probe.scene.dir_lights, spec, view, out); break;
      case spec::LightKind::Point: light_uniforms(light, probe.scene.point_lights, spec, view, out); break;
      case spec::LightKind::Spot: light_uniforms(light, probe.scene.spot_lights, spec, view, out); break;
    }
  }
  return out;
}

}  // namespace fiatlux::harness
