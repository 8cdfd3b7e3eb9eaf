// What a check concludes, as every report reads it: the verdict, each term's result, the
// diagnosis, the pictures' samples, the timings and the informative cost. Only plain data: no GL,
// harness or probe type is seen through it, so report/ (and a grade run's reports) depend on the
// check's result, never on how it was drawn (docs/ARCHITECTURE.md). run_check fills it (check.h).
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "lint/lint.h"

namespace fiatlux::check {

// One sample's comparison.
struct SampleEval {
  std::string probe;  // the probe's id
  int index = 0;      // into probe.samples
  int pixel = 0;
  glm::dvec3 p{0.0}, n{0.0};  // the sample's world position and normal
  bool decidable = true;
  bool pass = true;
  glm::dvec3 expected{0.0}, got{0.0}, bound{0.0};
  double ratio = 0.0;  // max over components of error / bound
};

struct Fit {
  int samples = 0;  // landed samples considered
  int decidable = 0;
  int failed = 0;
  int undecidable = 0;
  int nan = 0, inf = 0;        // in the measured colours
  int clamped = 0;             // samples that pass only as the model's colour clamped to [0, 1]
  double max_abs_error = 0.0;  // over decidable samples
  double max_rel_error = 0.0;
  double max_ratio = 0.0;  // worst error / bound; ≤ 1 everywhere means the hypothesis fits
  std::optional<SampleEval> worst;
  bool fits() const { return failed == 0 && decidable > 0; }
};

// The shader's informative cost (check/internal/cost.h measures it): never scored, never in a golden.
struct ShaderCost {
  // SPIR-V instructions glslang generates per stage (unoptimised, OpenGL SPIR-V with automatic
  // locations), counting the function bodies only; -1 when glslang could not generate SPIR-V.
  int vertex_spirv = -1, fragment_spirv = -1;
  std::string spirv_error;  // why there are no counts

  // The fragment time: a mesh probe (the check's first, drawn already at its own size, so its
  // pipeline is compiled) at width × height, `repeats` timed draws; medians, in milliseconds per million shaded pixels
  // (equal to nanoseconds per pixel), the draw's fixed cost included. `pixels`: those covered.
  bool timed = false;
  std::string not_timed;  // why not (quick quality, no GL, ...)
  int width = 0, height = 0, repeats = 0;
  uint64_t pixels = 0;
  double wall_ms_per_mpixel = -1.0;   // glFinish-bracketed wall time
  double query_ms_per_mpixel = -1.0;  // GL_TIME_ELAPSED; -1 when the driver gave none
};

// One sample of a probe, against the hypothesis that decided its term (the exact model, or the
// accepted variant that matched).
struct PlotSample {
  double x = 0.0;  // the probe's sweep quantity (PlotSeries::x_quantity)
  glm::dvec3 expected{0.0}, got{0.0};
  glm::dvec3 ambient{0.0};  // the model's ambient share of `expected`
  bool decidable = true;
  bool pass = true;
};

struct PlotSeries {
  std::string probe, term, description;
  // What x is: "n_dot_l" (diffuse), "angle_from_r" (specular, degrees), "distance" (attenuation,
  // world units), "spot_angle" (degrees from the spot axis), "expected" (the expected luminance:
  // terms with no single sweep quantity are plotted measured against expected).
  std::string x_quantity;
  double x_mark = NAN;  // a reference line at this x (the spot cutoff, degrees); NaN: none
  std::vector<PlotSample> samples;
};

// An image of the reference and of the student's program, pixel by pixel (row 0 at the bottom).
struct RenderImage {
  enum Pixel : std::uint8_t { kBackground, kDecided, kUndecidable };
  std::string id, description;
  int width = 0, height = 0;
  std::vector<std::uint8_t> state;       // Pixel, per pixel
  std::vector<glm::vec3> expected, got;  // per pixel (zero on the background)
  std::vector<float> ratio;  // max over channels of |got − expected| / bound (decided pixels)
  std::vector<std::uint8_t> failed;  // per pixel: outside the bound
};

enum class TermStatus { Pass, Fail, Skipped };
const char* term_status_name(TermStatus s);

// A check's outcome: the shaders pass, the shaders fail, or the check could not run (not the
// student's fault). `verdict_name` is the word every report writes.
enum class Verdict { Pass, Fail, Error };
const char* verdict_name(Verdict v);

// A substitution rule that describes a failing term no catalogued mistake explains
// (check/internal/substitutions.h): "likely", with the share of the term's samples it fits.
struct Likely {
  std::string rule;      // the rule's id
  std::string sentence;  // in the student's terms, with the light kind when it is one light's
  double share = 0.0;    // of the term's decided samples, the share it fits (≥ kLikelyShare)
  int samples = 0;       // the term's decided samples
};

// What the diagnosis concluded for a failing term (filled by diagnose.cc).
struct Diagnosis {
  std::vector<std::string> mistakes;  // ids that explain the output (equivalents together)
  std::string explanation, hint;
  double residual = 0.0;                 // the best fit's worst error / bound (≤ 1 fits)
  std::string closest;                   // when unexplained: the closest entry
  std::map<std::string, double> fitted;  // e.g. "attenuation_exponent": 1.0
  std::optional<Likely> likely;          // when unexplained: the substitution rule that fits best
  bool explained() const { return !mistakes.empty(); }
};

struct TermResult {
  std::string id;  // "diffuse", "specular", ..., "position"
  // What the term checks, in the words of the spec it ran under (check::term_description).
  std::string what;
  TermStatus status = TermStatus::Skipped;
  std::vector<std::string> probes;  // probe ids that scored this term
  Fit fit;                          // against the hypothesis that decided the status
  int misplaced = 0;
  std::vector<std::string> notes;  // accepted variant matched, ...
  // Indices into CheckResult::lint.diagnostics of the findings that may explain this failing term
  // (a uniform it needs that the shaders never declare, a misspelt name, one that reads zero).
  std::vector<int> lint_refs;
  std::string skipped_reason;
  std::optional<Diagnosis> diagnosis;
  // A failing term's worst sample in the words of its probe's scene ("at 3.202 units from the
  // point light, straight above the surface"): sample_setting() of fit.worst; "" when none.
  std::string worst_setting;
};

// A vertex-shader output captured by transform feedback, and what it was found to hold.
struct VertexOutput {
  std::string name;
  std::string matches;  // e.g. "the world-space position (model * position)"; "" if nothing fits
  bool normal_matrix_missing = false;
};

struct Timings {
  double lint_ms = 0, context_ms = 0, build_ms = 0, draw_ms = 0, evaluate_ms = 0, total_ms = 0;
  double cost_ms = 0;  // the informative cost (SPIR-V counts, timed draws), within total_ms
};

// Who drew the probes (the GL driver's own words; gl::RendererInfo, copied).
struct Renderer {
  std::string backend;   // "egl", "egl-device", "osmesa" or "stub"
  std::string vendor;    // GL_VENDOR
  std::string renderer;  // GL_RENDERER
  std::string version;   // GL_VERSION
  std::string device;    // egl-device only: the DRM node, or "software"; empty otherwise
};

struct CheckResult {
  Verdict verdict = Verdict::Error;
  lint::LintResult lint;
  DiagnosticSink driver;  // the GL driver's own compile and link messages
  std::vector<TermResult> terms;
  std::vector<std::string> notes;
  std::vector<std::string> mistakes;  // every id the diagnosis named
  Renderer renderer;
  std::vector<VertexOutput> vertex_outputs;
  std::string scene;    // the spec's scene in force, if one was selected
  std::string quality;  // "quick" | "standard" | "thorough"
  std::string jit;      // the llvmpipe JIT setting in effect ("nopt", "default")
  std::string raster;   // llvmpipe's rasteriser threads: "inline" (LP_NUM_THREADS=0), "default"
  Timings timings;
  ShaderCost cost;    // informative only (cost.h): never scored, never in a golden
  std::string error;  // when the verdict is Error: what went wrong (not the student's fault)
  std::vector<PlotSeries> series;    // with keep_samples: every probe's samples, for plots
  std::vector<RenderImage> renders;  // with keep_samples: the lit sphere on a plane
};

// The term a named mistake is charged under (its catalogue entry's term, check/internal/mistakes.h); "" for
// an id the catalogue does not hold.
const std::string& home_term(const std::string& mistake_id);

}  // namespace fiatlux::check
