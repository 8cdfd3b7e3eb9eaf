// attenuation: a point light beside the camera; samples at distances 0.1 … 100, log-spaced, for
// two values of c, normals facing the light so that diffuse and specular both carry the falloff.
#include <cmath>

#include "probes/catalogue.h"

namespace fiatlux::probes {

std::vector<Probe> attenuation_probes(const CatalogueOptions& o) {
  // A point light without attenuation has nothing to sweep (the spot probes sweep a spot's).
  if (!o.lights.point || o.lights.conventions.point.attenuation == model::AttenuationLaw::kNone)
    return {};
  std::vector<Probe> out;
  for (double c : {1.0, 0.25}) {
    Probe p;
    p.id = c == 1.0 ? "attenuation.c_1" : "attenuation.c_0.25";
    p.term = Term::Attenuation;
    p.description = "point light, distance 0.1 to 100 (log-spaced), c = " +
                    std::string(c == 1.0 ? "1" : "0.25");
    p.camera = probe_camera(o.grid);
    p.scene.eye = p.camera.eye;
    p.scene.material = probe_material(8.0);
    model::PointLight pl;
    pl.pos = p.camera.eye + glm::dvec3(0.02, 0.015, 0.0);
    pl.ambient = {0.1, 0.2, 0.15};
    pl.diffuse = {0.9, 0.7, 0.8};
    pl.specular = {0.5, 0.6, 0.4};
    pl.attenuation = c;
    p.scene.point_lights = {pl};
    const int n = p.camera.pixels();
    for (int i = 0; i < n; ++i) {
      const double t = 0.1 * std::pow(1000.0, static_cast<double>(i) / (n - 1));
      const glm::dvec3 point = p.camera.eye + t * p.camera.ray(i);
      const glm::dvec3 to_light = glm::normalize(pl.pos - point);
      // Tilt the normal off the light direction so n·l and r·v vary too.
      const glm::dvec3 normal = glm::normalize(to_light + 0.6 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace fiatlux::probes
