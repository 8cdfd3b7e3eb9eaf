#include "check/evaluate.h"

#include <cmath>

#include "check/check.h"
#include "model/reference.h"

namespace fiatlux::check {

const char* input_deviation_id(InputDeviation d) {
  switch (d) {
    case InputDeviation::None: return "";
    case InputDeviation::NormalMatrixMissing: return "normal_matrix_missing";
    case InputDeviation::NoNormalizeNormal: return "no_normalize_normal";
    case InputDeviation::PerVertex: return "gouraud";
  }
  return "";
}

const char* scope_name(Scope s) {
  switch (s) {
    case Scope::AllLights: return "";
    case Scope::Directional: return "directional";
    case Scope::Point: return "point";
    case Scope::Spot: return "spot";
  }
  return "";
}

std::string Hypothesis::str() const {
  std::string s = input_deviation_id(input);
  if (!variant.exact()) s += (s.empty() ? "" : "+") + variant.to_string();
  if (scope != Scope::AllLights) s += std::string(" (") + scope_name(scope) + " light only)";
  if (elements_used == 1) s += (s.empty() ? "" : "+") + std::string("first_element_only");
  if (elements_used > 1)
    s += (s.empty() ? "" : "+") + std::string("first_") + std::to_string(elements_used) +
         "_elements";
  if (output_scale != 1.0) s += (s.empty() ? "" : "+") + std::string("output_scaled");
  return s.empty() ? "exact" : s;
}

namespace {

Prediction predict_variant(const model::Scene& scene, const model::Surface& surface,
                           const model::Variant& variant, const model::ToleranceConfig& config) {
  const auto shading = model::shade(scene, surface, variant);
  Prediction p;
  p.total = shading.total;
  const bool nan = std::isnan(p.total.x) || std::isnan(p.total.y) || std::isnan(p.total.z);
  if (nan) return p;
  const auto tol = model::tolerance(scene, surface, shading, variant, config);
  p.bound = tol.bound;
  p.undecidable = tol.undecidable;
  return p;
}

// A mistake in one kind of light only: that kind's lights under the variant, the others exact.
// The two parts' bounds add (each part's rounding is independent).
}  // namespace

Prediction predict(const model::Scene& scene_in, const model::Surface& surface, const Hypothesis& h,
                   const model::ToleranceConfig& config) {
  if (h.output_scale != 1.0) {
    // k · (the rest of the hypothesis): one more multiplication, rounded once.
    Hypothesis unscaled = h;
    unscaled.output_scale = 1.0;
    Prediction p = predict(scene_in, surface, unscaled, config);
    const double k = std::abs(h.output_scale);
    p.total *= h.output_scale;
    p.bound = p.bound * k + glm::abs(p.total) * 0x1p-23;
    return p;
  }
  model::Scene truncated;
  const size_t used = static_cast<size_t>(h.elements_used);
  if (used > 0) {
    truncated = scene_in;
    if (truncated.dir_lights.size() > used) truncated.dir_lights.resize(used);
    if (truncated.point_lights.size() > used) truncated.point_lights.resize(used);
    if (truncated.spot_lights.size() > used) truncated.spot_lights.resize(used);
  }
  const model::Scene& scene = used > 0 ? truncated : scene_in;
  if (h.scope == Scope::AllLights) return predict_variant(scene, surface, h.variant, config);
  model::Scene mine = scene, rest = scene;
  mine.dir_lights.clear();
  mine.point_lights.clear();
  mine.spot_lights.clear();
  switch (h.scope) {
    case Scope::Directional:
      mine.dir_lights = scene.dir_lights;
      rest.dir_lights.clear();
      break;
    case Scope::Point:
      mine.point_lights = scene.point_lights;
      rest.point_lights.clear();
      break;
    case Scope::Spot:
      mine.spot_lights = scene.spot_lights;
      rest.spot_lights.clear();
      break;
    case Scope::AllLights: break;
  }
  const auto a = predict_variant(mine, surface, h.variant, config);
  const auto b = predict_variant(rest, surface, model::Variant{}, config);
  return {a.total + b.total, a.bound + b.bound, a.undecidable || b.undecidable};
}

glm::dvec3 shaded_normal(const probes::Probe& probe, const probes::Sample& s,
                         InputDeviation input) {
  // Per-vertex lighting of a single point is per-pixel lighting: points cannot show it.
  if (input == InputDeviation::None || input == InputDeviation::PerVertex) return s.n;
  // What the harness fed: n_obj = normalize(transpose(M3)·n)·scale.
  const glm::dmat3 m3(probe.model_matrix);
  const glm::dvec3 n_obj = glm::normalize(glm::transpose(m3) * s.n) * probe.normal_scale;
  if (input == InputDeviation::NormalMatrixMissing) return glm::normalize(m3 * n_obj);
  return glm::inverse(glm::transpose(m3)) * n_obj;  // the right direction, the wrong length
}

void score_sample(SampleEval e, const Prediction& predicted, const EvalSettings& settings,
                  Fit& fit) {
  const glm::dvec3 got = e.got;
  ++fit.samples;
  for (int k = 0; k < 3; ++k) {
    if (std::isnan(got[k])) ++fit.nan;
    else if (std::isinf(got[k])) ++fit.inf;
  }
  e.expected = predicted.total;
  // A hypothesis that predicts a value float32 cannot hold (NaN from pow of a negative base, or
  // an overflow past FLT_MAX) is matched by the same non-finite value and by nothing else: that
  // is evidence, not noise.
  constexpr double kFloatMax = 3.4028234663852886e38;
  bool non_finite = false, near_overflow = false;
  for (int k = 0; k < 3; ++k) {
    non_finite |= std::isnan(e.expected[k]) || std::abs(e.expected[k]) > kFloatMax;
    // Within a few orders of FLT_MAX a float32 evaluation may or may not overflow: undecidable.
    near_overflow |= std::abs(e.expected[k]) > 1e-4 * kFloatMax;
  }
  if (near_overflow && !std::isnan(e.expected.x + e.expected.y + e.expected.z)) {
    ++fit.undecidable;
    return;
  }
  if (non_finite) {
    bool match = true;
    for (int k = 0; k < 3; ++k) {
      const double x = e.expected[k], g = got[k];
      if (std::isnan(x)) match &= std::isnan(g);
      else if (std::abs(x) > kFloatMax)
        match &= std::isinf(g) && std::signbit(g) == std::signbit(x);
      else match &= std::isfinite(g) && std::abs(g - x) <= 1e-3 * std::max(1.0, std::abs(x));
    }
    e.pass = match;
    e.ratio = match ? 0.0 : INFINITY;
  } else {
    e.bound = predicted.bound;
    if (predicted.undecidable) {
      ++fit.undecidable;
      return;
    }
    const auto cmp = model::compare(e.expected, got, e.bound, settings.clamp_allowed);
    e.pass = cmp.pass;
    if (cmp.clamped) ++fit.clamped;
    e.ratio = cmp.got_non_finite ? INFINITY : cmp.ratio;
    for (int k = 0; k < 3; ++k) {
      const double err = std::abs(got[k] - e.expected[k]);
      if (!std::isfinite(err)) continue;
      fit.max_abs_error = std::max(fit.max_abs_error, cmp.pass ? cmp.error[k] : err);
      const double scale = std::max(std::abs(e.expected[k]), 1e-3);
      fit.max_rel_error = std::max(fit.max_rel_error, (cmp.pass ? cmp.error[k] : err) / scale);
    }
  }
  ++fit.decidable;
  if (!e.pass) ++fit.failed;
  fit.max_ratio = std::max(fit.max_ratio, e.ratio);
  if (!fit.worst || e.ratio > fit.worst->ratio) fit.worst = std::move(e);
}

bool is_exact(const Hypothesis& h) { return h == Hypothesis{}; }

Prediction predict_sample(const probes::Probe& probe, size_t i, const Hypothesis& h,
                          const EvalSettings& settings) {
  const auto& s = probe.samples[i];
  model::Surface surface{s.p, shaded_normal(probe, s, h.input)};
  // The bound assumes a unit normal (its error normal_ulps·u absolute); an unnormalised one is
  // off by as much relative to its length.
  model::ToleranceConfig config = settings.tolerance;
  config.normal_ulps *= std::max(1.0, glm::length(surface.n));
  return predict(probe.scene, surface, h, config);
}

std::vector<Prediction> predict_exact(const probes::Probe& probe, const EvalSettings& settings) {
  std::vector<Prediction> out;
  out.reserve(probe.samples.size());
  for (size_t i = 0; i < probe.samples.size(); ++i)
    out.push_back(predict_sample(probe, i, Hypothesis{}, settings));
  return out;
}

namespace {

// Scores landed sample i of a point probe against `h` into `fit`.
void score_point(const probes::Probe& probe, const harness::ProbeResult& result, size_t i,
                 const Hypothesis& h, const EvalSettings& settings,
                 const std::vector<Prediction>* cached, Fit& fit) {
  const auto& s = probe.samples[i];
  SampleEval e;
  e.probe = probe.id;
  e.index = static_cast<int>(i);
  e.pixel = s.pixel;
  e.p = s.p;
  e.n = s.n;
  e.got = glm::dvec3(result.color[i]);
  score_sample(std::move(e), cached ? (*cached)[i] : predict_sample(probe, i, h, settings),
               settings, fit);
}

}  // namespace

Fit evaluate(const probes::Probe& probe, const harness::ProbeResult& result, const Hypothesis& h,
             const EvalSettings& settings, const std::vector<Prediction>* exact) {
  Fit fit;
  const bool cached = exact != nullptr && exact->size() == probe.samples.size() && is_exact(h);
  for (size_t i = 0; i < probe.samples.size() && i < result.color.size(); ++i) {
    if (!result.landed[i]) continue;
    score_point(probe, result, i, h, settings, cached ? exact : nullptr, fit);
    if (settings.enough(fit.failed)) break;
  }
  return fit;
}

std::vector<size_t> failing_samples(const Observation& o, const EvalSettings& settings,
                                    size_t limit) {
  std::vector<size_t> out;
  if (o.mesh) return failing_pixels(*o.mesh, o.mesh_result, settings, limit);
  const auto& probe = *o.probe;
  const bool cached = o.exact != nullptr && o.exact->size() == probe.samples.size();
  for (size_t i = 0; i < probe.samples.size() && i < o.result.color.size() && out.size() < limit;
       ++i) {
    if (!o.result.landed[i]) continue;
    Fit one;
    score_point(probe, o.result, i, Hypothesis{}, settings, cached ? o.exact : nullptr, one);
    if (one.failed > 0) out.push_back(i);
  }
  return out;
}

Fit evaluate_samples(const Observation& o, const Hypothesis& h, const EvalSettings& settings,
                     const std::vector<size_t>& indices) {
  if (o.mesh) return evaluate_pixels(*o.mesh, o.mesh_result, h, settings, indices);
  Fit fit;
  for (size_t i : indices) {
    if (i >= o.probe->samples.size() || i >= o.result.color.size() || !o.result.landed[i]) continue;
    score_point(*o.probe, o.result, i, h, settings, nullptr, fit);
    if (settings.enough(fit.failed)) break;
  }
  return fit;
}

Fit evaluate(const Observation& o, const Hypothesis& h, const EvalSettings& settings) {
  if (o.mesh) return evaluate_mesh(*o.mesh, o.mesh_result, h, settings);
  return evaluate(*o.probe, o.result, h, settings, o.exact);
}

void merge(Fit& a, const Fit& b) {
  a.samples += b.samples;
  a.decidable += b.decidable;
  a.failed += b.failed;
  a.undecidable += b.undecidable;
  a.nan += b.nan;
  a.inf += b.inf;
  a.clamped += b.clamped;
  a.max_abs_error = std::max(a.max_abs_error, b.max_abs_error);
  a.max_rel_error = std::max(a.max_rel_error, b.max_rel_error);
  a.max_ratio = std::max(a.max_ratio, b.max_ratio);
  if (b.worst && (!a.worst || b.worst->ratio > a.worst->ratio)) a.worst = b.worst;
}

}  // namespace fiatlux::check
