// A submission's result in every form: the CheckResult (from the child's run_check, or built by the
// parent when the child timed out or crashed), report.json's object, and the requested formats.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "check/result.h"
#include "report/context.h"
#include "spec/spec.h"

namespace fiatlux::grade {

// The terms a pair that never renders carries, exactly as run_check fills them (every term the
// spec's lights call for, failed): taken from run_check on a blank pair, which stops at lint. It
// fixes the full total an error result scores 0 of.
check::CheckResult unrendered_template(const spec::Spec& spec);

// A submission that could not be graded: `error` says why. The template's terms are failed with
// "not graded: <error>" as their note, and what lint found before the failure is kept.
// When the cause is the submission (it timed out, crashed the compiler, blew the memory cap, is
// missing or unreadable: `ours` false) the verdict is "fail", so that the report writers tell the
// student about their code; when it is the grader's (`ours`), "error" ("tell the course staff").
// `error` is set either way.
check::CheckResult error_result(const check::CheckResult& tmpl, const std::string& error,
                                const DiagnosticSink& lint, bool ours = false);

// A submission whose shader did not finish drawing within `limit_s` seconds of draw time: the
// student's fail, scored 0, every term failed with the reason (and what lint found kept). Not an
// error: the grader did its work, the shader did not end.
check::CheckResult draw_limit_result(const check::CheckResult& tmpl, double limit_s,
                                     const DiagnosticSink& lint);
std::string draw_limit_message(double limit_s);

// report.json: the check JSON plus "score", "max_score", "scoring" and "score_items"
// (report::score_check with the spec's "points" and "scoring"). The measured cost (cost.fragment's wall_ms_per_mpixel and
// query_ms_per_mpixel) moves into "timings" (fragment_wall_ms_per_mpixel, ...), the one object
// that differs between two gradings of the same submission. A result with `error` set has verdict "error" here, whoever's fault:
// the summary and the TA see every submission that was not graded as such.
nlohmann::json make_report(const check::CheckResult& result,
                           const std::map<std::string, double>& points,
                           const spec::Scoring& scoring = {});

// The result without what was measured rather than computed (the fragment's time per million
// pixels): what the graded files show, so that two gradings of a submission write the same bytes.
check::CheckResult without_measured_cost(const check::CheckResult& result);

// Whether lint refused a shader for its macro expansion (frontend/compile.cc's budget): then the
// GL driver must not be asked for its opinion either, its preprocessor has no such budget.
bool over_expansion_budget(const DiagnosticSink& lint);

// The lint JSON (report::lint_json) read back into diagnostics.
DiagnosticSink diagnostics_from_json(const nlohmann::json& lint);

// The file a format is written to in the submission's folder: text → report.txt, gradescope →
// gradescope.json, prairielearn → prairielearn.json, junit → junit.xml, html → report.html.
std::string format_file(const std::string& format);

// Whether run_check must keep its samples (the HTML and PrairieLearn formats draw them).
bool formats_need_samples(const std::vector<std::string>& formats);

// The context the report writers read: the spec's name and points, the shader names relative to
// the submission, the sources when there are any (the parent's error results have none).
report::ReportContext report_context(const spec::Spec& spec, const SourceFile* vertex,
                                     const SourceFile* fragment, const std::string& version);

// Each requested format's file name and content (report/*.h's writers).
std::vector<std::pair<std::string, std::string>> render_formats(
    const check::CheckResult& result, const std::vector<std::string>& formats,
    const report::ReportContext& context);

}  // namespace fiatlux::grade
