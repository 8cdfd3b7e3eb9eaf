// Compares one probe's measured colours with a hypothesis about what the shader computes: the
// exact model, an accepted variant, or (for the diagnosis) a known mistake. Pure: no GL.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "check/result.h"
#include "harness/harness.h"
#include "model/tolerance.h"
#include "model/variant.h"
#include "probes/probe.h"

namespace fiatlux::check {

// Mistakes that change the model's inputs rather than its formula.
enum class InputDeviation {
  None,
  NormalMatrixMissing,  // n = normalize(mat3(M)·n_obj): the model matrix, not its inverse transpose
  NoNormalizeNormal,    // n = inverse-transpose(M)·n_obj, never renormalised
  PerVertex,            // lighting evaluated per vertex and interpolated (Gouraud)
};
const char* input_deviation_id(InputDeviation d);  // "", "normal_matrix_missing", ...

// Which lights a formula mistake applies to: students often get one light's function wrong.
enum class Scope { AllLights, Directional, Point, Spot };
const char* scope_name(Scope s);  // "", "directional", "point", "spot"

struct Hypothesis {
  model::Variant variant;
  InputDeviation input = InputDeviation::None;
  Scope scope = Scope::AllLights;
  // Only the first `elements_used` elements of each light array contribute (0: all of them;
  // 1: the catalogued first_element_only).
  int elements_used = 0;
  // The whole output multiplied by this factor (a substitution rule's fitted constant; 1: none).
  double output_scale = 1.0;
  std::string str() const;  // "exact", "blinn_phong", "normal_matrix_missing+diffuse_unclamped"
  bool operator==(const Hypothesis&) const = default;
};

struct EvalSettings {
  model::ToleranceConfig tolerance;
  bool clamp_allowed = true;
  // Stop at the first sample that fails (the Fit then counts the samples up to it): the
  // diagnosis's cheap rejection of a hypothesis, which needs only to know that it does not fit.
  bool stop_at_first_failure = false;
  // Stop once more than this many samples fail: a share test (substitutions.cc) that needs a
  // given share of the samples to fit knows its answer then. The Fit counts the samples up to it.
  size_t max_failed = SIZE_MAX;
  bool enough(size_t failed) const {
    return (stop_at_first_failure && failed > 0) || failed > max_failed;
  }
};

// What a hypothesis predicts at one surface point: the colour, its bound, and whether float32
// can decide it there (see model/tolerance.h).
struct Prediction {
  glm::dvec3 total{0.0}, bound{0.0};
  bool undecidable = false;
};
Prediction predict(const model::Scene& scene, const model::Surface& surface, const Hypothesis& h,
                   const model::ToleranceConfig& config);

// The exact model: Hypothesis{} with nothing changed.
bool is_exact(const Hypothesis& h);
// What `h` predicts for sample i of a point probe: the surface as the hypothesis sees it, the
// bound widened for a normal that is not unit length.
Prediction predict_sample(const probes::Probe& probe, size_t i, const Hypothesis& h,
                          const EvalSettings& settings);
// predict_sample under the exact model for every sample of `probe`. It needs nothing the
// student's shader draws, so the check computes it beside the draws (check.cc); evaluate() takes
// it in place of computing the same numbers again, so it must be made with the same settings.
std::vector<Prediction> predict_exact(const probes::Probe& probe, const EvalSettings& settings);

// Compares e.got with the prediction and adds the outcome to `fit`.
void score_sample(SampleEval e, const Prediction& predicted, const EvalSettings& settings,
                  Fit& fit);

// The world normal a shader with `input` would light the sample with.
glm::dvec3 shaded_normal(const probes::Probe& probe, const probes::Sample& s, InputDeviation input);

// Evaluates every landed sample of `result` against `h`. Samples that did not land are skipped
// (the position term reports them).
// `exact`: predict_exact(probe) when computed already; used only for the exact hypothesis.
Fit evaluate(const probes::Probe& probe, const harness::ProbeResult& result, const Hypothesis& h,
             const EvalSettings& settings, const std::vector<Prediction>* exact = nullptr);

// Adds b into a (counts, maxima, the worse of the two worst samples).
void merge(Fit& a, const Fit& b);

}  // namespace fiatlux::check
