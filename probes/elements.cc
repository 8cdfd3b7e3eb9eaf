// elements: for an array of lights (pointLights[4] with a count or per-light `on`), each element
// k ≥ 1 alone (the elements before it off, so a count uniform reads k + 1), then every element at
// once with different colours and positions: a shader that only ever reads element 0, or that
// loops past the count, shows here. The other probes exercise element 0.
#include "probes/catalogue.h"

namespace fiatlux::probes {
namespace {

void fill(Probe& p) {
  const int n = p.camera.pixels();
  for (int i = 0; i < n; ++i)
    p.samples.push_back(sample_on_ray(p.camera, i, 5.0, sphere_direction(i, n)));
}

template <typename Light>
std::vector<Light> lights_for(int count, const Light& base, int only) {
  std::vector<Light> v;
  for (int k = 0; k < count; ++k) {
    Light l = base;
    const double t = 0.2 * k;
    l.diffuse = base.diffuse * (1.0 - t) + glm::dvec3(t, 0.1 * k, 0.3 * t);
    l.ambient = base.ambient * (1.0 + t);
    l.on = only < 0 || only == k;
    if constexpr (requires { l.pos; }) l.pos = base.pos + glm::dvec3(0.7 * k, -0.4 * k, 0.2 * k);
    if constexpr (requires { l.dir; })
      l.dir = glm::normalize(base.dir + glm::dvec3(0.1 * k, 0.05 * k, 0.0));
    v.push_back(l);
  }
  return v;
}

}  // namespace

std::vector<Probe> element_probes(const CatalogueOptions& o) {
  std::vector<Probe> out;
  const auto& a = o.lights;
  model::DirLight d;
  d.dir = glm::normalize(glm::dvec3(-0.4, -0.6, -0.7));
  d.ambient = {0.10, 0.12, 0.08};
  d.diffuse = {0.50, 0.40, 0.45};
  d.specular = {0.40, 0.40, 0.50};
  model::PointLight pl;
  pl.pos = {1.5, 1.0, 3.0};
  pl.ambient = {0.05, 0.08, 0.10};
  pl.diffuse = {3.0, 2.5, 2.0};
  pl.specular = {2.0, 2.0, 2.5};
  model::SpotLight s;
  s.pos = {0.0, 0.3, 5.0};
  s.dir = glm::normalize(glm::dvec3(0.0, -0.3, -5.0));
  s.cutoff = 0.3;
  s.exponent = 4.0;
  s.ambient = {0.07, 0.05, 0.09};
  s.diffuse = {6.0, 6.0, 5.0};
  s.specular = {4.0, 4.0, 4.0};
  s.attenuation = 0.5;
  auto make = [&](const std::string& id, int only, int dn, int pn, int sn) {
    Probe p;
    p.id = id;
    p.term = Term::Elements;
    p.description = only < 0 ? "every element of every light array at once"
                             : "element " + std::to_string(only) + " alone";
    p.camera = probe_camera(o.grid);
    p.scene.eye = p.camera.eye;
    p.scene.material = probe_material(12.0);
    if (dn) p.scene.dir_lights = lights_for(dn, d, only);
    if (pn) p.scene.point_lights = lights_for(pn, pl, only);
    if (sn) p.scene.spot_lights = lights_for(sn, s, only);
    fill(p);
    out.push_back(std::move(p));
  };
  struct Kind {
    bool present;
    int count;
    const char* name;
    int which;
  };
  bool any_array = false;
  for (const Kind& k :
       {Kind{a.directional, a.directional_count, "directional", 0},
        Kind{a.point, a.point_count, "point", 1}, Kind{a.spot, a.spot_count, "spot", 2}}) {
    if (!k.present || k.count < 2) continue;
    any_array = true;
    for (int e = 1; e < k.count; ++e)
      make("elements." + std::string(k.name) + "_" + std::to_string(e), e, k.which == 0 ? e + 1 : 0,
           k.which == 1 ? e + 1 : 0, k.which == 2 ? e + 1 : 0);
  }
  if (any_array)
    make("elements.all", -1, a.directional ? a.directional_count : 0, a.point ? a.point_count : 0,
         a.spot ? a.spot_count : 0);
  return out;
}

}  // namespace fiatlux::probes
