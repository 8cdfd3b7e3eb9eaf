// The check's result for people (concise text ending in "Summary: N terms pass, M fail") and for
// machines (the JSON of --json). Floats are printed so that they read back to the same double.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "check/check.h"
#include "report/lint_report.h"

namespace fiatlux::report {

std::string check_text(const check::CheckResult& result, const TextStyle& style);
nlohmann::json check_json(const check::CheckResult& result);
std::string vec_str(const glm::dvec3& v);  // "(0.25, 0.5, 1)", round-trip digits

}  // namespace fiatlux::report
