#include "report/junit.h"

#include <cstdio>

#include "report/score.h"
#include "report/term_text.h"
#include "report/xml.h"

namespace fiatlux::report {
namespace {

std::string seconds(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", ms / 1000.0);
  return buf;
}

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + xml_escape(value) + "\"";
}

}  // namespace

std::string junit_xml(const check::CheckResult& r, const ReportContext& context) {
  int tests = 1, failures = 0, errors = 0, skipped = 0;
  const Score score = score_check(r, context);
  auto points_line = [&](const std::string& id) {
    for (const auto& item : score.items)
      if (item.id == id) return "points: " + score_note(item) + "\n";
    return std::string();
  };
  std::string cases;
  const std::string suite = "fiatlux check " + context.vertex_path + " " + context.fragment_path;

  // Lint first: its findings are what the rest depends on.
  const std::string findings = findings_text(r);
  const bool lint_ok = r.lint.errors() == 0 && r.driver.errors() == 0;
  cases += "    <testcase" + attr("classname", "fiatlux.lint") + attr("name", "lint") +
           attr("time", seconds(r.timings.lint_ms));
  if (lint_ok) {
    cases += findings.empty()
                 ? "/>\n"
                 : "><system-out>" + xml_escape(findings) + "</system-out></testcase>\n";
  } else {
    ++failures;
    const int n = r.lint.errors() + r.driver.errors();
    cases += "><failure" + attr("message", std::to_string(n) + (n == 1 ? " error" : " errors")) +
             attr("type", "lint") + ">" + xml_escape(findings) + "</failure></testcase>\n";
  }
  if (r.verdict == check::Verdict::Error) {
    ++tests;
    ++errors;
    cases += "    <testcase" + attr("classname", "fiatlux.check") + attr("name", "render") +
             attr("time", seconds(r.timings.total_ms)) + "><error" + attr("message", r.error) +
             attr("type", "internal") + ">" +
             xml_escape("the check could not render (not a problem with the shaders): " + r.error +
                        "\n") +
             "</error></testcase>\n";
  }
  for (const auto& t : r.terms) {
    ++tests;
    cases += "    <testcase" + attr("classname", "fiatlux.terms") + attr("name", t.id) +
             attr("time", "0.000");
    switch (t.status) {
      case check::TermStatus::Pass: cases += "/>\n"; break;
      case check::TermStatus::Skipped:
        ++skipped;
        cases += "><skipped" + attr("message", t.skipped_reason) + "/></testcase>\n";
        break;
      case check::TermStatus::Fail: {
        ++failures;
        const std::string mistake = term_mistake(t);
        std::string message = term_title(t.id) + ": " + term_summary(t);
        if (!mistake.empty() && mistake != "unexplained") message += " (mistake " + mistake + ")";
        cases += "><failure" + attr("message", message) +
                 attr("type", mistake.empty() ? "fail" : mistake) + ">" +
                 xml_escape(t.what + "\n" + points_line(t.id) + term_plain(t)) +
                 "</failure></testcase>\n";
        break;
      }
    }
  }
  const std::string counts =
      attr("tests", std::to_string(tests)) + attr("failures", std::to_string(failures)) +
      attr("errors", std::to_string(errors)) + attr("skipped", std::to_string(skipped)) +
      attr("time", seconds(r.timings.total_ms));
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" + attr("name", "fiatlux") +
         counts + ">\n  <testsuite" + attr("name", suite) + counts + ">\n" + cases +
         "  </testsuite>\n</testsuites>\n";
}

}  // namespace fiatlux::report
