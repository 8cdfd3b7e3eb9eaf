// Steps of run_check (check.cc) that live in files of their own.
#pragma once

#include <string>
#include <vector>

#include "check/check.h"
#include "harness/harness.h"

namespace fiatlux::check {

// What a check will draw and how it judges, fixed before anything runs (check.cc's plan step).
struct Plan {
  probes::CatalogueOptions copt;
  std::vector<probes::Probe> catalogue;   // the point probes
  std::vector<probes::MeshProbe> meshes;  // none at quick
  // Everything drawn with the capture pass: the mesh probes, then (keep_samples) the reports'
  // render scene, last.
  std::vector<probes::MeshProbe> captured;
  EvalSettings settings;
};

// precision.cc: for a GLSL ES fragment shader at mediump, a note per term saying whether the model
// computed at 16 bits (model/half.h) stays within the tolerance on the term's point probes. A term
// the spec's "highp_terms" lists fails where the 16-bit model misses its tolerance (mistake
// `mediump_precision`); where it stays within, the note says the requirement is only a warning.
void note_half_precision(const spec::Spec& spec, const SourceFile& fragment, const Plan& plan,
                         std::vector<TermResult>& terms);

// source_variants.cc: notes on the passing terms for the accepted variants the output cannot tell
// from the model (r built by hand, the cone test on cosines), read from the source.
void note_source_variants(const SourceFile& vertex, const SourceFile& fragment,
                          std::vector<TermResult>& terms);

// driver_version.cc: when the driver refused only the shaders' #version (4.60 on llvmpipe's
// 4.50), rebuilds `program` at the driver's highest version if glslang accepts the pair there (a
// note says so); otherwise sets verdict error and returns false. True when nothing was to do.
bool build_at_driver_version(harness::Harness& harness, const SourceFile& vertex,
                             const SourceFile& fragment, const std::vector<std::string>& outputs,
                             harness::DriverProgram& program, CheckResult& out);

}  // namespace fiatlux::check
