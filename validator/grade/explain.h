// `fiatlux explain OUT/NAME/report.json [TERM]`: how each of one student's points was decided,
// read from the record alone (report.json): for every scored term its probes, the samples that
// failed, the worst one, the mistake and its evidence (the explanation, the fit to within the
// tolerance, the fitted quantities), and the scoring rule that decided its points. The dashboard
// (grade/internal/dashboard.h) links each student's page of the same text (NAME/explain.html).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "common/expected.h"

namespace fiatlux::grade {

// The explanation of `report` (a report.json object), of one term when `term` is not empty: an
// Error of kind Usage naming the scored terms when it is not one of them.
Expected<std::string> explain_text(const nlohmann::json& report, const std::string& term = "");

// The same text as a self-contained HTML page (no script, no network), titled with `name`.
std::string explain_html(const std::string& name, const nlohmann::json& report);

}  // namespace fiatlux::grade
