// Shared fixtures for the model tests: deterministic random scenes and a few comparisons.
#pragma once

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <random>

#include "model/scene.h"

namespace fiatlux::model::testing {

inline double max_abs_diff(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}

inline bool any_nan(const glm::dvec3& a) {
  return std::isnan(a.x) || std::isnan(a.y) || std::isnan(a.z);
}

// A reproducible source of random scenes (fixed seed per test).
class SceneGen {
 public:
  explicit SceneGen(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  glm::dvec3 vec(double lo, double hi) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
  }
  glm::dvec3 colour() { return vec(0.0, 1.0); }
  glm::dvec3 unit() {
    while (true) {
      const glm::dvec3 v = vec(-1.0, 1.0);
      const double len = glm::length(v);
      if (len > 0.1 && len <= 1.0) return v / len;
    }
  }
  bool coin() { return uniform(0.0, 1.0) < 0.5; }

  // One light of each kind plus a second point light, random colours and placements around the
  // origin; every light on unless `allow_off`.
  Scene scene(bool allow_off = false) {
    Scene s;
    s.material = Material{colour(), colour(), colour(), uniform(1.0, 100.0)};
    s.eye = unit() * uniform(2.0, 6.0);
    for (int i = 0; i < 1; ++i) {
      s.dir_lights.push_back(DirLight{.on = !allow_off || coin(),
                                      .dir = unit(),
                                      .ambient = colour(),
                                      .diffuse = colour(),
                                      .specular = colour()});
    }
    for (int i = 0; i < 2; ++i) {
      s.point_lights.push_back(PointLight{.on = !allow_off || coin(),
                                          .pos = unit() * uniform(1.5, 5.0),
                                          .ambient = colour(),
                                          .diffuse = colour(),
                                          .specular = colour(),
                                          .attenuation = uniform(0.05, 1.0)});
    }
    const glm::dvec3 spot_pos = unit() * uniform(1.5, 5.0);
    s.spot_lights.push_back(SpotLight{.on = !allow_off || coin(),
                                      .pos = spot_pos,
                                      .dir = glm::normalize(-spot_pos + vec(-0.5, 0.5)),
                                      .cutoff = uniform(0.2, 1.0),
                                      .exponent = uniform(0.0, 20.0),
                                      .ambient = colour(),
                                      .diffuse = colour(),
                                      .specular = colour(),
                                      .attenuation = uniform(0.05, 1.0)});
    return s;
  }

  // A point near the origin with a random unit normal.
  Surface surface() { return Surface{vec(-0.5, 0.5), unit()}; }

 private:
  std::mt19937 rng_;
};

}  // namespace fiatlux::model::testing
