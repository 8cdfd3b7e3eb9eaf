#include "grade/result.h"

#include "check/check.h"
#include "common/rule_ids.h"
#include "grade/grade.h"
#include "common/strings.h"
#include "grade/internal/json_get.h"
#include "grade/internal/outcome.h"
#include "report/check_report.h"
#include "report/formats.h"
#include "report/score.h"

namespace fiatlux::grade {
namespace {

// A pair that compiles but declares none of the spec's uniforms: lint rejects it, so run_check
// returns the unrendered terms without creating a GL context.
constexpr const char* kBlankVertex =
    "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
constexpr const char* kBlankFragment =
    "#version 330 core\nout vec4 fiatluxBlank;\nvoid main() { fiatluxBlank = vec4(0.0); }\n";

Severity severity_from(const std::string& s) {
  if (s == "error") return Severity::Error;
  if (s == "warning") return Severity::Warning;
  return Severity::Note;
}

// What a student can do about a submission that could not be graded.
const char* hint_for(const std::string& error) {
  auto has = [&](const char* s) { return error.find(s) != std::string::npos; };
  if (has("safety limit") || has("CPU-time"))
    return "hint: this is the grader's limit, not a judgement of the shaders: the course staff "
           "can regrade it (fiatlux grade --retry-errors)";
  if (has("memory cap"))
    return "hint: compiling or running the shaders took too much memory: look for a huge array "
           "or a macro that expands without end";
  if (has("crashed"))
    return "hint: the compiler crashed on these shaders (its bug, but your code triggers it): "
           "simplify the code you changed last";
  return nullptr;
}

}  // namespace

check::CheckResult unrendered_template(const spec::Spec& spec) {
  const SourceFile vs{spec.vertex_file, kBlankVertex}, fs{spec.fragment_file, kBlankFragment};
  auto lint = lint::run_lint(spec, vs, fs);
  check::CheckResult tmpl;
  if (lint.errors() > 0) {
    check::CheckOptions o;
    o.parallel = false;  // one thread: the lint fails first, so no GL context is made
    o.driver_second_opinion = false;
    o.lint = &lint;
    tmpl = check::run_check(spec, vs, fs, o);
  } else {  // not expected; every scored term, failed
    tmpl.terms = check::score_terms(spec, {}, {});
    for (auto& t : tmpl.terms) t.status = check::TermStatus::Fail;
  }
  check::CheckResult out;
  out.terms = std::move(tmpl.terms);
  return out;
}

check::CheckResult error_result(const check::CheckResult& tmpl, const std::string& error,
                                const DiagnosticSink& lint, bool ours) {
  check::CheckResult r;
  r.verdict = ours ? check::Verdict::Error : check::Verdict::Fail;
  r.error = error;
  r.lint.diagnostics = lint;
  r.terms = tmpl.terms;
  for (auto& t : r.terms) {
    if (t.status != check::TermStatus::Fail) continue;
    t.notes = {"not graded: " + error};
  }
  r.notes.push_back("not graded: " + error);
  if (const char* hint = hint_for(error)) r.notes.push_back(hint);
  return r;
}

std::string draw_limit_message(double limit_s) {
  return "your shader did not finish drawing within the " + seconds_text(limit_s) +
         " limit (the GL driver's compile and draws): is there a loop that never ends, one that "
         "runs millions of times per pixel, or a huge array?";
}

check::CheckResult draw_limit_result(const check::CheckResult& tmpl, double limit_s,
                                     const DiagnosticSink& lint) {
  const std::string why = draw_limit_message(limit_s);
  check::CheckResult r;
  r.verdict = check::Verdict::Fail;
  r.lint.diagnostics = lint;
  r.terms = tmpl.terms;
  for (auto& t : r.terms)
    if (t.status == check::TermStatus::Fail) t.notes = {why};
  r.notes.push_back(why);
  return r;
}

nlohmann::json make_report(const check::CheckResult& result,
                           const std::map<std::string, double>& points,
                           const spec::Scoring& scoring) {
  nlohmann::json j = report::check_json(result);
  const auto score = report::score_check(result, points, scoring);
  if (!result.error.empty()) {
    j["verdict"] = "error";
    j["error"] = result.error;
    // run_check's own "error" (no GL driver, a draw it could not make) is the grader's failure,
    // never a result: the parent leaves the submission pending (outcome.h's Decided::ours).
    if (result.verdict == check::Verdict::Error) j["grader_failure"] = true;
  }
  if (j.contains("cost") && j["cost"].is_object() && j["cost"].contains("fragment") &&
      j["cost"]["fragment"].is_object()) {
    auto& fragment = j["cost"]["fragment"];
    for (const char* key : {"wall_ms_per_mpixel", "query_ms_per_mpixel"}) {
      if (!fragment.contains(key)) continue;
      j["timings"][std::string("fragment_") + key] = fragment[key];
      fragment.erase(key);
    }
  }
  report::put_score_json(j, score);
  return j;
}

check::CheckResult without_measured_cost(const check::CheckResult& result) {
  check::CheckResult r = result;
  r.cost.wall_ms_per_mpixel = -1;
  r.cost.query_ms_per_mpixel = -1;
  if (r.cost.timed) {
    r.cost.timed = false;  // cost_text then shows the counts only
    r.cost.not_timed = "the measured time is in report.json's timings";
  }
  return r;
}

bool over_expansion_budget(const DiagnosticSink& lint) {
  for (const auto& d : lint.items())
    if (d.rule == rules::kCompileError.id &&
        d.message.find("over fiatlux's preprocessor budget") != std::string::npos)
      return true;
  return false;
}

DiagnosticSink diagnostics_from_json(const nlohmann::json& lint) {
  DiagnosticSink sink;
  if (!lint.is_object() || !lint.contains("diagnostics") || !lint["diagnostics"].is_array())
    return sink;
  for (const auto& d : lint["diagnostics"]) {
    if (!d.is_object()) continue;
    Diagnostic diag;
    diag.severity = severity_from(get_string(d, "severity", "error"));
    diag.rule = get_string(d, "rule");
    diag.where.file = get_string(d, "file");
    diag.where.line = get_int(d, "line");
    diag.where.column = get_int(d, "column");
    diag.message = get_string(d, "message");
    diag.hint = get_string(d, "hint");
    sink.report(std::move(diag));
  }
  return sink;
}

std::vector<std::string> format_names() {
  std::vector<std::string> names;
  for (const auto& f : report::report_formats())
    if (std::string(f.name) != "json") names.push_back(f.name);  // report.json: make_report
  return names;
}

std::string format_file(const std::string& format) {
  const auto* f = report::find_format(format);
  return f ? f->file : "report." + format;
}

bool formats_need_samples(const std::vector<std::string>& formats) {
  for (const auto& name : formats)
    if (const auto* f = report::find_format(name); f && f->needs_samples) return true;
  return false;
}

report::ReportContext report_context(const spec::Spec& spec, const SourceFile* vertex,
                                     const SourceFile* fragment, const std::string& version) {
  report::ReportContext c;
  c.spec_name = spec.name;
  c.vertex_path = spec.vertex_file;
  c.fragment_path = spec.fragment_file;
  c.vertex = vertex;
  c.fragment = fragment;
  c.points = spec.points;
  c.scoring = spec.scoring;
  c.version = version;
  return c;
}

std::vector<std::pair<std::string, std::string>> render_formats(
    const check::CheckResult& result, const std::vector<std::string>& formats,
    const report::ReportContext& context) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& name : formats) {
    const auto* f = report::find_format(name);
    if (!f) continue;  // prepare() refused it
    std::string text = f->write(result, context);
    // check_text prints the error of a grader's failure; a submission's failure leads with it.
    if (name == "text" && !result.error.empty() && result.verdict != check::Verdict::Error)
      text = "error: " + visible_text(result.error) + "\n" + text;
    out.emplace_back(f->file, std::move(text));
  }
  return out;
}

}  // namespace fiatlux::grade
