// Plot series and renders for the picture reports (samples.h). Each sample is compared exactly as
// the scoring compares it (predict + score_sample), against the hypothesis that decided its term.
#include "check/samples.h"

#include <algorithm>
#include <cmath>

#include "check/check.h"
#include "model/reference.h"

namespace fiatlux::check {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

double clamped_acos_deg(double c) { return std::acos(std::clamp(c, -1.0, 1.0)) * kDegrees; }

// The exact model, or the accepted variant that made the term pass (as score_terms decides).
Hypothesis decided_hypothesis(const spec::Spec& spec, const std::vector<const Observation*>& mine,
                              const EvalSettings& settings) {
  auto fits = [&](const Hypothesis& h) {
    Fit total;
    for (const auto* o : mine) merge(total, evaluate(*o, h, settings));
    return total.fits();
  };
  if (fits({})) return {};
  for (const auto& id : spec.accepted_variants) {
    auto d = model::deviation_from_id(id);
    if (!d || !model::deviation_is_accepted(*d)) continue;
    Hypothesis h{model::Variant::of(*d), InputDeviation::None};
    if (fits(h)) return h;
  }
  return {};
}

std::string x_quantity(const probes::Probe& p) {
  switch (p.term) {
    case probes::Term::Diffuse: return p.scene.dir_lights.empty() ? "expected" : "n_dot_l";
    case probes::Term::Specular: return p.scene.dir_lights.empty() ? "expected" : "angle_from_r";
    case probes::Term::Attenuation: return p.scene.point_lights.empty() ? "expected" : "distance";
    case probes::Term::Spot: return p.scene.spot_lights.empty() ? "expected" : "spot_angle";
    default: return "expected";
  }
}

double x_of(const probes::Probe& p, const probes::Sample& s, const std::string& q,
            const glm::dvec3& expected) {
  if (q == "n_dot_l" || q == "angle_from_r") {
    const glm::dvec3 l = -glm::normalize(p.scene.dir_lights[0].dir);
    const double n_dot_l = glm::dot(s.n, l);
    if (q == "n_dot_l") return n_dot_l;
    const glm::dvec3 r = 2.0 * n_dot_l * s.n - l;
    return clamped_acos_deg(glm::dot(r, glm::normalize(p.scene.eye - s.p)));
  }
  if (q == "distance") return glm::length(p.scene.point_lights[0].pos - s.p);
  if (q == "spot_angle") {
    const auto& spot = p.scene.spot_lights[0];
    const glm::dvec3 l = glm::normalize(spot.pos - s.p);
    return clamped_acos_deg(glm::dot(glm::normalize(spot.dir), -l));
  }
  return luminance(expected);
}

// One sample through the scoring's own comparison.
PlotSample compare_sample(const model::Scene& scene, const model::Surface& surface,
                          const glm::dvec3& got, const Hypothesis& h,
                          const EvalSettings& settings) {
  const auto predicted = predict(scene, surface, h, settings.tolerance);
  SampleEval e;
  e.got = got;
  Fit one;
  score_sample(e, predicted, settings, one);
  PlotSample s;
  s.expected = predicted.total;
  s.got = got;
  s.ambient = model::shade(scene, surface, h.variant).ambient;
  s.decidable = one.undecidable == 0;
  s.pass = one.failed == 0;
  return s;
}

glm::dvec3 mesh_normal(const probes::MeshProbe& probe, const harness::MeshPixel& px) {
  const size_t t = static_cast<size_t>(px.triangle) * 3;
  glm::dvec3 n_obj(0.0);
  for (int k = 0; k < 3; ++k) n_obj += px.bary[k] * probe.mesh.normals[t + static_cast<size_t>(k)];
  const glm::dmat3 normal_matrix = glm::inverse(glm::transpose(glm::dmat3(probe.model_matrix)));
  return glm::normalize(normal_matrix * n_obj);
}

bool valid_triangle(const probes::MeshProbe& probe, const harness::MeshPixel& px) {
  return px.triangle >= 0 && static_cast<size_t>(px.triangle) < probe.mesh.triangles();
}

PlotSeries point_series(const Observation& o, const Hypothesis& h, const EvalSettings& settings) {
  const auto& p = *o.probe;
  PlotSeries out;
  out.probe = p.id;
  out.term = probes::term_id(p.term);
  out.description = p.description;
  out.x_quantity = x_quantity(p);
  if (out.x_quantity == "spot_angle") out.x_mark = p.scene.spot_lights[0].cutoff * kDegrees;
  for (size_t i = 0; i < p.samples.size() && i < o.result.color.size(); ++i) {
    if (!o.result.landed[i]) continue;
    const auto& s = p.samples[i];
    model::Surface surface{s.p, shaded_normal(p, s, h.input)};
    auto ps = compare_sample(p.scene, surface, glm::dvec3(o.result.color[i]), h, settings);
    ps.x = x_of(p, s, out.x_quantity, ps.expected);
    out.samples.push_back(ps);
  }
  return out;
}

PlotSeries mesh_series(const Observation& o, const Hypothesis& h, const EvalSettings& settings) {
  const auto& p = *o.mesh;
  PlotSeries out;
  out.probe = p.id;
  out.term = probes::term_id(p.term);
  out.description = p.description;
  out.x_quantity = "expected";
  for (const auto& px : o.mesh_result.pixels) {
    if (!px.interior || !valid_triangle(p, px)) continue;
    auto ps = compare_sample(p.scene, {px.p, mesh_normal(p, px)}, glm::dvec3(px.got), h, settings);
    ps.x = luminance(ps.expected);
    out.samples.push_back(ps);
  }
  return out;
}

void add_triangle(probes::Mesh& m, const glm::dvec3 (&p)[3], const glm::dvec3& n) {
  for (const auto& v : p) {
    m.positions.push_back(v);
    m.normals.push_back(n);
  }
}

}  // namespace

std::vector<PlotSeries> plot_series(const spec::Spec& spec, const std::vector<Observation>& obs,
                                    const EvalSettings& settings) {
  std::vector<PlotSeries> out;
  std::vector<probes::Term> terms;
  for (const auto& o : obs)
    if (std::find(terms.begin(), terms.end(), o.term()) == terms.end()) terms.push_back(o.term());
  for (auto term : terms) {
    std::vector<const Observation*> mine;
    for (const auto& o : obs)
      if (o.term() == term) mine.push_back(&o);
    const Hypothesis h = decided_hypothesis(spec, mine, settings);
    for (const auto* o : mine)
      out.push_back(o->mesh ? mesh_series(*o, h, settings) : point_series(*o, h, settings));
  }
  return out;
}

probes::MeshProbe render_probe(const probes::Available& lights, int width, int height) {
  probes::MeshProbe p;
  p.id = "render.sphere_on_plane";
  p.term = probes::Term::Sum;
  p.description = "a unit sphere resting on a plane, every light of the spec on";
  p.camera.eye = {0.0, 2.4, 4.6};  // looking down: the plane fills the frame, no horizon
  p.camera.target = {0.0, -0.6, 0.0};
  p.camera.fov_y = 0.75;
  p.camera.width = width;
  p.camera.height = height;
  p.scene.eye = p.camera.eye;
  p.scene.material.ambient = {0.22, 0.22, 0.24};  // a light grey: the lights give the colour
  p.scene.material.diffuse = {0.72, 0.70, 0.68};
  p.scene.material.specular = {0.55, 0.55, 0.55};
  p.scene.material.shininess = 40.0;
  if (lights.directional) {
    model::DirLight d;
    d.dir = glm::normalize(glm::dvec3(-0.45, -1.0, -0.55));
    d.ambient = {0.10, 0.10, 0.11};
    d.diffuse = {0.45, 0.43, 0.40};
    d.specular = {0.50, 0.50, 0.50};
    p.scene.dir_lights = {d};
  }
  if (lights.point) {
    model::PointLight l;
    l.pos = {1.7, 0.5, 1.5};
    l.ambient = {0.03, 0.03, 0.03};
    l.diffuse = {1.10, 0.80, 0.55};
    l.specular = {0.90, 0.80, 0.70};
    l.attenuation = 0.6;
    p.scene.point_lights = {l};
  }
  if (lights.spot) {
    model::SpotLight s;
    s.pos = {-1.6, 2.6, 1.3};
    s.dir = glm::normalize(glm::dvec3(-1.2, -1.0, 0.7) - s.pos);
    s.cutoff = 0.28;
    s.exponent = 4.0;
    s.ambient = {0.02, 0.02, 0.03};
    s.diffuse = {0.60, 0.75, 1.30};
    s.specular = {0.60, 0.70, 1.00};
    s.attenuation = 0.08;
    p.scene.spot_lights = {s};
  }
  probes::fit_scene(lights, p.scene);
  // One mesh: the sphere (normals from its centre) and the plane y = −1 beneath it.
  p.mesh = probes::uv_sphere(40, 24, 1.0);
  const int cells = 24;
  const double half = 24.0;
  auto at = [&](int i, int j) {
    return glm::dvec3(-half + 2.0 * half * i / cells, -1.0, -half + 2.0 * half * j / cells);
  };
  const glm::dvec3 up(0.0, 1.0, 0.0);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      add_triangle(p.mesh, {at(i, j), at(i, j + 1), at(i + 1, j + 1)}, up);
      add_triangle(p.mesh, {at(i, j), at(i + 1, j + 1), at(i + 1, j)}, up);
    }
  return p;
}

RenderImage render_image(const probes::MeshProbe& probe, const harness::MeshResult& result,
                         const EvalSettings& settings) {
  RenderImage img;
  img.id = probe.id;
  img.description = probe.description;
  img.width = probe.camera.width;
  img.height = probe.camera.height;
  const size_t n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height);
  img.state.assign(n, RenderImage::kBackground);
  img.expected.assign(n, glm::vec3(0.0f));
  img.got.assign(n, glm::vec3(0.0f));
  img.ratio.assign(n, 0.0f);
  img.failed.assign(n, 0);
  for (const auto& px : result.pixels) {
    if (px.pixel < 0 || static_cast<size_t>(px.pixel) >= n || !valid_triangle(probe, px)) continue;
    const size_t i = static_cast<size_t>(px.pixel);
    const model::Surface surface{px.p, mesh_normal(probe, px)};
    const auto predicted = predict(probe.scene, surface, {}, settings.tolerance);
    SampleEval e;
    e.got = glm::dvec3(px.got);
    Fit one;
    score_sample(e, predicted, settings, one);
    img.expected[i] = glm::vec3(predicted.total);
    img.got[i] = glm::vec3(px.got);
    // At a silhouette the two draws may cover a pixel differently: shown, not judged.
    const bool decided = px.interior && one.undecidable == 0;
    img.state[i] = decided ? RenderImage::kDecided : RenderImage::kUndecidable;
    if (!decided) continue;
    img.ratio[i] = static_cast<float>(std::min(one.max_ratio, 1e30));
    img.failed[i] = one.failed > 0 ? 1 : 0;
  }
  return img;
}

}  // namespace fiatlux::check
