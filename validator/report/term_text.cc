#include "report/term_text.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "common/rule_ids.h"
#include "report/lint_report.h"
#include "common/strings.h"

namespace fiatlux::report {
namespace {

const std::map<std::string, const char*>& titles() {
  static const std::map<std::string, const char*> w = {
      {"ambient", "Ambient"},
      {"diffuse", "Diffuse"},
      {"specular", "Specular"},
      {"attenuation", "Attenuation"},
      {"spot", "Spot cone"},
      {"on_flags", "Light on flags"},
      {"normal_transform", "Normal transform"},
      {"sum", "Sum of the lights"},
      {"interpolation", "Per-pixel lighting"},
      {"elements", "Arrays of lights"},
      {"position", "Vertex position"},
  };
  return w;
}

std::string count_str(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

bool never_rendered(const check::TermResult& t) { return t.fit.samples == 0 && !t.notes.empty(); }

// The parts of a term's details, for either markup.
struct Details {
  std::string summary;
  std::vector<std::string> notes;
  std::string worst;  // one line, in words and short vectors
  std::string mistake, explanation, hint;
};

Details details(const check::TermResult& t) {
  Details d;
  d.summary = term_summary(t);
  const bool rendered = !never_rendered(t);
  if (rendered) d.notes = t.notes;
  if (t.status == check::TermStatus::Fail && t.fit.worst && t.id != "position")
    d.worst = worst_words(*t.fit.worst, t.worst_setting);
  if (t.diagnosis) {
    d.mistake = t.diagnosis->explained() ? t.diagnosis->mistakes.front() : "unexplained";
    d.explanation = t.diagnosis->explanation;
    d.hint = t.diagnosis->hint;
  }
  return d;
}

}  // namespace

std::string term_title(const std::string& id) {
  auto it = titles().find(id);
  return it == titles().end() ? id : it->second;
}

std::string worst_words(const check::SampleEval& w, const std::string& setting) {
  const std::string where =
      setting.empty() ? "at " + short_vec(w.p) + " facing " + short_vec(w.n) : setting;
  return "probe " + w.probe + ", " + where + ": expected " + short_vec(w.expected) + ", got " +
         short_vec(w.got) + ", " + short_num(w.ratio) + " times the tolerance";
}

std::string short_vec(const glm::dvec3& v) {
  return "(" + short_num(v.x) + ", " + short_num(v.y) + ", " + short_num(v.z) + ")";
}

std::string points_str(double p) { return short_num(p, 3); }

std::string term_summary(const check::TermResult& t, bool with_max_error) {
  if (t.status == check::TermStatus::Skipped) return "skipped: " + t.skipped_reason;
  if (never_rendered(t)) return t.notes.front();
  if (t.id == "position")
    return count_str(t.fit.samples, "sample", "samples") + ", " + std::to_string(t.misplaced) +
           " off their pixel";
  std::string s = std::to_string(t.fit.failed) + " of " +
                  count_str(t.fit.decidable, "sample", "samples") + " failed";
  if (t.fit.undecidable) s += ", " + std::to_string(t.fit.undecidable) + " undecidable";
  if (t.fit.nan) s += ", " + std::to_string(t.fit.nan) + " NaN";
  if (t.fit.inf) s += ", " + std::to_string(t.fit.inf) + " Inf";
  if (!with_max_error) return s;
  return s + "; max error " + short_num(t.fit.max_abs_error, 3);
}

std::string term_mistake(const check::TermResult& t) {
  if (!t.diagnosis) return "";
  return t.diagnosis->explained() ? t.diagnosis->mistakes.front() : "unexplained";
}

std::string term_markdown(const check::TermResult& t) {
  const Details d = details(t);
  std::string s;
  if (!d.mistake.empty()) {
    s += "**" +
         (d.mistake == "unexplained" ? std::string("No known mistake fits")
                                     : "Mistake `" + d.mistake + "`") +
         "**: " + d.explanation + "\n\n";
    if (!d.hint.empty()) s += "**Hint:** " + d.hint + "\n\n";
  }
  s += d.summary + "\n";
  if (!d.worst.empty()) s += "\nWorst sample: " + d.worst + "\n";
  for (const auto& n : d.notes) s += "\n- " + n;
  if (!d.notes.empty()) s += "\n";
  return s;
}

std::string term_plain(const check::TermResult& t) {
  const Details d = details(t);
  std::string s;
  if (!d.mistake.empty()) {
    s += (d.mistake == "unexplained" ? std::string("no known mistake fits")
                                     : "mistake " + d.mistake) +
         ": " + d.explanation + "\n";
    if (!d.hint.empty()) s += "hint: " + d.hint + "\n";
  }
  s += d.summary + "\n";
  if (!d.worst.empty()) s += "worst sample: " + d.worst + "\n";
  for (const auto& n : d.notes) s += "note: " + n + "\n";
  return s;
}

std::vector<Diagnostic> compile_errors(const check::CheckResult& r) {
  std::vector<Diagnostic> out;
  for (const auto* sink : {&r.lint.diagnostics, &r.driver})
    for (const auto& d : sink->items())
      if (d.severity == Severity::Error &&
          (d.rule == rules::kCompileError.id || d.rule == rules::kLinkError.id ||
           d.rule == rules::kDriverCompileError.id || d.rule == rules::kDriverLinkError.id))
        out.push_back(d);
  return out;
}

std::string findings_text(const check::CheckResult& r) {
  std::string s;
  for (const auto* sink : {&r.lint.diagnostics, &r.driver})
    for (const auto& d : sink->items()) s += diagnostic_line(d, {});
  return s;
}

std::string verdict_line(const check::CheckResult& r, const Score& s) {
  const std::string pts = points_str(s.points) + " of " + points_str(s.max_points) + " points";
  if (r.verdict == check::Verdict::Error) return "the check could not run: " + r.error;
  if (!compile_errors(r).empty()) return "the shaders do not compile: " + pts;
  if (r.lint.stopping() > 0)
    return "the harness cannot feed the shaders, nothing was rendered: " + pts;
  int pass = 0, scored = 0;
  for (const auto& t : r.terms) {
    if (t.status == check::TermStatus::Skipped) continue;
    ++scored;
    if (t.status == check::TermStatus::Pass) ++pass;
  }
  return std::to_string(pass) + " of " + count_str(scored, "term", "terms") + " pass: " + pts;
}

}  // namespace fiatlux::report
