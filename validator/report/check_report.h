// The check's result for people (concise text ending in "Summary: N terms pass, M fail") and for
// machines (the JSON of --json). Floats are printed so that they read back to the same double.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "check/result.h"
#include "report/context.h"
#include "report/lint_report.h"

namespace fiatlux::report {

std::string check_text(const check::CheckResult& result, const TextStyle& style);
nlohmann::json check_json(const check::CheckResult& result);
// The same with the score (report/score.h) under the context's "points" and "scoring": the text
// says how each scored term's points were decided and ends "...; P of Q points"; the JSON adds
// "score", "max_score", "scoring" and "score_items" (report.json's fields).
std::string check_text(const check::CheckResult& result, const TextStyle& style,
                       const ReportContext& context);
nlohmann::json check_json(const check::CheckResult& result, const ReportContext& context);
std::string vec_str(const glm::dvec3& v);  // "(0.25, 0.5, 1)", round-trip digits

}  // namespace fiatlux::report
