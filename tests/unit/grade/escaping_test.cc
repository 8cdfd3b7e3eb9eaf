// Every output format fed a message that holds ESC (an OSC title sequence ended by BEL), a C1 CSI,
// DEL, a byte that is not UTF-8 and a spreadsheet formula: what comes out carries no raw control
// character where a terminal or a CI log shows it (text, progress, annotations, SARIF, JUnit,
// HTML), JSON keeps the message exactly (escaped), and the CSV defuses the formula.
#include <gtest/gtest.h>

#include "common/strings.h"
#include "grade/internal/names.h"
#include "grade/result.h"
#include "grade/internal/summary.h"
#include "report/check_report.h"
#include "report/gradescope.h"
#include "report/html_report.h"
#include "report/junit.h"
#include "report/lint_report.h"
#include "report/prairielearn.h"
#include "report/sarif.h"

namespace fiatlux::grade {
namespace {

// ESC ] 0 ; title BEL, then C1 CSI (U+009B as UTF-8) "31m", DEL, and a formula.
const std::string kHostile =
    "#include \"\x1b]0;pwned\x07\" \xc2\x9b"
    "31m\x7f =cmd|' /C calc'!A0";

// No C0 control but newline and tab, no DEL, no C1. JSON (`json`) is data, not display: it
// escapes every C0 control (\u001b) and keeps DEL and C1, valid JSON text, as the message had them.
void expect_clean(const std::string& out, const char* what, bool json = false) {
  for (size_t i = 0; i < out.size(); ++i) {
    const auto c = static_cast<unsigned char>(out[i]);
    EXPECT_FALSE((c < 0x20 && c != '\n' && c != '\t' && c != '\r') || (c == 0x7f && !json))
        << what << ": control byte " << int(c) << " at " << i;
    if (c == 0xc2 && i + 1 < out.size() && !json) {
      const auto d = static_cast<unsigned char>(out[i + 1]);
      EXPECT_FALSE(d >= 0x80 && d <= 0x9f) << what << ": C1 control at " << i;
    }
  }
}

check::CheckResult hostile_result() {
  check::CheckResult r;
  r.verdict = check::Verdict::Fail;
  Diagnostic d;
  d.severity = Severity::Error;
  d.rule = "compile-error";
  d.where = Location{"shader.frag", 3, 10};
  d.message = kHostile;
  d.hint = "hint with \x1b[2J";
  r.lint.diagnostics.report(d);
  check::TermResult t;
  t.id = "diffuse";
  t.status = check::TermStatus::Fail;
  t.notes = {"not rendered: " + kHostile};
  r.terms.push_back(t);
  r.notes.push_back(kHostile);
  return r;
}

TEST(Escaping, VisibleTextMakesEveryControlVisibleAndKeepsTheRest) {
  EXPECT_EQ(visible_text("plain text, \\ and é\n\tok"), "plain text, \\ and é\n\tok");
  EXPECT_EQ(visible_text("a\x1b]0;t\x07z"), "a\\x1b]0;t\\x07z");
  EXPECT_EQ(visible_text("\xc2\x9b"
                         "31m\x7f"),
            "\\u009b31m\\x7f");
  EXPECT_EQ(visible_text("bad\xff\xfe"), "bad\\xff\\xfe");
  EXPECT_EQ(visible_text("cr\r"), "cr\\x0d");
  EXPECT_EQ(visible_text("crlf\r\n"), "crlf\r\n");
  EXPECT_EQ(visible_text("crlf\r\n", false), "crlf\\x0d\\x0a");
  EXPECT_EQ(visible_text("two\nlines\t", false), "two\\x0alines\\x09");
  EXPECT_TRUE(has_invisible("\x1b"));
  EXPECT_FALSE(has_invisible("Zoë\n"));
}

TEST(Escaping, NamesAreEscapedReversiblyOnlyWhenNotUtf8) {
  bool escaped = true;
  EXPECT_EQ(json_name("new\nline é", &escaped), "new\nline é");
  EXPECT_FALSE(escaped);
  const std::string bad = "a\\b\xff\xc3";
  EXPECT_EQ(json_name(bad, &escaped), "a\\\\b\\xff\\xc3");
  EXPECT_TRUE(escaped);
  EXPECT_EQ(unescape_name(json_name(bad)), bad);
  EXPECT_EQ(shown_name("esc\x1b\n"), "esc\\x1b\\x0a");
}

TEST(Escaping, EveryFormat) {
  const auto r = hostile_result();
  report::ReportContext ctx;
  ctx.spec_name = "s";
  ctx.vertex_path = "shader.vert";
  ctx.fragment_path = "shader.frag";
  ctx.points = {{"diffuse", 1}};

  const std::string text = report::check_text(r, {false});
  expect_clean(text, "text");
  EXPECT_NE(text.find("\\x1b]0;pwned\\x07"), std::string::npos) << text;  // shown, not obeyed
  EXPECT_NE(text.find("\\u009b31m\\x7f"), std::string::npos) << text;
  expect_clean(report::lint_text(r.lint.diagnostics, {false}), "lint text");

  const std::string annotations = report::github_annotations(r.lint.diagnostics);
  expect_clean(annotations, "annotations");
  EXPECT_NE(annotations.find("\\x1b]0;pwned\\x07"), std::string::npos) << annotations;

  report::SarifOptions so;
  const auto sarif = report::sarif_json(r.lint.diagnostics, so);
  const std::string sarif_message = sarif["runs"][0]["results"][0]["message"]["text"];
  expect_clean(sarif_message, "SARIF message");
  EXPECT_NE(sarif_message.find("\\x1b]0;pwned\\x07"), std::string::npos) << sarif_message;
  expect_clean(sarif.dump(), "SARIF file", true);

  expect_clean(report::junit_xml(r, ctx), "JUnit");
  expect_clean(report::html_report(r, ctx), "HTML");

  // JSON formats keep the message exactly: escaped in the file, the same string read back.
  const auto j = report::check_json(r);
  expect_clean(j.dump(), "check JSON", true);
  EXPECT_EQ(j["lint"]["diagnostics"][0]["message"], kHostile);
  expect_clean(report::gradescope_json(r, ctx).dump(), "Gradescope", true);
  expect_clean(report::prairielearn_json(r, ctx).dump(), "PrairieLearn", true);
  const auto rep = make_report(r, ctx.points);
  expect_clean(rep.dump(), "report.json", true);

  // The grade's own text report, and the summary of a class whose error and name are hostile.
  for (auto& [file, content] : render_formats(r, {"text"}, ctx))
    expect_clean(content, "report.txt");
  std::map<std::string, StudentRow> rows;
  StudentRow row;
  row.name = "=cmd|' /C calc'!A0";
  row.verdict = "error";
  row.error = "+" + kHostile;
  rows[row.name] = row;
  const std::string csv = summary_csv(rows, {"@pending"}, {{"-rf", "\tTab"}});
  EXPECT_NE(csv.find("\n'=cmd|' /C calc'!A0,0,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",\"'+#include \"\""), std::string::npos) << csv;  // quoted, defused
  EXPECT_NE(csv.find("\n'@pending,,,pending,,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n'-rf,,,not graded,,,'\tTab\n"), std::string::npos) << csv;
  const std::string table = summary_text(summary_json(rows, {}));
  expect_clean(table, "closing table");
  expect_clean(summary_json(rows, {}).dump(), "summary.json", true);
}

}  // namespace
}  // namespace fiatlux::grade
