// The unit tests that make GL contexts run in the driver environment `fiatlux check` sets at
// standard quality (gl/environment.h, check::driver_policy): no shader cache, llvmpipe's JIT
// optimisation off (which halves the compile cost), rasterising on the drawing thread. Set before
// main, while one thread runs; what the user set is kept.
#include <cstdlib>

#include "gl/environment.h"

namespace {

const bool kSet = [] {
  fiatlux::gl::DriverPolicy policy;
  policy.jit_nopt = true;
  policy.inline_raster = true;
  for (const auto& v : fiatlux::gl::driver_environment(policy, std::getenv))
    ::setenv(v.name.c_str(), v.value.c_str(), /*overwrite=*/0);
  return true;
}();

}  // namespace
