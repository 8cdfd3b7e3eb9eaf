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

namespace {

// One struct holds one light (the kinds share it, spec::Selector): a probe lighting with several
// kinds becomes one probe per kind, the same samples under that kind's lights alone; the sum of
// lights, which needs them together, is left out.
std::vector<Probe> one_kind_each(std::vector<Probe> all) {
  std::vector<Probe> out;
  for (auto& p : all) {
    const auto& s = p.scene;
    const int kinds = !s.dir_lights.empty() + !s.point_lights.empty() + !s.spot_lights.empty();
    if (kinds <= 1) {
      out.push_back(std::move(p));
      continue;
    }
    if (p.term == Term::Sum) continue;
    for (const char* kind : {"directional", "point", "spot"}) {
      Probe one = p;
      const std::string k = kind;
      if (k != "directional") one.scene.dir_lights.clear();
      if (k != "point") one.scene.point_lights.clear();
      if (k != "spot") one.scene.spot_lights.clear();
      const auto& o = one.scene;
      if (o.dir_lights.empty() && o.point_lights.empty() && o.spot_lights.empty()) continue;
      one.id += "/" + k;
      out.push_back(std::move(one));
    }
  }
  return out;
}

}  // namespace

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
  if (options.lights.one_kind) all = one_kind_each(std::move(all));
  for (std::size_t k = 0; k < all.size(); ++k) fit_probe(options.lights, all[k], k);
  return all;
}

}  // namespace fiatlux::probes
