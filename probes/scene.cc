// Whole-scene probes: ambient (every light's ambient, far away and outside the spot cone, where
// attenuating it or cutting it by the cone shows), on flags (each light off in turn while the
// others shine), the normal transform (non-uniform scale, rotation, translation, non-unit input
// normals) and the sum over every light at once.
#include <glm/gtc/matrix_transform.hpp>

#include "probes/catalogue.h"

namespace fiatlux::probes {
namespace {

struct Lights {
  model::DirLight dir;
  model::PointLight point;
  model::SpotLight spot;
};

Lights standard_lights(const Camera& camera) {
  Lights l;
  l.dir.dir = glm::normalize(glm::dvec3(-0.4, -0.6, -0.7));
  l.dir.ambient = {0.10, 0.12, 0.08};
  l.dir.diffuse = {0.50, 0.40, 0.45};
  l.dir.specular = {0.40, 0.40, 0.50};
  l.point.pos = {2.0, 1.5, 3.0};
  l.point.ambient = {0.05, 0.08, 0.10};
  l.point.diffuse = {4.0, 3.5, 3.0};
  l.point.specular = {3.0, 3.0, 3.5};
  l.point.attenuation = 1.0;
  l.spot.pos = camera.eye + glm::dvec3(0.0, 0.3, 0.0);
  l.spot.dir = glm::normalize(camera.target - l.spot.pos);
  l.spot.cutoff = 0.25;
  l.spot.exponent = 4.0;
  l.spot.ambient = {0.07, 0.05, 0.09};
  l.spot.diffuse = {6.0, 6.0, 5.0};
  l.spot.specular = {4.0, 4.0, 4.0};
  l.spot.attenuation = 0.5;
  return l;
}

Probe base(const CatalogueOptions& o, const char* id, Term term, const char* what) {
  Probe p;
  p.id = id;
  p.term = term;
  p.description = what;
  p.camera = probe_camera(o.grid);
  p.scene.eye = p.camera.eye;
  p.scene.material = probe_material(12.0);
  return p;
}

void add_lights(Probe& p, const Available& a, const Lights& l) {
  if (a.directional) p.scene.dir_lights = {l.dir};
  if (a.point) p.scene.point_lights = {l.point};
  if (a.spot) p.scene.spot_lights = {l.spot};
}

void fill_sphere(Probe& p, double t) {
  const int n = p.camera.pixels();
  for (int i = 0; i < n; ++i)
    p.samples.push_back(sample_on_ray(p.camera, i, t, sphere_direction(i, n)));
}

}  // namespace

std::vector<Probe> scene_probes(const CatalogueOptions& o) {
  std::vector<Probe> out;
  const Available& a = o.lights;
  {
    Probe p = base(o, "ambient.far_and_outside", Term::Ambient,
                   "every light's ambient term alone (diffuse and specular off), samples far "
                   "from the lights and mostly outside the spot cone");
    Lights l = standard_lights(p.camera);
    // Ambient only: diffuse and specular off, so no other term's mistake shows here.
    for (glm::dvec3* c : {&l.dir.diffuse, &l.dir.specular, &l.point.diffuse, &l.point.specular,
                          &l.spot.diffuse, &l.spot.specular})
      *c = glm::dvec3(0.0);
    add_lights(p, a, l);
    fill_sphere(p, 30.0);
    out.push_back(std::move(p));
  }
  for (int off = 0; off < 3; ++off) {
    const bool have[3] = {a.directional && a.directional_on, a.point && a.point_on,
                          a.spot && a.spot_on};
    if (!have[off]) continue;  // no such light, or the spec cannot switch it off
    static const char* ids[3] = {"on_flags.directional_off", "on_flags.point_off",
                                 "on_flags.spot_off"};
    Probe p = base(o, ids[off], Term::OnFlags, "one light off while the others shine");
    const Lights l = standard_lights(p.camera);
    add_lights(p, a, l);
    if (off == 0) p.scene.dir_lights[0].on = false;
    if (off == 1) p.scene.point_lights[0].on = false;
    if (off == 2) p.scene.spot_lights[0].on = false;
    fill_sphere(p, 5.0);
    out.push_back(std::move(p));
  }
  {
    Probe p = base(o, "normal_transform.nonuniform_scale", Term::NormalTransform,
                   "model matrix with non-uniform scale, rotation and translation; object-space "
                   "normals of length 2.5");
    const Lights l = standard_lights(p.camera);
    add_lights(p, a, l);
    glm::dmat4 m(1.0);
    m = glm::translate(m, glm::dvec3(0.3, -0.2, 0.1));
    m = glm::rotate(m, 0.7, glm::normalize(glm::dvec3(1.0, 2.0, 0.5)));
    m = glm::scale(m, glm::dvec3(3.0, 0.5, 1.5));
    p.model_matrix = m;
    p.normal_scale = 2.5;
    fill_sphere(p, 5.0);
    out.push_back(std::move(p));
  }
  {
    Probe p = base(o, "sum.all_lights", Term::Sum, "every light on at once: the sum");
    const Lights l = standard_lights(p.camera);
    add_lights(p, a, l);
    fill_sphere(p, 5.0);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace fiatlux::probes
