// What the student's shader costs, reported beside the verdict and never part of it: no score,
// no term and no golden file depends on these numbers (tests/golden/normalise.py zeroes the
// times). Measured by docs/BENCHMARKS.md "the shader's own cost".
#pragma once

#include <cstdint>
#include <string>

#include "common/source.h"
#include "harness/harness.h"
#include "probes/catalogue.h"

namespace fiatlux::check {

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

// Counts SPIR-V instructions for the pair (cost_spirv.cc); needs no GL.
void count_spirv(const SourceFile& vertex, const SourceFile& fragment, ShaderCost& cost);

// Times the fragment stage on a mesh probe the check has already drawn (cost.cc): the same
// pipeline state, so no new JIT compile and no new framebuffer.
constexpr int kCostSize = 256, kCostRepeats = 3;
void time_fragment(harness::Harness& harness, const harness::DriverProgram& program,
                   const probes::MeshProbe& probe, ShaderCost& cost, int repeats = kCostRepeats);

}  // namespace fiatlux::check
