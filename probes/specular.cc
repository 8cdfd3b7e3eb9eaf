// specular: r·v across (−1, 1] for shininess 1 … 1000 under a directional light (or, for a spec
// with none, a far point light), diffuse off. Half the samples have normals spread over the
// sphere; the other half are aimed near the highlight (n close to the half vector), where a high
// shininess has all its signal. The light comes from the side, so reflect-sign, view-sign and
// half-vector mistakes give different values.
#include <cmath>

#include "probes/catalogue.h"

namespace fiatlux::probes {

std::vector<Probe> specular_probes(const CatalogueOptions& o) {
  if (!o.lights.directional && !o.lights.point) return {};
  std::vector<Probe> out;
  for (double shininess : {1.0, 8.0, 64.0, 1000.0}) {
    Probe p;
    p.id = "specular.shininess_" + std::to_string(static_cast<int>(shininess));
    p.term = Term::Specular;
    p.description = std::string(o.lights.directional ? "directional" : "far point") +
                    " light, r.v across (-1, 1], shininess " +
                    std::to_string(static_cast<int>(shininess));
    p.camera = probe_camera(o.grid);
    p.scene.eye = p.camera.eye;
    p.scene.material = probe_material(shininess);
    p.scene.material.diffuse = glm::dvec3(0.0);
    model::DirLight d;
    d.dir = glm::normalize(glm::dvec3(0.6, -0.3, -0.74));
    d.ambient = {0.2, 0.3, 0.1};
    d.diffuse = {0.8, 0.8, 0.8};
    d.specular = {1.0, 0.9, 0.8};
    light_from(o.lights, d, p.scene);
    const int n = p.camera.pixels();
    const glm::dvec3 l = -d.dir;
    const double spread = 1.5 / std::sqrt(shininess);  // where pow(r·v, α) is not yet tiny
    for (int i = 0; i < n; ++i) {
      glm::dvec3 normal = sphere_direction(i, n);
      if (i % 2 == 1) {
        const glm::dvec3 v = -p.camera.ray(i);
        const glm::dvec3 h = glm::normalize(l + v);
        normal = glm::normalize(h + spread * 0.5 * sphere_direction(i / 2, n / 2));
      }
      p.samples.push_back(sample_on_ray(p.camera, i, 5.0, normal));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace fiatlux::probes
