#include "gl/environment.h"

#include <string>

namespace fiatlux::gl {

std::vector<EnvironmentSetting> driver_environment(
    const DriverPolicy& policy, const std::function<const char*(const char*)>& lookup) {
  std::vector<EnvironmentSetting> out;
  if (policy.no_shader_cache) {
    bool chosen = false;
    for (const char* name : {"MESA_SHADER_CACHE_DISABLE", "MESA_SHADER_CACHE_DIR",
                             "MESA_GLSL_CACHE_DISABLE", "MESA_GLSL_CACHE_DIR"})  // old names
      chosen = chosen || lookup(name) != nullptr;
    if (!chosen) out.push_back({"MESA_SHADER_CACHE_DISABLE", "true"});
  }
  const char* keep = lookup("FIATLUX_JIT_OPT");
  if (policy.jit_nopt && !(keep && std::string(keep) == "1") && !lookup("GALLIVM_PERF"))
    out.push_back({"GALLIVM_PERF", "nopt"});
  if (policy.inline_raster && !lookup("LP_NUM_THREADS")) out.push_back({"LP_NUM_THREADS", "0"});
  return out;
}

}  // namespace fiatlux::gl
