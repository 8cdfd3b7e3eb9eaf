// Runs every case of tests/lint/cases (found by glob; see tests/lint/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lint/lint.h"

namespace fiatlux::lint {
namespace {

namespace fs = std::filesystem;
const fs::path kCases = fs::path(FIATLUX_SOURCE_DIR) / "tests/lint/cases";

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCases))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Expected {
  std::string rule, stage;
  int line;
  std::string severity;  // optional third column: "error", "warning" or "note"
};

std::vector<Expected> read_expect(const fs::path& p) {
  std::ifstream in(p);
  std::vector<Expected> out;
  std::string text;
  while (std::getline(in, text)) {
    std::istringstream line(text);
    std::string rule, where, severity;
    if (!(line >> rule)) continue;
    if (rule == "none") {  // a case that must lint clean: no error or warning at all
      out.push_back({"none", "", 0, ""});
      continue;
    }
    if (!(line >> where)) continue;
    line >> severity;
    auto colon = where.find(':');
    out.push_back({rule, where.substr(0, colon), std::stoi(where.substr(colon + 1)), severity});
  }
  return out;
}

SourceFile load(const fs::path& p) {
  auto f = load_text_file(p.string(), "shader");
  EXPECT_TRUE(f.ok()) << p;
  return f.ok() ? *f : SourceFile{};
}

class LintCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(LintCorpus, ReportsExactlyTheExpectedDiagnostics) {
  const fs::path dir = kCases / GetParam();
  auto spec = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  const auto vs = load(dir / "shader.vert"), fsrc = load(dir / "shader.frag");
  const auto expected = read_expect(dir / "expect");
  ASSERT_FALSE(expected.empty()) << "case " << GetParam() << " has no expectations";
  auto result = run_lint(*spec, vs, fsrc);

  std::vector<bool> used(result.diagnostics.items().size(), false);
  auto stage_of = [&](const Diagnostic& d) {
    return d.where.file == vs.path ? "vert" : d.where.file == fsrc.path ? "frag" : "?";
  };
  std::ostringstream all;
  for (const auto& d : result.diagnostics.items())
    all << "  " << d.rule << " " << stage_of(d) << ":" << d.where.line << " " << d.message << "\n";
  for (const auto& e : expected) {
    if (e.rule == "none") continue;
    bool found = false;
    for (size_t i = 0; i < used.size() && !found; ++i) {
      const auto& d = result.diagnostics.items()[i];
      if (!used[i] && d.rule == e.rule && stage_of(d) == e.stage && d.where.line == e.line) {
        used[i] = found = true;
        EXPECT_FALSE(d.message.empty());
        if (!e.severity.empty())
          EXPECT_EQ(severity_name(d.severity), e.severity)
              << e.rule << " at " << e.stage << ":" << e.line << ": " << d.message;
        EXPECT_GT(d.where.line == 0 ? 1 : d.where.column, 0);
      }
    }
    EXPECT_TRUE(found) << "expected " << e.rule << " at " << e.stage << ":" << e.line << "; got:\n"
                       << all.str();
  }
  for (size_t i = 0; i < used.size(); ++i) {
    const auto& d = result.diagnostics.items()[i];
    if (!used[i] && d.severity != Severity::Note)
      ADD_FAILURE() << "unexpected " << d.rule << " at " << stage_of(d) << ":" << d.where.line
                    << ": " << d.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, LintCorpus, ::testing::ValuesIn(case_names()),
                         [](const auto& p) { return p.param; });

TEST(LintCorpus, EveryRuleInTheCatalogueHasACase) {
  std::set<std::string> covered;
  for (const auto& name : case_names())
    for (const auto& e : read_expect(kCases / name / "expect")) covered.insert(e.rule);
  for (const auto& rule : rule_catalog()) {
    // fragment-output needs a fragment shader with no output at all, so it is tested inline
    // (lint_test.cc, NoFragmentOutputIsAnError) instead of by an edit of the reference.
    if (std::string(rule.id) == "fragment-output") continue;
    // highp-term-mediump needs a spec with "highp_terms", which the corpus's cse167.json has not:
    // tested inline (precision_test.cc) and by tests/conventions/glsl_es_highp/.
    if (std::string(rule.id) == "highp-term-mediump") continue;
    EXPECT_TRUE(covered.count(rule.id)) << "no corpus case exercises rule " << rule.id;
  }
}

}  // namespace
}  // namespace fiatlux::lint
