// The extreme probes (thorough quality): the edges of each term's input range, where float32
// arithmetic is most strained. Shininess 0.5 … 10⁴ with r·v near 1; distances 10⁻³ … 10⁴ (an
// attenuation from 10⁶ down to 10⁻⁸) for very small and very large c; grazing light, n·l ≈ 0;
// cutoffs near 0 and near π/2; spot exponents 0 and 1000; input normals of length 10⁻⁴ and 10⁴.
// Samples float32 cannot decide are excluded by the tolerance model and counted, not dropped.
#include <cmath>

#include "probes/catalogue.h"

namespace fiatlux::probes {
namespace {

Probe base(const CatalogueOptions& o, const std::string& id, Term term, const std::string& what,
           double fov = 0.9) {
  Probe p;
  p.id = id;
  p.term = term;
  p.description = what;
  p.camera = probe_camera(o.grid, fov);
  p.scene.eye = p.camera.eye;
  p.scene.material = probe_material(16.0);
  return p;
}

model::DirLight side_light() {
  model::DirLight d;
  d.dir = glm::normalize(glm::dvec3(0.6, -0.3, -0.74));
  d.ambient = {0.2, 0.3, 0.1};
  d.diffuse = {0.8, 0.8, 0.8};
  d.specular = {1.0, 0.9, 0.8};
  return d;
}

}  // namespace

std::vector<Probe> extreme_probes(const CatalogueOptions& o) {
  std::vector<Probe> out;
  const auto& a = o.lights;
  if (a.directional) {
    for (double shininess : {0.5, 2000.0, 10000.0}) {
      Probe p = base(o, "specular.extreme_shininess_" + std::to_string(static_cast<int>(shininess * 10)),
                     Term::Specular, "shininess " + std::to_string(shininess) + ", r.v near 1");
      p.scene.material = probe_material(shininess);
      p.scene.material.diffuse = glm::dvec3(0.0);
      p.scene.dir_lights = {side_light()};
      const glm::dvec3 l = -p.scene.dir_lights[0].dir;
      const int n = p.camera.pixels();
      // Normals within a few highlight widths of the half vector: r·v from 1 down to ~1 − 10/α.
      const double spread = 3.0 / std::sqrt(shininess);
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 h = glm::normalize(l - p.camera.ray(i));
        const glm::dvec3 normal = glm::normalize(h + spread * static_cast<double>(i % 7) / 7.0 *
                                                         sphere_direction(i, n));
        p.samples.push_back(sample_on_ray(p.camera, i, 5.0, normal));
      }
      out.push_back(std::move(p));
    }
    Probe g = base(o, "diffuse.grazing", Term::Diffuse, "grazing light: n.l within 1e-2 of 0");
    g.scene.material.specular = glm::dvec3(0.0);
    g.scene.dir_lights = {side_light()};
    const glm::dvec3 l = -g.scene.dir_lights[0].dir;
    const glm::dvec3 t1 = glm::normalize(glm::cross(l, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 t2 = glm::cross(l, t1);
    const int n = g.camera.pixels();
    for (int i = 0; i < n; ++i) {
      const double phi = 2.0 * M_PI * i / n;
      const double tilt = 1e-2 * std::pow(10.0, -3.0 * (i % 11) / 10.0) * (i % 2 ? 1.0 : -1.0);
      const glm::dvec3 normal = std::cos(phi) * t1 + std::sin(phi) * t2 + tilt * l;
      g.samples.push_back(sample_on_ray(g.camera, i, 5.0, normal));
    }
    out.push_back(std::move(g));
    Probe s = base(o, "normal_transform.extreme_lengths", Term::NormalTransform,
                   "input normals of length 1e-4 and 1e4");
    s.scene.dir_lights = {side_light()};
    for (double scale : {1e-4, 1e4}) {
      Probe q = s;
      q.id += scale < 1 ? "_small" : "_large";
      q.normal_scale = scale;
      const int m = q.camera.pixels();
      for (int i = 0; i < m; ++i) q.samples.push_back(sample_on_ray(q.camera, i, 5.0, sphere_direction(i, m)));
      out.push_back(std::move(q));
    }
  }
  if (a.point) {
    for (double c : {1e-3, 1.0, 1e3}) {
      // A very narrow camera: every ray passes within 5e-4 of the light, so a sample can sit at
      // any distance from 1e-3 to 1e4 on either side of it.
      Probe p = base(o, "attenuation.extreme_distance_c_" + std::string(c < 1 ? "small" : c > 1 ? "large" : "1"),
                     Term::Attenuation, "distances 1e-3 to 1e4 from the light", 1e-4);
      p.camera.far_plane = 1e6;
      p.camera.near_plane = 1e-2;
      model::PointLight pl;
      pl.pos = p.camera.eye + 5.0 * glm::normalize(p.camera.target - p.camera.eye);
      pl.ambient = {0.1, 0.2, 0.15};
      pl.diffuse = {0.9, 0.7, 0.8};
      pl.specular = {0.5, 0.6, 0.4};
      pl.attenuation = c;
      p.scene.point_lights = {pl};
      const int n = p.camera.pixels();
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 dir = p.camera.ray(i);
        const double d = 1e-3 * std::pow(1e7, static_cast<double>(i) / (n - 1));
        const glm::dvec3 to = pl.pos - p.camera.eye;
        const double along = glm::dot(to, dir);
        const double miss2 = glm::dot(to, to) - along * along;
        if (d * d <= miss2) continue;
        const double t = along + std::sqrt(d * d - miss2) * (i % 2 && d < 4.0 ? -1.0 : 1.0);
        const glm::dvec3 point = p.camera.eye + t * dir;
        const glm::dvec3 normal = glm::normalize(glm::normalize(pl.pos - point) + 0.5 * sphere_direction(i, n));
        p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
      }
      out.push_back(std::move(p));
    }
  }
  if (a.spot) {
    struct Case {
      const char* id;
      double cutoff, exponent;
    };
    for (const Case& k : {Case{"spot.extreme_cutoff_0.01", 0.01, 1.0},
                          Case{"spot.extreme_exponent_0", 0.3, 0.0},
                          Case{"spot.extreme_exponent_1000", 0.3, 1000.0}}) {
      out.push_back(spot_at_eye_probe(o, k.id, k.cutoff, k.exponent));
    }
    // A cutoff near π/2: the light mid-scene, samples close to the plane through it.
    Probe p = base(o, "spot.extreme_cutoff_1.55", Term::Spot, "cutoff 1.55 rad, near pi/2", 0.5);
    model::SpotLight s;
    s.pos = {0.0, 0.0, 0.0};
    s.dir = {0.0, 0.0, -1.0};
    s.cutoff = 1.55;
    s.exponent = 2.0;
    s.ambient = {0.1, 0.15, 0.1};
    s.diffuse = {0.9, 0.8, 0.9};
    s.specular = {0.5, 0.5, 0.6};
    s.attenuation = 0.5;
    p.scene.spot_lights = {s};
    const int n = p.camera.pixels();
    for (int i = 0; i < n; ++i) {
      const double t = 5.0 + 0.3 * sphere_direction(i, n).z;
      const glm::dvec3 point = p.camera.eye + t * p.camera.ray(i);
      const glm::dvec3 normal = glm::normalize(glm::normalize(s.pos - point) + 0.4 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace fiatlux::probes
