// Mesh probes: the reference per pixel on exactly the inputs the capture pass measured there.
#include <cmath>

#include "check/check.h"

namespace fiatlux::check {

Fit evaluate_mesh(const probes::MeshProbe& probe, const harness::MeshResult& result,
                  const Hypothesis& h, const EvalSettings& settings) {
  Fit fit;
  const glm::dmat3 m3(probe.model_matrix);
  const glm::dmat3 normal_matrix = glm::inverse(glm::transpose(m3));
  for (const auto& px : result.pixels) {
    if (!px.interior) continue;  // coverage at a triangle's silhouette edge is ambiguous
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
        const glm::dvec3 p = glm::dvec3(probe.model_matrix * glm::dvec4(probe.mesh.positions[v], 1.0));
        const glm::dvec3 n = glm::normalize(normal_matrix * probe.mesh.normals[v]);
        const auto c = predict(probe.scene, {p, n}, corner, settings.tolerance);
        predicted.total += px.bary[k] * c.total;
        predicted.bound += px.bary[k] * c.bound;
        predicted.undecidable |= c.undecidable;
      }
      e.n = glm::normalize(normal_matrix * n_obj);
    } else {
      glm::dvec3 n = normal_matrix * n_obj;
      if (h.input == InputDeviation::NormalMatrixMissing) n = m3 * n_obj;
      if (h.input != InputDeviation::NoNormalizeNormal) n = glm::normalize(n);
      e.n = n;
      predicted = predict(probe.scene, {px.p, n}, h, settings.tolerance);
    }
    score_sample(std::move(e), predicted, settings, fit);
    if (settings.stop_at_first_failure && fit.failed > 0) break;
  }
  return fit;
}

}  // namespace fiatlux::check
