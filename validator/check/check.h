// `fiatlux check`: lint, then render every probe the spec's lights call for with the student's
// own program, and decide term by term whether the output is the light model's.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check/internal/cost.h"
#include "check/result.h"
#include "check/evaluate.h"
#include "check/samples.h"
#include "gl/backend.h"
#include "gl/draw_clock.h"
#include "gl/environment.h"
#include "lint/lint.h"
#include "probes/catalogue.h"

namespace fiatlux::check {

// Where a shaded point stands in a scene, in words, for each light that is on (at most two):
// the distance to a point or spot light, the angle from the spot's axis, and the light's angle
// from the normal ("straight above the surface", "at 40° from the normal", "at a grazing angle",
// "behind the surface"). "" for a scene lit in view space (its positions are not the world's).
std::string sample_setting(const model::Scene& scene, const glm::dvec3& p, const glm::dvec3& n);

// What a check spends to reach its verdict (docs/QUALITY.md has the measured trade):
//   quick     point probes only on a 16×16 grid, single-mistake diagnosis
//   standard  every probe on a 32×32 grid, mesh probes, pairs in the diagnosis (the default)
//   thorough  a 64×64 grid, mesh probes at twice the resolution, the extreme probes
// Every level compiles with llvmpipe's JIT optimisation off (GALLIVM_PERF=nopt), which halves
// the compile cost and changes no sample beyond its tolerance (tests/unit/check proves it on
// the corpus); set FIATLUX_JIT_OPT=1 to keep the driver's default.
enum class Quality { Quick, Standard, Thorough };
const char* quality_name(Quality q);
Expected<Quality> parse_quality(const std::string& s);

// The driver environment a check at `quality` runs best in (gl/environment.h): no shader cache,
// the JIT optimisation off, and at quick and standard quality rasterising on the drawing thread
// (LP_NUM_THREADS=0: their draws are small, and handing each to rasteriser threads cost more than
// it saved, docs/BENCHMARKS.md); thorough's denser probes keep Mesa's threads. The program sets it
// before its first check (Mesa reads it at the first context); run_check only reads it.
gl::DriverPolicy driver_policy(Quality quality);

struct CheckOptions {
  gl::BackendKind backend = gl::BackendKind::Auto;
  Quality quality = Quality::Standard;
  int grid = 0;  // 0: the quality level's grid
  bool diagnose = true;
  bool keep_samples = false;  // fill CheckResult::series and ::renders (samples.h), for pictures
  bool cost = true;           // measure CheckResult::cost (not at quick: no mesh draw to time)
  // When glslang rejects the pair, compile it with the GL driver too and say whether it accepts it.
  bool driver_second_opinion = true;
  // Do what needs nothing from the student's shader on a second thread, beside the driver's work:
  // the lint while the GL context is made, then the mesh probes' capture pass in a context of
  // its own (harness/capture.h), the exact model's predictions and the SPIR-V count while the
  // driver compiles and draws. false does it all on the calling thread. Same result either way.
  bool parallel = true;
  // The pair's lint when the caller ran it already (grade-one emits it before the check, so that
  // it survives a driver crash): not run again. Must be run_lint of the same spec and pair.
  const lint::LintResult* lint = nullptr;
  // Counts the time the student's program spends drawing (gl/draw_clock.h) on the backend the
  // check makes; `fiatlux grade` limits it. Must outlive the check.
  gl::DrawClock* draw_clock = nullptr;
};

// Where a check gets its GL context: one it makes of a kind (on first use, so that a pair that
// stops at lint makes none), or one the caller made (a test's stub backend, a driver shared by
// several checks).
class BackendSource {
 public:
  explicit BackendSource(gl::BackendKind kind, gl::DrawClock* clock = nullptr);
  explicit BackendSource(gl::RenderBackend& given);

  Expected<gl::RenderBackend*> get();  // made on the first call; the same one after
  // The API of the context it makes (before the first get(); a given backend keeps its own).
  void use_api(gl::ContextApi api) { api_ = api; }
  // The kind it makes, for a second context beside it (the capture pass); none for a given one.
  std::optional<gl::BackendKind> kind() const { return kind_; }

 private:
  std::optional<gl::BackendKind> kind_;
  gl::ContextApi api_ = gl::ContextApi::Core;
  gl::DrawClock* clock_ = nullptr;
  gl::RenderBackend* backend_ = nullptr;
  std::unique_ptr<gl::RenderBackend> owned_;
  std::optional<Error> failed_;
};

// The check's stages, in order (check.cc): plan (the probes and settings), lint (beside the
// context, check/internal/prefetch.h), build (the driver's compile and link), draw (every probe), score (term
// by term), diagnose (the failing terms), report data (pictures, cost, verdict, notes). A stage
// that stops the check fills the verdict; timings are recorded at the one exit.
CheckResult run_check(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                      const CheckOptions& options, BackendSource& backend);
// The same on a backend of options.backend's kind.
CheckResult run_check(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                      const CheckOptions& options);

// Links each lint finding to the failing terms it may explain (TermResult::lint_refs, and a note
// "may be explained by: ..."): a finding about a uniform links to the terms that uniform feeds
// (lint::terms_fed_by); one about an unknown uniform or an attribute, to every failing term. A
// term whose diagnosis names a mistake is left as it is: the mistake explains it.
void link_lint_to_terms(const spec::Spec& spec, CheckResult& result);

// The scoring step on its own, for tests with a stub backend or synthetic observations.
struct Observation {
  const probes::Probe* probe = nullptr;  // a point probe and its result, or
  harness::ProbeResult result;
  const probes::MeshProbe* mesh = nullptr;  // a mesh probe and its result
  harness::MeshResult mesh_result;
  // A point probe's predict_exact(), computed beside the draws; null: evaluate() computes it.
  const std::vector<Prediction>* exact = nullptr;

  probes::Term term() const { return probe ? probe->term : mesh->term; }
  const std::string& id() const { return probe ? probe->id : mesh->id; }
  int misplaced() const { return probe ? result.misplaced : mesh_result.misplaced; }
  size_t samples() const { return probe ? result.landed.size() : mesh_result.pixels.size(); }
};

// Evaluates whichever kind of probe the observation holds (evaluate.cc, evaluate_mesh.cc).
Fit evaluate(const Observation& o, const Hypothesis& h, const EvalSettings& settings);
// A probe's landed samples (a mesh probe's interior pixels) where the exact model fails, in
// order, at most `limit`: the discriminating subset the diagnosis tries a hypothesis on first.
std::vector<size_t> failing_samples(const Observation& o, const EvalSettings& settings,
                                    size_t limit);
// Evaluates only samples `indices` of a probe (of a mesh probe: indices into its pixels).
Fit evaluate_samples(const Observation& o, const Hypothesis& h, const EvalSettings& settings,
                     const std::vector<size_t>& indices);
Fit evaluate_mesh(const probes::MeshProbe& probe, const harness::MeshResult& result,
                  const Hypothesis& h, const EvalSettings& settings);
// evaluate_mesh on pixels `indices` only, and the interior pixels where the exact model fails
// (evaluate_mesh.cc).
Fit evaluate_pixels(const probes::MeshProbe& probe, const harness::MeshResult& result,
                    const Hypothesis& h, const EvalSettings& settings,
                    const std::vector<size_t>& indices);
std::vector<size_t> failing_pixels(const probes::MeshProbe& probe,
                                   const harness::MeshResult& result, const EvalSettings& settings,
                                   size_t limit);
std::vector<TermResult> score_terms(const spec::Spec& spec, const std::vector<Observation>& obs,
                                    const EvalSettings& settings);

probes::Available available_lights(const spec::Spec& spec);

// What each captured vertex output holds, judged on the probe with a non-uniform model matrix.
std::vector<VertexOutput> match_vertex_outputs(const std::vector<Observation>& obs,
                                               const std::vector<std::string>& names);
EvalSettings eval_settings(const spec::Spec& spec);

}  // namespace fiatlux::check
