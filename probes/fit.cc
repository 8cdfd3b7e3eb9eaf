// Every probe's scene made expressible through the spec's interface (catalogue.h, fit_scene).
#include <algorithm>
#include <numbers>

#include "probes/catalogue.h"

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

}  // namespace

void fit_scene(const Available& a, model::Scene& scene) {
  scene.conventions = a.conventions;
  const auto& c = a.conventions;
  if (c.attenuation == model::AttenuationLaw::kQuadratic) {
    quadratic_from_c(scene.point_lights);
    quadratic_from_c(scene.spot_lights);
  }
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
}

}  // namespace fiatlux::probes
