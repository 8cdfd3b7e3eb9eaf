#include "report/gradescope.h"

#include <cmath>

#include "report/score.h"
#include "report/term_text.h"

namespace fiatlux::report {
namespace {

std::string code_block(const std::string& text) { return "```\n" + text + "```\n"; }

nlohmann::json test(const std::string& name, double score, double max_score, bool passed,
                    const std::string& output, std::vector<std::string> tags) {
  return {{"name", name},
          {"score", score},
          {"max_score", max_score},
          {"status", passed ? "passed" : "failed"},
          {"output", output},
          {"output_format", "md"},
          {"visibility", "visible"},
          {"tags", tags}};
}

std::string overall_output(const check::CheckResult& r, const Score& s) {
  std::string out =
      "**fiatlux**: " + verdict_line(r, s) + ", scored " + scoring_words(s.rules) + ".\n";
  if (r.verdict == check::Verdict::Error) {
    out +=
        "\nThis is not a problem with your submission: the autograder could not render. "
        "Please tell the course staff.\n";
    return out;
  }
  const auto errors = compile_errors(r);
  if (!errors.empty()) {
    std::string text;
    for (const auto& d : errors) text += d.where.str() + ": " + d.message + "\n";
    out +=
        "\nThe shaders do not compile, so nothing was rendered and every term scores 0. The "
        "compiler says:\n\n" +
        code_block(text);
  } else if (!r.mistakes.empty()) {
    out += "\nMistakes found:";
    for (const auto& m : r.mistakes) out += " `" + m + "`";
    out += ". Each failing test below says where and how to fix it.\n";
  }
  for (const auto& n : r.notes) out += "\n- " + n;
  if (!r.notes.empty()) out += "\n";
  return out;
}

}  // namespace

nlohmann::json gradescope_json(const check::CheckResult& r, const ReportContext& context) {
  const Score score = score_check(r, context);
  nlohmann::json tests = nlohmann::json::array();
  const std::string findings = findings_text(r);
  const bool lint_ok = r.lint.errors() == 0 && r.driver.errors() == 0;
  tests.push_back(
      test("Lint", 0, 0, lint_ok,
           "*Checks the uniform names and types, the attributes and the stage interface against "
           "the spec (no points of its own: the terms below are decided from the rendered "
           "output).*\n\n" +
               (findings.empty() ? "No findings.\n" : code_block(findings)),
           {"lint"}));
  if (r.verdict != check::Verdict::Error) {
    for (const auto& item : score.items) {
      const auto* t = &r.terms.front();
      for (const auto& term : r.terms)
        if (term.id == item.id) t = &term;
      std::vector<std::string> tags = {item.id};
      if (t->diagnosis)
        for (const auto& m : t->diagnosis->mistakes) tags.push_back(m);
      std::string output = "*Checks " + t->what + ".*\n\n";
      if (!item.passed) output += "**Points:** " + score_note(item) + "\n\n" + term_markdown(*t);
      tests.push_back(test(term_title(item.id), item.points, item.max_points, item.passed,
                           output + (item.passed ? term_markdown(*t) : ""), tags));
    }
  }
  return {{"score", score.points},
          {"execution_time", std::round(r.timings.total_ms) / 1000.0},
          {"output", overall_output(r, score)},
          {"output_format", "md"},
          {"tests", tests},
          {"extra_data", {{"verdict", check::verdict_name(r.verdict)}, {"mistakes", r.mistakes}}}};
}

}  // namespace fiatlux::report
