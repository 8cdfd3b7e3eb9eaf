#include "report/internal/cost_report.h"

#include <cstdio>

namespace fiatlux::report {
namespace {

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string cost_text(const check::ShaderCost& c) {
  std::string parts;
  if (c.timed)
    parts += "fragment " + fixed(c.wall_ms_per_mpixel, 1) + " ms per million shaded pixels (" +
             std::to_string(c.pixels) + " pixels of a " + std::to_string(c.width) + "x" +
             std::to_string(c.height) + " render, median of " + std::to_string(c.repeats) +
             " draws)";
  if (c.vertex_spirv >= 0)
    parts += (parts.empty() ? "" : "; ") + std::string("SPIR-V instructions: vertex ") +
             std::to_string(c.vertex_spirv) + ", fragment " + std::to_string(c.fragment_spirv);
  if (parts.empty()) return "";
  return "cost (informative, not scored): " + parts + "\n";
}

nlohmann::json cost_json(const check::ShaderCost& c) {
  if (!c.timed && c.vertex_spirv < 0 && c.spirv_error.empty()) return nullptr;
  nlohmann::json j = {{"informative", true}, {"scored", false}};
  if (c.timed) {
    j["fragment"] = {
        {"wall_ms_per_mpixel", c.wall_ms_per_mpixel},
        {"query_ms_per_mpixel", c.query_ms_per_mpixel >= 0 ? nlohmann::json(c.query_ms_per_mpixel)
                                                           : nlohmann::json(nullptr)},
        {"pixels", c.pixels},
        {"width", c.width},
        {"height", c.height},
        {"repeats", c.repeats}};
  } else {
    j["fragment"] = nullptr;
    j["not_timed"] = c.not_timed;
  }
  if (c.vertex_spirv >= 0)
    j["spirv_instructions"] = {{"vertex", c.vertex_spirv}, {"fragment", c.fragment_spirv}};
  else j["spirv_error"] = c.spirv_error;
  return j;
}

}  // namespace fiatlux::report
