#include "probes/catalogue.h"

namespace fiatlux::probes {

model::Material probe_material(double shininess) {
  model::Material m;
  m.ambient = {0.25, 0.15, 0.10};
  m.diffuse = {0.55, 0.70, 0.40};
  m.specular = {0.60, 0.45, 0.80};
  m.shininess = shininess;
  return m;
}

bool light_from(const Available& a, const model::DirLight& d, model::Scene& scene) {
  if (a.directional) {
    scene.dir_lights = {d};
    return true;
  }
  if (!a.point) return false;
  // Far along −dir, its falloff 1 at that distance: the directional light's n·l and r·v to
  // within a few degrees over the probes' samples near the origin.
  constexpr double kFar = 100.0;
  model::PointLight p;
  p.pos = -glm::normalize(d.dir) * kFar;
  p.ambient = d.ambient;
  p.diffuse = d.diffuse;
  p.specular = d.specular;
  p.attenuation = a.conventions.point.attenuation == model::AttenuationLaw::kInverseCD
                      ? 1.0 / kFar
                      : 1.0 / (kFar * kFar);
  scene.point_lights = {p};
  return true;
}

Camera probe_camera(int grid, double fov_y) {
  Camera c;
  c.width = c.height = grid;
  c.fov_y = fov_y;
  return c;
}

std::vector<Probe> catalogue(const CatalogueOptions& options) {
  std::vector<Probe> all;
  for (auto* gen : {diffuse_probes, specular_probes, attenuation_probes, spot_probes, scene_probes,
                    element_probes}) {
    auto probes = gen(options);
    all.insert(all.end(), probes.begin(), probes.end());
  }
  if (options.extremes) {
    auto probes = extreme_probes(options);
    all.insert(all.end(), probes.begin(), probes.end());
  }
  for (std::size_t k = 0; k < all.size(); ++k) fit_probe(options.lights, all[k], k);
  return all;
}

}  // namespace fiatlux::probes
