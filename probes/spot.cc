// spot: the light sits at the camera, its axis along the view, so each pixel's angle to the axis
// is the angle of its ray: the grid sweeps angles across the cutoff edge on both sides. Several
// cutoffs and exponents; the field of view is chosen to reach about twice the cutoff.
#include <cmath>

#include "probes/catalogue.h"

namespace fiatlux::probes {

Probe spot_at_eye_probe(const CatalogueOptions& o, const std::string& id, double cutoff,
                        double exponent) {
  Probe p;
  p.id = id;
  p.term = Term::Spot;
  p.description = "spot light at the eye: angles 0 to 2x the cutoff " +
                  std::to_string(cutoff).substr(0, 4) + " rad, exponent " +
                  std::to_string(static_cast<int>(exponent));
  // Corner rays reach atan(tan(fov/2)·√2); aim them at about twice the cutoff.
  const double fov = 2.0 * std::atan(std::tan(2.0 * cutoff) / std::sqrt(2.0));
  p.camera = probe_camera(o.grid, fov);
  p.scene.eye = p.camera.eye;
  p.scene.material = probe_material(16.0);
  model::SpotLight s;
  s.pos = p.camera.eye;
  s.dir = glm::normalize(p.camera.target - p.camera.eye);
  s.cutoff = cutoff;
  s.exponent = exponent;
  s.ambient = {0.15, 0.1, 0.2};
  s.diffuse = {0.9, 0.9, 0.7};
  s.specular = {0.6, 0.5, 0.7};
  s.attenuation = 0.05;
  p.scene.spot_lights = {s};
  const int n = p.camera.pixels();
  for (int i = 0; i < n; ++i) {
    const glm::dvec3 to_light = -p.camera.ray(i);
    const glm::dvec3 normal = glm::normalize(to_light + 0.5 * sphere_direction(i, n));
    p.samples.push_back(sample_on_ray(p.camera, i, 4.0 + 0.5 * sphere_direction(i, n).x, normal));
  }
  return p;
}

std::vector<Probe> spot_probes(const CatalogueOptions& o) {
  if (!o.lights.spot) return {};
  struct Case {
    const char* id;
    double cutoff, exponent;
  };
  std::vector<Probe> out;
  for (const Case& k :
       {Case{"spot.cutoff_0.3_exp_1", 0.3, 1.0}, Case{"spot.cutoff_0.5_exp_8", 0.5, 8.0},
        Case{"spot.cutoff_0.15_exp_30", 0.15, 30.0}}) {
    out.push_back(spot_at_eye_probe(o, k.id, k.cutoff, k.exponent));
  }
  {
    // Close about the axis: every sample lies within about 0.02 rad of it, well inside the cone,
    // so the whole grid is lit. A cone the shader never applies at all and a cutoff read as
    // degrees (a cone of 0.5·π/180 ≈ 0.009 rad) are alike everywhere else; here they part, the
    // second lighting only the samples nearest the axis.
    Probe p = spot_at_eye_probe(o, "spot.near_axis", 0.5, 2.0);
    p.description = "spot light at the eye: angles within 0.02 rad of the axis (cutoff 0.5 rad)";
    p.camera = probe_camera(o.grid, 0.03);
    p.samples.clear();
    const int n = p.camera.pixels();
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 to_light = -p.camera.ray(i);
      const glm::dvec3 normal = glm::normalize(to_light + 0.5 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, 4.0 + 0.5 * sphere_direction(i, n).x, normal));
    }
    out.push_back(p);
    // The same light turned round, its axis away from every sample: the model lights nothing. A
    // reversed spot direction lights them all, and with a cutoff read as degrees lights the
    // innermost: that pair and a cone never applied part here.
    p.id = "spot.near_axis_reversed";
    p.description = "spot light at the eye pointing away from the samples, within 0.02 rad";
    p.scene.spot_lights.front().dir = -p.scene.spot_lights.front().dir;
    out.push_back(std::move(p));
  }
  {
    // The light in mid-scene, its axis pointing away from the camera: the samples between the
    // camera and the light are behind it. A reversed spot direction lights them; a cutoff read as
    // degrees lights nothing, so the two mistakes (alike when the cone misses every sample) part.
    Probe p;
    p.id = "spot.behind_the_light";
    p.term = Term::Spot;
    p.description = "spot light mid-scene pointing away: samples in front of and behind it";
    p.camera = probe_camera(o.grid, 0.5);
    p.scene.eye = p.camera.eye;
    p.scene.material = probe_material(16.0);
    model::SpotLight s;
    s.pos = {0.0, 0.0, 0.0};
    s.dir = {0.0, 0.0, -1.0};
    s.cutoff = 0.6;
    s.exponent = 2.0;
    s.ambient = {0.1, 0.15, 0.1};
    s.diffuse = {0.9, 0.8, 0.9};
    s.specular = {0.5, 0.5, 0.6};
    s.attenuation = 0.5;
    p.scene.spot_lights = {s};
    const int n = p.camera.pixels();
    for (int i = 0; i < n; ++i) {
      const double t =
          i % 2 ? 2.5 + 2.0 * sphere_direction(i, n).z : 7.5 + 2.0 * sphere_direction(i, n).z;
      const glm::dvec3 point = p.camera.eye + t * p.camera.ray(i);
      const glm::dvec3 normal =
          glm::normalize(glm::normalize(s.pos - point) + 0.4 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace fiatlux::probes
