// Mesh probes: the reference per pixel on exactly the inputs the capture pass measured there.
#include <cmath>

#include "check/check.h"

namespace fiatlux::check {
namespace {

// The mesh's matrices, the same for every pixel.
struct MeshFrame {
  explicit MeshFrame(const probes::MeshProbe& p)
      : probe(p), m3(p.model_matrix), normal_matrix(glm::inverse(glm::transpose(m3))) {}
  const probes::MeshProbe& probe;
  glm::dmat3 m3, normal_matrix;
};

// Scores interior pixel `px` against `h` into `fit`.
void score_pixel(const MeshFrame& f, const harness::MeshPixel& px, const Hypothesis& h,
                 const EvalSettings& settings, Fit& fit) {
  const probes::MeshProbe& probe = f.probe;
  const size_t t = static_cast<size_t>(px.triangle) * 3;
  // The interpolated object normal, then what each hypothesis lights with.
  glm::dvec3 n_obj(0.0);
  for (int k = 0; k < 3; ++k) n_obj += px.bary[k] * probe.mesh.normals[t + static_cast<size_t>(k)];
  SampleEval e;
  e.probe = probe.id;
  e.pixel = px.pixel;
  e.p = px.p;
  e.got = glm::dvec3(px.got);
  Prediction predicted;
  if (h.input == InputDeviation::PerVertex) {
    // Gouraud: the model at each corner (normal transformed and normalised there), then
    // interpolated with the same barycentrics as the rasteriser's.
    Hypothesis corner = h;
    corner.input = InputDeviation::None;
    for (int k = 0; k < 3; ++k) {
      const size_t v = t + static_cast<size_t>(k);
      const glm::dvec3 p =
          glm::dvec3(probe.model_matrix * glm::dvec4(probe.mesh.positions[v], 1.0));
      const glm::dvec3 n = glm::normalize(f.normal_matrix * probe.mesh.normals[v]);
      const auto c = predict(probe.scene, {p, n}, corner, settings.tolerance);
      predicted.total += px.bary[k] * c.total;
      predicted.bound += px.bary[k] * c.bound;
      predicted.undecidable |= c.undecidable;
    }
    e.n = glm::normalize(f.normal_matrix * n_obj);
  } else {
    glm::dvec3 n = f.normal_matrix * n_obj;
    if (h.input == InputDeviation::NormalMatrixMissing) n = f.m3 * n_obj;
    if (h.input != InputDeviation::NoNormalizeNormal) n = glm::normalize(n);
    e.n = n;
    predicted = predict(probe.scene, {px.p, n}, h, settings.tolerance);
  }
  score_sample(std::move(e), predicted, settings, fit);
}

}  // namespace

Fit evaluate_mesh(const probes::MeshProbe& probe, const harness::MeshResult& result,
                  const Hypothesis& h, const EvalSettings& settings) {
  Fit fit;
  const MeshFrame frame(probe);
  for (const auto& px : result.pixels) {
    if (!px.interior) continue;  // coverage at a triangle's silhouette edge is ambiguous
    score_pixel(frame, px, h, settings, fit);
    if (settings.enough(fit.failed)) break;
  }
  return fit;
}

Fit evaluate_pixels(const probes::MeshProbe& probe, const harness::MeshResult& result,
                    const Hypothesis& h, const EvalSettings& settings,
                    const std::vector<size_t>& indices) {
  Fit fit;
  const MeshFrame frame(probe);
  for (size_t i : indices) {
    if (i >= result.pixels.size() || !result.pixels[i].interior) continue;
    score_pixel(frame, result.pixels[i], h, settings, fit);
    if (settings.enough(fit.failed)) break;
  }
  return fit;
}

std::vector<size_t> failing_pixels(const probes::MeshProbe& probe,
                                   const harness::MeshResult& result, const EvalSettings& settings,
                                   size_t limit) {
  std::vector<size_t> out;
  const MeshFrame frame(probe);
  for (size_t i = 0; i < result.pixels.size() && out.size() < limit; ++i) {
    if (!result.pixels[i].interior) continue;
    Fit one;
    score_pixel(frame, result.pixels[i], Hypothesis{}, settings, one);
    if (one.failed > 0) out.push_back(i);
  }
  return out;
}

}  // namespace fiatlux::check
