#include "report/check_report.h"

#include <cmath>
#include <cstdio>

#include "common/strings.h"
#include "report/internal/cost_report.h"
#include "report/score.h"
#include "report/term_text.h"

namespace fiatlux::report {
namespace {

nlohmann::json num(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");  // JSON has no NaN or Inf
}

nlohmann::json vec_json(const glm::dvec3& v) { return {num(v.x), num(v.y), num(v.z)}; }

}  // namespace

std::string vec_str(const glm::dvec3& v) {
  return "(" + format_double(v.x) + ", " + format_double(v.y) + ", " + format_double(v.z) + ")";
}

namespace {

// One term's object in report.json's "terms".
nlohmann::json term_json(const check::TermResult& t) {
  nlohmann::json j = {{"id", t.id},
                      {"status", check::term_status_name(t.status)},
                      {"samples", t.fit.samples},
                      {"decidable", t.fit.decidable},
                      {"failed", t.fit.failed},
                      {"undecidable", t.fit.undecidable},
                      {"misplaced", t.misplaced},
                      {"nan", t.fit.nan},
                      {"inf", t.fit.inf},
                      {"max_abs_error", num(t.fit.max_abs_error)},
                      {"max_rel_error", num(t.fit.max_rel_error)},
                      {"probes", t.probes},
                      {"notes", t.notes}};
  if (!t.lint_refs.empty()) j["lint_refs"] = t.lint_refs;
  if (!t.skipped_reason.empty()) j["skipped_reason"] = t.skipped_reason;
  if (t.fit.worst) {
    const auto& w = *t.fit.worst;
    j["worst"] = {{"probe", w.probe},
                  {"pixel", w.pixel},
                  {"position", vec_json(w.p)},
                  {"normal", vec_json(w.n)},
                  {"expected", vec_json(w.expected)},
                  {"got", vec_json(w.got)},
                  {"bound", vec_json(w.bound)},
                  {"error_over_bound", num(w.ratio)}};
    if (!t.worst_setting.empty()) j["worst"]["setting"] = t.worst_setting;
  } else {
    j["worst"] = nullptr;
  }
  if (t.diagnosis) {
    const auto& d = *t.diagnosis;
    nlohmann::json fitted = nlohmann::json::object();
    for (const auto& [k, v] : d.fitted) fitted[k] = num(v);
    j["diagnosis"] = {{"mistake", d.explained() ? d.mistakes.front() : "unexplained"},
                      {"mistakes", d.mistakes},
                      {"residual", num(d.residual)},
                      {"explanation", d.explanation},
                      {"hint", d.hint},
                      {"fitted", fitted}};
    if (!d.closest.empty()) j["diagnosis"]["closest"] = d.closest;
    if (d.likely)
      j["diagnosis"]["likely"] = {
          {"rule", d.likely->rule}, {"share", d.likely->share}, {"samples", d.likely->samples}};
  }
  return j;
}

}  // namespace

nlohmann::json check_json(const check::CheckResult& r) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& t : r.terms) terms.push_back(term_json(t));
  nlohmann::json out = {{"verdict", check::verdict_name(r.verdict)},
                        {"lint", lint_json(r.lint.diagnostics)},
                        {"driver", lint_json(r.driver)},
                        {"terms", terms},
                        {"mistakes", r.mistakes},
                        {"notes", r.notes},
                        {"quality", r.quality},
                        {"scene", r.scene},
                        {"vertex_outputs",
                         [&] {
                           nlohmann::json v = nlohmann::json::array();
                           for (const auto& o : r.vertex_outputs)
                             v.push_back({{"name", o.name}, {"holds", o.matches}});
                           return v;
                         }()},
                        {"jit", r.jit},
                        {"raster", r.raster},
                        {"renderer",
                         {{"backend", r.renderer.backend},
                          {"vendor", r.renderer.vendor},
                          {"renderer", r.renderer.renderer},
                          {"version", r.renderer.version}}},
                        {"timings",
                         {{"lint_ms", r.timings.lint_ms},
                          {"context_ms", r.timings.context_ms},
                          {"build_ms", r.timings.build_ms},
                          {"draw_ms", r.timings.draw_ms},
                          {"evaluate_ms", r.timings.evaluate_ms},
                          {"cost_ms", r.timings.cost_ms},
                          {"total_ms", r.timings.total_ms}}}};
  if (!r.error.empty()) out["error"] = r.error;
  if (auto c = cost_json(r.cost); !c.is_null()) out["cost"] = std::move(c);
  return out;
}

namespace {

// One term's lines: the status line, then for a failing term the mistake and its hint first, the
// worst sample in short vectors, the notes, and how its points were decided (at most about six).
std::string term_text(const check::TermResult& t, const TextStyle& style, const ScoreItem* item) {
  char name[24];
  std::snprintf(name, sizeof name, "%-17s", t.id.c_str());
  if (t.status == check::TermStatus::Skipped)
    return "  skip  " + std::string(name) + t.skipped_reason + "\n";
  const bool ok = t.status == check::TermStatus::Pass;
  const char* colour = style.color ? (ok ? "\033[1;32m" : "\033[1;31m") : "";
  const char* reset = style.color ? "\033[0m" : "";
  std::string s = std::string("  ") + colour + (ok ? "pass" : "FAIL") + reset + "  " + name;
  if (t.fit.samples == 0 && !t.notes.empty()) {  // never rendered: the summary says 0 points
    return s + visible_text(t.notes.front()) + "\n";
  } else {
    s += visible_text(term_summary(t)) + "\n";
    if (!ok && t.diagnosis) {
      const auto& d = *t.diagnosis;
      s += "        " +
           (d.explained() ? "mistake " + d.mistakes.front() : std::string("unexplained")) + ": " +
           visible_text(d.explanation) + "\n";
      if (!d.hint.empty()) s += "        hint: " + visible_text(d.hint) + "\n";
    }
    if (!ok && t.fit.worst && t.id != "position")
      s += "        worst: " + visible_text(worst_words(*t.fit.worst, t.worst_setting)) + "\n";
    for (const auto& n : t.notes) s += "        note: " + visible_text(n) + "\n";
  }
  if (item && !ok) s += "        points: " + visible_text(score_note(*item)) + "\n";
  return s;
}

std::string text_with(const check::CheckResult& r, const TextStyle& style, const Score* score) {
  std::string s;
  if (!r.lint.diagnostics.items().empty()) s += lint_text(r.lint.diagnostics, style);
  for (const auto& d : r.driver.items()) s += diagnostic_line(d, style);
  if (!r.scene.empty()) s += "scene: " + r.scene + "\n";
  if (!r.renderer.renderer.empty())
    s += "renderer: " + r.renderer.renderer + " (" + r.renderer.backend + ", " +
         r.renderer.version + "); quality " + r.quality + ", JIT " + r.jit +
         (r.raster.empty() ? "" : ", rasteriser " + r.raster) + "\n";
  int pass = 0, fail = 0;
  for (const auto& t : r.terms) {
    const ScoreItem* item = nullptr;
    if (score)
      for (const auto& i : score->items)
        if (i.id == t.id) item = &i;
    if (t.status != check::TermStatus::Skipped)
      (t.status == check::TermStatus::Pass ? pass : fail)++;
    s += term_text(t, style, item);
  }
  for (const auto& n : r.notes) s += "note: " + visible_text(n) + "\n";
  s += cost_text(r.cost);
  if (r.verdict == check::Verdict::Error) s += "error: " + visible_text(r.error) + "\n";
  s += "Summary: " + std::to_string(pass) + " terms pass, " + std::to_string(fail) + " fail";
  if (score)
    s += "; " + points_str(score->points) + " of " + points_str(score->max_points) +
         " points, scored " + scoring_words(score->rules);
  return s + "\n";
}

}  // namespace

std::string check_text(const check::CheckResult& r, const TextStyle& style) {
  return text_with(r, style, nullptr);
}

std::string check_text(const check::CheckResult& r, const TextStyle& style,
                       const ReportContext& context) {
  const Score score = score_check(r, context);
  return text_with(r, style, &score);
}

nlohmann::json check_json(const check::CheckResult& r, const ReportContext& context) {
  nlohmann::json j = check_json(r);
  put_score_json(j, score_check(r, context));
  return j;
}

}  // namespace fiatlux::report
