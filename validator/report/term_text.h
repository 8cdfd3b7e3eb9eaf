// The words every report format shares: a term's title and what it checks, its one-line summary,
// its details (notes, the worst sample, the named mistake and its fix) as Markdown or plain text,
// and the submission-level verdict. One place, so that Gradescope, PrairieLearn, JUnit and the HTML
// page say the same thing.
#pragma once

#include <string>
#include <vector>

#include "check/result.h"
#include "report/score.h"

namespace fiatlux::report {

std::string term_title(const std::string& id);  // "Diffuse", "Spot cone", ...
// What a term checks is TermResult::what: one sentence in the words of the spec the check ran
// under (check/wording.h), the same in every format.

// "0 of 1024 samples failed; max error 1.35e-07", "21382 samples, 0 off their pixel",
// "skipped: the spec has no point light", or why nothing was rendered.
std::string term_summary(const check::TermResult& t, bool with_max_error = true);

// The mistake and its hint first (failing terms), then the summary, the worst sample and the
// notes, as Markdown or plain text: a few lines.
std::string term_markdown(const check::TermResult& t);
std::string term_plain(const check::TermResult& t);

// The mistake a failing term's diagnosis named ("diffuse_unclamped"), "unexplained", or "".
std::string term_mistake(const check::TermResult& t);

// "7 of 9 terms pass: 12 of 14 points", "the shaders do not compile: 0 of 14 points", ...
std::string verdict_line(const check::CheckResult& r, const Score& s);

// The compiler's and the driver's own error messages (compile-error, link-error,
// driver-compile-error, driver-link-error): non-empty exactly when the pair does not build.
std::vector<Diagnostic> compile_errors(const check::CheckResult& r);

// Every lint and driver diagnostic as compiler-style text (no colour), "" when there is none.
std::string findings_text(const check::CheckResult& r);

std::string points_str(double p);            // "2", "1.5", "0.333"
std::string short_vec(const glm::dvec3& v);  // "(0.25, 0.5, 1)" at %.4g
// A failing term's worst sample on one line: "probe attenuation.c_0.25, at 3.202 units from the
// point light, straight above the surface: expected (0.05919, 0.06384, 0.03712), got (0.2655,
// 0.268, 0.1706), 1.142e+05 times the tolerance"; `setting` is TermResult::worst_setting (when
// empty, the sample's position and normal stand in).
std::string worst_words(const check::SampleEval& w, const std::string& setting = "");

}  // namespace fiatlux::report
