// The extreme probes (thorough quality): the edges of each term's input range, where float32
// arithmetic is most strained. Shininess 0.5 … 10⁴ with r·v near 1; distances 10⁻³ … 10⁴ (an
// attenuation from 10⁶ down to 10⁻⁸) for very small and very large c; grazing light, n·l ≈ 0;
// cutoffs near 0 and near π/2; spot exponents 0 and 1000; input normals of length 10⁻⁴ and 10⁴.
// Float32's own edges: denormal inputs and factors (flushed to zero by llvmpipe) and values near
// 3.4e38 (float_edge_probes). Samples float32 cannot decide are excluded by the tolerance model
// and counted, not dropped.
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

// Float32's own edges. llvmpipe flushes denormals (|x| < 2^-126 ≈ 1.18e-38) to zero, inputs
// and results alike, and overflows past 3.4e38. A material colour of 1e-39 under a light of 1e38
// is a term of 0.1 that a correct shader computes as 0; an attenuation 1/(c·d²) of 1e-38 is
// denormal when a shader computes it on its own, normal when it divides the lit colour by c·d².
// The tolerance covers both (model/internal/float_range.h, docs/TOLERANCE.md): a term whose factors or any
// partial product of them may flush gets a bound of the term's own size; one whose partial
// product may overflow is out_of_range (undecidable, counted).
void float_edge_probes(const CatalogueOptions& o, std::vector<Probe>& out) {
  const auto& a = o.lights;
  if (a.directional) {
    Probe p = base(o, "diffuse.denormal_material", Term::Diffuse,
                   "material diffuse 1e-40 to 5e-39 (denormal) under a light of 1e38");
    p.scene.material.ambient = glm::dvec3(0.0);
    p.scene.material.specular = glm::dvec3(0.0);
    p.scene.material.diffuse = {1e-39, 5e-39, 1e-40};
    model::DirLight d = side_light();
    d.ambient = glm::dvec3(0.0);
    d.specular = glm::dvec3(0.0);
    d.diffuse = {1e38, 1e38, 1e38};
    p.scene.dir_lights = {d};
    const int n = p.camera.pixels();
    for (int i = 0; i < n; ++i)
      p.samples.push_back(sample_on_ray(p.camera, i, 5.0, sphere_direction(i, n)));
    Probe q = p;
    q.id = "diffuse.overflow_light";
    q.description = "light diffuse 3e38, 1e38, 1e37: terms up to 2.7e38, near float32's overflow";
    q.scene.material.diffuse = {0.9, 0.5, 0.1};
    q.scene.dir_lights[0].diffuse = {3e38, 1e38, 1e37};
    out.push_back(std::move(p));
    out.push_back(std::move(q));
  }
  if (a.point) {
    // As the extreme distances: a narrow camera, every ray within 5e-4 of the light; distances
    // 1 to 20, so 1/(c·d²) runs from 1e-36 through the denormal range (d > 9.2) and c·d² past
    // 3.4e38 (d > 18.4), while the lit colour 2.7e38·(n·l) / (c·d²) stays between 0.6 and 270.
    Probe p =
        base(o, "attenuation.denormal_factor", Term::Attenuation,
             "c = 1e36, light 3e38, distances 1 to 20: 1/(c d^2) denormal beyond d = 9.2", 1e-4);
    p.camera.far_plane = 1e3;
    p.camera.near_plane = 1e-2;
    p.scene.material.ambient = glm::dvec3(0.0);
    p.scene.material.specular = glm::dvec3(0.0);
    p.scene.material.diffuse = {0.9, 0.6, 0.3};
    model::PointLight pl;
    pl.pos = p.camera.eye + 5.0 * glm::normalize(p.camera.target - p.camera.eye);
    pl.ambient = glm::dvec3(0.0);
    pl.specular = glm::dvec3(0.0);
    pl.diffuse = {3e38, 3e38, 3e38};
    pl.attenuation = 1e36;
    p.scene.point_lights = {pl};
    const int n = p.camera.pixels();
    const glm::dvec3 to = pl.pos - p.camera.eye;
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 dir = p.camera.ray(i);
      const double dist = std::pow(20.0, static_cast<double>(i) / (n - 1));
      const double along = glm::dot(to, dir);
      const double miss2 = glm::dot(to, to) - along * along;
      if (dist * dist <= miss2) continue;
      const double t = along + std::sqrt(dist * dist - miss2) * (i % 2 && dist < 4.0 ? -1.0 : 1.0);
      const glm::dvec3 point = p.camera.eye + t * dir;
      const glm::dvec3 normal =
          glm::normalize(glm::normalize(pl.pos - point) + 0.5 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
    }
    out.push_back(std::move(p));
  }
}

// Shininess 0.5, 2000 and 10⁴ under a directional light, r·v near 1.
void shininess_probes(const CatalogueOptions& o, std::vector<Probe>& out) {
  for (double shininess : {0.5, 2000.0, 10000.0}) {
    Probe p =
        base(o, "specular.extreme_shininess_" + std::to_string(static_cast<int>(shininess * 10)),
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
      const glm::dvec3 normal =
          glm::normalize(h + spread * static_cast<double>(i % 7) / 7.0 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, 5.0, normal));
    }
    out.push_back(std::move(p));
  }
}

// Grazing light: n·l within 10⁻² of 0, on both sides.
Probe grazing_probe(const CatalogueOptions& o) {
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
  return g;
}

// Input normals of length 10⁻⁴ and 10⁴.
void normal_length_probes(const CatalogueOptions& o, std::vector<Probe>& out) {
  Probe s = base(o, "normal_transform.extreme_lengths", Term::NormalTransform,
                 "input normals of length 1e-4 and 1e4");
  s.scene.dir_lights = {side_light()};
  for (double scale : {1e-4, 1e4}) {
    Probe q = s;
    q.id += scale < 1 ? "_small" : "_large";
    q.normal_scale = scale;
    const int m = q.camera.pixels();
    for (int i = 0; i < m; ++i)
      q.samples.push_back(sample_on_ray(q.camera, i, 5.0, sphere_direction(i, m)));
    out.push_back(std::move(q));
  }
}

// Distances 10⁻³ … 10⁴ from a point light, for c of 10⁻³, 1 and 10³.
void distance_probes(const CatalogueOptions& o, std::vector<Probe>& out) {
  for (double c : {1e-3, 1.0, 1e3}) {
    // A very narrow camera: every ray passes within 5e-4 of the light, so a sample can sit at
    // any distance from 1e-3 to 1e4 on either side of it.
    Probe p = base(o,
                   "attenuation.extreme_distance_c_" + std::string(c < 1   ? "small"
                                                                   : c > 1 ? "large"
                                                                           : "1"),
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
      const glm::dvec3 normal =
          glm::normalize(glm::normalize(pl.pos - point) + 0.5 * sphere_direction(i, n));
      p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
    }
    out.push_back(std::move(p));
  }
}

// Cutoffs near 0 and near π/2; spot exponents 0 and 1000.
void spot_probes(const CatalogueOptions& o, std::vector<Probe>& out) {
  struct Case {
    const char* id;
    double cutoff, exponent;
  };
  for (const Case& k :
       {Case{"spot.extreme_cutoff_0.01", 0.01, 1.0}, Case{"spot.extreme_exponent_0", 0.3, 0.0},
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
    const glm::dvec3 normal =
        glm::normalize(glm::normalize(s.pos - point) + 0.4 * sphere_direction(i, n));
    p.samples.push_back(sample_on_ray(p.camera, i, t, normal));
  }
  out.push_back(std::move(p));
}

}  // namespace

std::vector<Probe> extreme_probes(const CatalogueOptions& o) {
  std::vector<Probe> out;
  const auto& a = o.lights;
  if (a.directional) {
    shininess_probes(o, out);
    out.push_back(grazing_probe(o));
    normal_length_probes(o, out);
  }
  if (a.point) distance_probes(o, out);
  float_edge_probes(o, out);
  if (a.spot) spot_probes(o, out);
  return out;
}

}  // namespace fiatlux::probes
