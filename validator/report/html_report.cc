// The page: header with the verdict, the terms table, then the renders, plots and lint sections
// (html_sections.cc).
#include "report/html_report.h"

#include <cstdio>

#include "report/plots.h"
#include "report/score.h"
#include "report/term_text.h"
#include "report/xml.h"
#include "common/strings.h"

namespace fiatlux::report {
namespace {

std::string esc(const std::string& s) { return xml_escape(s); }

// How each term's points were decided (score_note), under its points, and the rules in the header.
const char* kScoreCss =
    "table.terms .charge{color:var(--muted);font-size:12px;white-space:normal;min-width:12em;"
    "max-width:18em}.hero .rules{color:var(--muted);font-size:13px;margin:0}";

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The verdict as the page's badge and title say it.
const char* verdict_badge(check::Verdict v) {
  switch (v) {
    case check::Verdict::Pass: return "PASS";
    case check::Verdict::Fail: return "FAIL";
    case check::Verdict::Error: return "ERROR";
  }
  return "ERROR";
}

std::string header(const check::CheckResult& r, const ReportContext& c, const Score& s) {
  const std::string verdict = verdict_badge(r.verdict);
  int pass = 0, scored = 0;
  for (const auto& t : r.terms) {
    if (t.status == check::TermStatus::Skipped) continue;
    ++scored;
    if (t.status == check::TermStatus::Pass) ++pass;
  }
  std::string headline;
  if (r.verdict == check::Verdict::Error) headline = "The check could not run";
  else if (!compile_errors(r).empty()) headline = "The shaders do not compile";
  else if (r.lint.stopping() > 0)
    headline = "The harness cannot feed the shaders: nothing was rendered";
  else if (pass == scored) headline = "Every term matches the light model";
  else headline = std::to_string(pass) + " of " + std::to_string(scored) + " terms pass";
  char pct[16];
  std::snprintf(pct, sizeof pct, "%.0f", s.fraction() * 100.0);
  std::string h = "<header class=\"hero " + std::string(check::verdict_name(r.verdict)) +
                  "\"><div class=\"badge\">" + verdict + "</div><div><h1>" + esc(headline) +
                  "</h1>";
  h += "<p class=\"score\">" + points_str(s.points) + " of " + points_str(s.max_points) +
       " points</p><p class=\"rules\">scored " + esc(scoring_words(s.rules)) +
       "</p><div class=\"meter\" role=\"img\" aria-label=\"" + pct +
       " percent\"><span style=\"width:" + pct + "%\"></span></div>";
  h += "<p class=\"files\"><code>" + esc(base_name(c.vertex_path)) + "</code> + <code>" +
       esc(base_name(c.fragment_path)) + "</code> against <b>" + esc(c.spec_name) + "</b></p>";
  if (!r.mistakes.empty()) {
    h += "<p class=\"mistakes\">Mistakes found: ";
    for (const auto& m : r.mistakes) h += "<span class=\"chip\">" + esc(m) + "</span>";
    h += "</p>";
  }
  if (r.verdict == check::Verdict::Error)
    h += "<p>" + esc(r.error) + " (not a problem with the shaders)</p>";
  return h + "</div></header>\n";
}

std::string terms_table(const check::CheckResult& r, const Score& s) {
  if (r.terms.empty()) return "";
  std::string t =
      "<section id=\"terms\"><h2>Terms</h2><table class=\"terms\"><thead><tr>"
      "<th>Term</th><th>Status</th><th>Points</th><th>Samples</th><th>Max error</th>"
      "<th>Mistake</th></tr></thead><tbody>\n";
  for (const auto& term : r.terms) {
    const std::string status = check::term_status_name(term.status);
    std::string points = "&mdash;";
    for (const auto& item : s.items)
      if (item.id == term.id) {
        points = points_str(item.points) + " / " + points_str(item.max_points);
        if (!item.passed)
          points += "<div class=\"charge " + std::string(charge_name(item.charge)) + "\">" +
                    esc(score_note(item)) + "</div>";
      }
    bool has_plot = false;
    for (const auto& series : r.series) has_plot |= series.term == term.id;
    const std::string title =
        has_plot ? "<a href=\"#term-" + term.id + "\">" + esc(term_title(term.id)) + "</a>"
                 : esc(term_title(term.id));
    t += "<tr class=\"term " + status + "\" data-term=\"" + esc(term.id) + "\"><td>" + title +
         "<div class=\"what\">" + esc(term.what) + "</div></td>";
    t += "<td><span class=\"status " + status + "\">" + status + "</span></td>";
    t += "<td class=\"num\">" + points + "</td>";
    t += "<td>" + esc(term_summary(term, false)) + "</td>";
    const std::string err = short_num(term.fit.max_abs_error, 3);
    const bool measured = term.status != check::TermStatus::Skipped && term.fit.decidable > 0 &&
                          term.id != "position";
    t += "<td class=\"num\">" + (measured ? err : "&mdash;") + "</td><td>";
    const std::string mistake = term_mistake(term);
    if (!mistake.empty()) {
      t += "<code>" + esc(mistake) + "</code><div class=\"explain\">" +
           esc(term.diagnosis->explanation) + "</div>";
    }
    t += "</td></tr>\n";
  }
  return t + "</tbody></table></section>\n";
}

}  // namespace

std::string html_report(const check::CheckResult& r, const ReportContext& c) {
  const Score s = score_check(r, c);
  std::string title = "fiatlux: " + std::string(verdict_badge(r.verdict)) + " - " +
                      base_name(c.vertex_path) + " + " + base_name(c.fragment_path);
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>" +
      esc(title) + "</title>\n<style>" + html_css() + plot_css() + kScoreCss +
      "</style>\n"
      "</head>\n<body>\n<main id=\"report\" data-verdict=\"" +
      check::verdict_name(r.verdict) + "\">\n";
  page += header(r, c, s);
  page += terms_table(r, s);
  if (r.verdict != check::Verdict::Error) {
    page += html_renders_section(r);
    page += html_plots_section(r);
  }
  page += html_lint_section(r, c);
  page += "<footer>fiatlux " + esc(c.version);
  if (!r.renderer.renderer.empty())
    page +=
        " &middot; rendered by " + esc(r.renderer.renderer) + " (" + esc(r.renderer.backend) + ")";
  page += " &middot; spec " + esc(c.spec_name) + "</footer>\n</main>\n</body>\n</html>\n";
  return page;
}

}  // namespace fiatlux::report
