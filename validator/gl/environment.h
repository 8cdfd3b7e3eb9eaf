// The environment Mesa and llvmpipe read when fiatlux makes its first context, as a pure function:
// the variables to set, each only where the user chose nothing. The library never sets them; a
// program's main() does, before any thread starts and before the first context (the CLI,
// cli/common.cc's set_driver_environment; the unit tests' mains; the benchmarks), because Mesa
// reads them when it creates its screen and setenv races with getenv.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace fiatlux::gl {

struct DriverPolicy {
  // Mesa keeps compiled shaders in ~/.cache/mesa_shader_cache by default. With a warm cache the
  // first draw of a program costs ~3 ms instead of ~200 ms of llvmpipe JIT, so results (timings)
  // and behaviour would depend on the home directory: whether it exists, is writable, and what
  // earlier runs left there. Unless the user chose a cache policy, run without one.
  bool no_shader_cache = true;
  // llvmpipe's JIT optimisation off (GALLIVM_PERF=nopt, docs/QUALITY.md) unless FIATLUX_JIT_OPT=1.
  bool jit_nopt = false;
  // Rasterise on the drawing thread (LP_NUM_THREADS=0): small draws cost less without Mesa's
  // rasteriser threads (docs/BENCHMARKS.md).
  bool inline_raster = false;
};

struct EnvironmentSetting {
  std::string name, value;
};

// What to set, in order, given what the environment holds (`lookup`: getenv or a test's map).
std::vector<EnvironmentSetting> driver_environment(
    const DriverPolicy& policy, const std::function<const char*(const char*)>& lookup);

}  // namespace fiatlux::gl
