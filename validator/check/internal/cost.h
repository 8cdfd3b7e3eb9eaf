// What the student's shader costs, reported beside the verdict and never part of it: no score,
// no term and no golden file depends on these numbers (tests/golden/normalise.py zeroes the
// times). Measured by docs/BENCHMARKS.md "the shader's own cost".
#pragma once

#include <cstdint>
#include <string>

#include "check/result.h"
#include "common/source.h"
#include "harness/harness.h"
#include "probes/catalogue.h"

namespace fiatlux::check {

// Counts SPIR-V instructions for the pair (cost_spirv.cc); needs no GL.
void count_spirv(const SourceFile& vertex, const SourceFile& fragment, ShaderCost& cost);

// Times the fragment stage on a mesh probe the check has already drawn (cost.cc): the same
// pipeline state, so no new JIT compile and no new framebuffer.
constexpr int kCostSize = 256, kCostRepeats = 3;
void time_fragment(harness::Harness& harness, const harness::DriverProgram& program,
                   const probes::MeshProbe& probe, ShaderCost& cost, int repeats = kCostRepeats);

}  // namespace fiatlux::check
