// Every probe's scene made expressible through the spec's interface (catalogue.h, fit_scene).
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <string>

#include "probes/catalogue.h"
#include "probes/mesh.h"

namespace fiatlux::probes {
namespace {

// A light the host cannot switch off is sent black: it adds exactly nothing, as `on = false` did.
template <typename Light>
void black_when_off(std::vector<Light>& lights) {
  for (auto& l : lights) {
    if (l.on) continue;
    l.on = true;
    l.ambient = l.diffuse = l.specular = glm::dvec3(0.0);
  }
}

template <typename Light>
void quadratic_from_c(std::vector<Light>& lights) {
  for (auto& l : lights) {
    l.constant = 0.25;
    l.linear = 0.5 * l.attenuation;
    l.quadratic = l.attenuation;
  }
}

// The rigid rotation view-space probes are turned by: about a skew axis, so that the view matrix
// mixes every axis.
const glm::dmat3& view_space_turn() {
  static const glm::dmat3 r =
      glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1.0, 2.0, 3.0))));
  return r;
}

void turn_scene(const glm::dmat3& r, model::Scene& s) {
  s.eye = r * s.eye;
  for (auto& l : s.dir_lights) l.dir = r * l.dir;
  for (auto& l : s.point_lights) l.pos = r * l.pos;
  for (auto& l : s.spot_lights) {
    l.pos = r * l.pos;
    l.dir = r * l.dir;
  }
}

void turn_camera(const glm::dmat3& r, Camera& c) {
  c.eye = r * c.eye;
  c.target = r * c.target;
  c.up = r * c.up;
}

}  // namespace

void turn_world(const glm::dmat3& r, Probe& p) {
  turn_camera(r, p.camera);
  turn_scene(r, p.scene);
  p.model_matrix = glm::dmat4(r) * p.model_matrix;
  for (auto& s : p.samples) {
    s.p = r * s.p;
    s.n = r * s.n;
  }
}

void turn_world(const glm::dmat3& r, MeshProbe& p) {
  turn_camera(r, p.camera);
  turn_scene(r, p.scene);
  p.model_matrix = glm::dmat4(r) * p.model_matrix;
}

namespace {

// The host may set a light's direction at any length and the model normalises it (l =
// −normalize(dir), ŝ = normalize(dir)): every probe sets them well away from unit length, above
// and below by turns: probe k of the catalogue (fit_probe's `index`) gives its first directional
// light 2.5 if k is even, 0.4 if odd, its first spot light the other, and each further light the
// other again, so every term's probes see both lengths and a shader that forgets to normalise one
// shows it on some of them.
void lengthen_directions(std::size_t index, model::Scene& s) {
  std::size_t turn = index;
  for (auto& l : s.dir_lights) l.dir *= (turn++ % 2 == 0) ? 2.5 : 0.4;
  turn = index + 1;
  for (auto& l : s.spot_lights) l.dir *= (turn++ % 2 == 0) ? 2.5 : 0.4;
}

}  // namespace

// Every probe is turned by the skew rotation, in world-space specs too: the camera then turns and
// stands away from the origin, so that a shader mixing world, view and object space (normals by
// view * model, lights in the wrong space) changes its output; view-space specs need it so that
// world-space directions show.
void fit_probe(const Available& a, Probe& p, std::size_t index) {
  fit_scene(a, p.scene);
  isolate_by_geometry(a, p);
  turn_world(view_space_turn(), p);
  lengthen_directions(index, p.scene);
}

void fit_probe(const Available& a, MeshProbe& p, std::size_t index) {
  fit_scene(a, p.scene);
  turn_world(view_space_turn(), p);
  lengthen_directions(index, p.scene);
}

void fit_scene(const Available& a, model::Scene& scene) {
  scene.conventions = a.conventions;
  const auto& c = a.conventions;
  if (c.point.attenuation == model::AttenuationLaw::kQuadratic)
    quadratic_from_c(scene.point_lights);
  if (c.spot.attenuation == model::AttenuationLaw::kQuadratic) quadratic_from_c(scene.spot_lights);
  for (auto& s : scene.spot_lights) {
    if (c.smooth_cone) {
      const double half_pi = std::numbers::pi / 2.0;
      s.outer_cutoff = s.cutoff + std::min(0.4 * s.cutoff, 0.5 * (half_pi - s.cutoff));
    }
    if (!a.spot_exponent) {
      s.has_exponent = false;
      s.exponent = 0.0;
    }
  }
  if (!a.directional_on) black_when_off(scene.dir_lights);
  if (!a.point_on) black_when_off(scene.point_lights);
  if (!a.spot_on) black_when_off(scene.spot_lights);
  if (c.global_ambient) {
    glm::dvec3 sum(0.0);
    auto gather = [&](auto& lights) {
      for (auto& l : lights) {
        if (l.on) sum += l.ambient;
        l.ambient = glm::dvec3(0.0);
      }
    };
    gather(scene.dir_lights);
    gather(scene.point_lights);
    gather(scene.spot_lights);
    scene.global_ambient = sum;
  }
  fit_interface(a, scene);
}

}  // namespace fiatlux::probes
