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

// One light's members by semantic. `light` is null for an element the probe leaves off.
// A light the probe leaves out is sent as off with zero colours (not left at whatever an earlier
// probe set: uniforms persist in a program between draws).
template <typename Light>
void light_members(const spec::StructUniform& u, const std::string& base, const Light* given,
                   const spec::Spec& spec, std::vector<std::pair<std::string, UniformValue>>& out) {
  Light absent{};
  absent.on = false;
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
        out.emplace_back(name, vec3(d));
      }
    }
    if constexpr (requires { light->pos; }) {
      if (m.semantic == "position") out.emplace_back(name, vec3(light->pos));
      if (m.semantic == "attenuation") out.emplace_back(name, scalar(light->attenuation));
    }
    if constexpr (requires { light->cutoff; }) {
      if (m.semantic == "cutoff")
        out.emplace_back(name, scalar(spec.conventions.cutoff_in_radians
                                          ? light->cutoff
                                          : light->cutoff * 180.0 / M_PI));
      if (m.semantic == "exponent") out.emplace_back(name, scalar(light->exponent));
    }
    if (m.semantic == "ambient") out.emplace_back(name, vec3(light->ambient));
    if (m.semantic == "diffuse") out.emplace_back(name, vec3(light->diffuse));
    if (m.semantic == "specular") out.emplace_back(name, vec3(light->specular));
  }
}

template <typename Light>
void light_uniforms(const spec::Light& spec_light, const std::vector<Light>& lights,
                    const spec::Spec& spec, std::vector<std::pair<std::string, UniformValue>>& out) {
  const auto& u = spec_light.uniform;
  if (!u.array_size) {
    light_members(u, u.name, lights.empty() ? nullptr : &lights.front(), spec, out);
    return;
  }
  for (int i = 0; i < *u.array_size; ++i) {
    const Light* l = static_cast<size_t>(i) < lights.size() ? &lights[static_cast<size_t>(i)] : nullptr;
    light_members(u, u.name + "[" + std::to_string(i) + "]", l, spec, out);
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
    if (t.semantic == "eye") out.emplace_back(t.name, vec3(probe.scene.eye));
  }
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
      case spec::LightKind::Directional: light_uniforms(light, probe.scene.dir_lights, spec, out); break;
      case spec::LightKind::Point: light_uniforms(light, probe.scene.point_lights, spec, out); break;
      case spec::LightKind::Spot: light_uniforms(light, probe.scene.spot_lights, spec, out); break;
    }
  }
  return out;
}

}  // namespace fiatlux::harness
