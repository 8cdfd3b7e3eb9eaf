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

Camera probe_camera(int grid, double fov_y) {
  Camera c;
  c.width = c.height = grid;
  c.fov_y = fov_y;
  return c;
}

std::vector<Probe> catalogue(const CatalogueOptions& options) {
  std::vector<Probe> all;
  for (auto* gen : {diffuse_probes, specular_probes, attenuation_probes, spot_probes,
                    scene_probes, element_probes}) {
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
