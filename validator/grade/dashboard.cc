#include "grade/internal/dashboard.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "grade/internal/json_get.h"
#include "report/term_text.h"
#include "report/xml.h"
#include "common/strings.h"

namespace fiatlux::grade {
namespace {

using nlohmann::json;

std::string esc(const std::string& s) { return report::xml_escape(s); }

std::string pct(double f) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * f);
  return buf;
}

std::string num(double v) { return short_num(v, 6); }

const char* kCss =
    "body{font:14px/1.45 system-ui,sans-serif;margin:0;color:#1d2330;background:#f4f5f8}"
    "main{max-width:72em;margin:0 auto;padding:1.5em}section{background:#fff;border-radius:8px;"
    "padding:1em 1.4em;margin:1em 0;box-shadow:0 1px 3px #0002}h1{margin:.2em 0}"
    "table{border-collapse:collapse;width:100%}th,td{text-align:left;padding:.3em .6em;"
    "border-bottom:1px solid #e3e6ec;vertical-align:top}td.num{text-align:right}"
    ".bar{display:inline-block;height:.8em;background:#3b7dd8;border-radius:2px}"
    ".verdict{font-weight:600}.verdict.pass{color:#1a7f37}.verdict.fail{color:#b42318}"
    ".verdict.error{color:#9a6700}code{background:#eef0f4;padding:0 .25em;border-radius:3px}"
    "svg.histogram rect{fill:#3b7dd8}svg.histogram text{font-size:11px;fill:#1d2330}";

std::string header(const json& c) {
  const auto& v = c.value("verdicts", json::object());
  return "<header><h1>fiatlux: the class</h1><p class=\"stats\" data-students=\"" +
         std::to_string(get_int(c, "students")) + "\" data-graded=\"" +
         std::to_string(get_int(c, "graded")) + "\" data-mean-fraction=\"" +
         num(get_number(c, "mean_fraction")) + "\">" + std::to_string(get_int(c, "graded")) +
         " of " + std::to_string(get_int(c, "students")) +
         " submissions graded: " + std::to_string(get_int(v, "pass")) + " pass, " +
         std::to_string(get_int(v, "fail")) + " fail, " + std::to_string(get_int(v, "error")) +
         " error; mean score " + pct(get_number(c, "mean_fraction")) +
         " of the points</p></header>\n";
}

std::string histogram(const json& c) {
  const json bins = c.value("histogram", json::array());
  int most = 1;
  for (const auto& b : bins) most = std::max(most, get_int(b, "students"));
  const int w = 56, h = 160;
  std::string svg =
      "<svg class=\"histogram\" role=\"img\" aria-label=\"score histogram\" "
      "viewBox=\"0 0 " +
      std::to_string(w * static_cast<int>(bins.size()) + 10) + " " + std::to_string(h + 40) +
      "\" width=\"100%\">";
  int i = 0;
  for (const auto& b : bins) {
    const int n = get_int(b, "students");
    const int bh = n * h / most;
    const int x = 5 + i * w;
    const bool full = i == 10;
    const std::string label =
        full ? "100%"
             : pct(get_number(b, "from")).substr(0, pct(get_number(b, "from")).size() - 1) + "-" +
                   pct(get_number(b, "to"));
    svg += "<g class=\"bin\" data-from=\"" + num(get_number(b, "from")) + "\" data-to=\"" +
           num(get_number(b, "to")) + "\" data-students=\"" + std::to_string(n) + "\"><rect x=\"" +
           std::to_string(x + 4) + "\" y=\"" + std::to_string(h - bh + 14) + "\" width=\"" +
           std::to_string(w - 8) + "\" height=\"" + std::to_string(bh) + "\"/><text x=\"" +
           std::to_string(x + w / 2) + "\" y=\"" + std::to_string(h - bh + 10) +
           "\" text-anchor=\"middle\">" + std::to_string(n) + "</text><text x=\"" +
           std::to_string(x + w / 2) + "\" y=\"" + std::to_string(h + 30) +
           "\" text-anchor=\"middle\">" + esc(label) + "</text></g>";
    ++i;
  }
  return "<section id=\"histogram\"><h2>Scores</h2>" + svg +
         "</svg><p>Students by the fraction of the points they scored (the last bar: full "
         "marks).</p></section>\n";
}

std::string terms(const json& c) {
  std::string t =
      "<section id=\"term-rates\"><h2>Pass rate per term</h2><table><thead><tr>"
      "<th>Term</th><th>Passed</th><th>Rate</th></tr></thead><tbody>\n";
  for (const auto& r : c.value("terms", json::array())) {
    const double rate = get_number(r, "pass_rate");
    t += "<tr class=\"term\" data-term=\"" + esc(get_string(r, "id")) + "\" data-passed=\"" +
         std::to_string(get_int(r, "passed")) + "\" data-scored=\"" +
         std::to_string(get_int(r, "scored")) + "\"><td>" +
         esc(report::term_title(get_string(r, "id"))) + "</td><td class=\"num\">" +
         std::to_string(get_int(r, "passed")) + " of " + std::to_string(get_int(r, "scored")) +
         "</td><td><span class=\"bar\" style=\"width:" + num(std::round(rate * 200)) +
         "px\"></span> " + pct(rate) + "</td></tr>\n";
  }
  return t + "</tbody></table></section>\n";
}

std::string student_link(const std::string& name,
                         const std::map<std::string, StudentLinks>& links) {
  auto it = links.find(name);
  if (it == links.end() || it->second.report.empty()) return esc(name);
  return "<a href=\"" + esc(url_path(it->second.report)) + "\">" + esc(name) + "</a>";
}

std::string mistakes(const json& c, const std::map<std::string, StudentLinks>& links) {
  std::string t = "<section id=\"mistakes\"><h2>Most frequent mistakes</h2>";
  const json list = c.value("mistakes", json::array());
  if (list.empty()) return t + "<p>No named mistake.</p></section>\n";
  t += "<table><thead><tr><th>Mistake</th><th>Students</th><th>Who</th></tr></thead><tbody>\n";
  for (const auto& m : list) {
    t += "<tr class=\"mistake\" data-mistake=\"" + esc(get_string(m, "id")) +
         "\" data-students=\"" + std::to_string(get_int(m, "students")) + "\"><td><code>" +
         esc(get_string(m, "id")) + "</code></td><td class=\"num\">" +
         std::to_string(get_int(m, "students")) + " (" + pct(get_number(m, "share")) + ")</td><td>";
    int k = 0;
    for (const auto& w : m.value("who", json::array()))
      if (w.is_string()) t += (k++ ? ", " : "") + student_link(w.get<std::string>(), links);
    t += "</td></tr>\n";
  }
  return t + "</tbody></table></section>\n";
}

std::string errors(const json& students, const std::map<std::string, StudentLinks>& links) {
  std::string rows;
  int n = 0;
  for (const auto& s : students) {
    // An error, or a fail with no check behind it (the shader did not finish drawing).
    const std::string why =
        get_string(s, "error").empty() ? get_string(s, "fail_reason") : get_string(s, "error");
    if (why.empty()) continue;
    ++n;
    rows += "<tr class=\"errored\" data-name=\"" + esc(get_string(s, "name")) + "\"><td>" +
            student_link(get_string(s, "name"), links) + "</td><td>" + esc(why) + "</td></tr>\n";
  }
  std::string t = "<section id=\"errors\" data-count=\"" + std::to_string(n) +
                  "\"><h2>Submissions that errored or timed out</h2>";
  if (n == 0) return t + "<p>None.</p></section>\n";
  return t + "<table><thead><tr><th>Student</th><th>Reason</th></tr></thead><tbody>\n" + rows +
         "</tbody></table></section>\n";
}

std::string student_rows(const json& students, const std::map<std::string, StudentLinks>& links) {
  std::string t =
      "<section id=\"students\"><h2>Students</h2><table><thead><tr><th>Student</th>"
      "<th>Score</th><th>Verdict</th><th>Failed terms</th><th>Mistakes</th>"
      "<th>Points</th></tr></thead><tbody>\n";
  for (const auto& s : students) {
    const std::string name = get_string(s, "name"), verdict = get_string(s, "verdict");
    std::string failed, named;
    for (const auto& f : s.value("failed_terms", json::array()))
      if (f.is_string()) failed += (failed.empty() ? "" : ", ") + f.get<std::string>();
    for (const auto& m : s.value("mistakes", json::array()))
      if (m.is_string()) named += "<code>" + esc(m.get<std::string>()) + "</code> ";
    auto it = links.find(name);
    const std::string explain =
        it != links.end() && !it->second.explain.empty()
            ? "<a href=\"" + esc(url_path(it->second.explain)) + "\">how</a>"
            : "";
    t += "<tr class=\"student\" data-name=\"" + esc(name) + "\" data-score=\"" +
         num(get_number(s, "score")) + "\" data-max-score=\"" + num(get_number(s, "max_score")) +
         "\"><td>" + student_link(name, links) + "</td><td class=\"num\">" +
         num(get_number(s, "score")) + " / " + num(get_number(s, "max_score")) +
         "</td><td><span class=\"verdict " + esc(verdict) + "\">" + esc(verdict) +
         "</span></td><td>" + esc(failed) + "</td><td>" + named + "</td><td>" + explain +
         "</td></tr>\n";
  }
  return t + "</tbody></table></section>\n";
}

std::string waiting(const json& summary) {
  std::string t;
  for (const auto& p : summary.value("pending", json::array()))
    if (p.is_string()) t += "<li>" + esc(p.get<std::string>()) + ": pending</li>";
  for (const auto& e : summary.value("not_graded", json::array()))
    t += "<li>" + esc(get_string(e, "name")) + ": not graded (" + esc(get_string(e, "reason")) +
         ")</li>";
  if (t.empty()) return "";
  return "<section id=\"pending\"><h2>Not graded</h2><ul>" + t + "</ul></section>\n";
}

}  // namespace

std::string url_path(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string dashboard_html(const json& summary, const std::map<std::string, StudentLinks>& links) {
  const json c = summary.value("class", json::object());
  const json students = summary.value("students", json::array());
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>fiatlux: the class</title>\n<style>" +
         std::string(kCss) + "</style>\n</head>\n<body>\n<main id=\"dashboard\">\n" + header(c) +
         histogram(c) + terms(c) + mistakes(c, links) + errors(students, links) +
         student_rows(students, links) + waiting(summary) + "</main>\n</body>\n</html>\n";
}

}  // namespace fiatlux::grade
