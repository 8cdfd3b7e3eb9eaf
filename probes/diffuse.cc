// diffuse: n·l from −1 to 1 under a directional light (or, for a spec with none, a far point light),
// specular off, ambient > 0 so that a missing max(0, ·) shows even after the display clamps to [0, 1].
#include "probes/catalogue.h"

namespace fiatlux::probes {

std::vector<Probe> diffuse_probes(const CatalogueOptions& o) {
  if (!o.lights.directional && !o.lights.point) return {};
  Probe p;
  p.id = "diffuse.n_dot_l";
  p.term = Term::Diffuse;
  p.description = std::string(o.lights.directional ? "directional" : "far point") +
                  " light, n over the whole sphere: n.l from -1 to 1";
  p.camera = probe_camera(o.grid);
  p.scene.eye = p.camera.eye;
  p.scene.material = probe_material(16.0);
  p.scene.material.specular = glm::dvec3(0.0);
  model::DirLight d;
  d.dir = glm::normalize(glm::dvec3(-0.3, -0.5, -0.8));
  d.ambient = {0.6, 0.5, 0.4};
  d.diffuse = {0.9, 0.8, 1.0};
  d.specular = {0.7, 0.7, 0.7};
  light_from(o.lights, d, p.scene);
  const int n = p.camera.pixels();
  for (int i = 0; i < n; ++i)
    p.samples.push_back(sample_on_ray(p.camera, i, 5.0, sphere_direction(i, n)));
  return {p};
}

}  // namespace fiatlux::probes
