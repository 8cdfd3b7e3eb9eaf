// The HTML report (`fiatlux check --html FILE`): one self-contained page (no script, no network,
// no other file) for a student: the verdict and score, a table of terms with status, error and the
// named mistake, renders of a lit sphere on a plane (the reference, the student's, the difference as
// displayed with the pixels outside tolerance outlined, an error / tolerance heatmap, each scale
// with its legend) as embedded PNG, a plot per probe of measured against reference (inline
// SVG, failing samples red), and the lint findings with their source lines.
#pragma once

#include <string>

#include "check/result.h"
#include "report/context.h"

namespace fiatlux::report {

// Needs a result run with CheckOptions::keep_samples for the renders and plots (without, the page
// says so and shows the rest).
std::string html_report(const check::CheckResult& result, const ReportContext& context);

// Parts, for the page and for tests.
const char* html_css();
std::string html_lint_section(const check::CheckResult& result, const ReportContext& context);
std::string html_plots_section(const check::CheckResult& result);
std::string html_renders_section(const check::CheckResult& result);
std::string heat_legend_svg();
std::string difference_legend_svg();

}  // namespace fiatlux::report
