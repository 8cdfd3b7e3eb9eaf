// Gradescope's autograder results.json (gradescope-autograders.readthedocs.io, "Autograder
// Specifications"): the submission's score, execution_time, output (Markdown), and one test per
// scored term plus one for lint, each with score, max_score, status, output, visibility and tags.
// Points come from report/score.h (the spec's "points" override the defaults); a pair that does
// not compile scores 0 of the full total and shows the compiler's messages.
#pragma once

#include <nlohmann/json.hpp>

#include "check/result.h"
#include "report/context.h"

namespace fiatlux::report {

nlohmann::json gradescope_json(const check::CheckResult& result, const ReportContext& context);

}  // namespace fiatlux::report
