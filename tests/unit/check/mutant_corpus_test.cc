// Runs every pair of tests/mutants (found by glob; see tests/mutants/README.md) through the full
// check on a real GL driver, and prints the corpus summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "check/check.h"
#include "check/internal/mistakes.h"

namespace fiatlux::check {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = FIATLUX_SOURCE_DIR;
const fs::path kCorpus = kSource / "tests/mutants";
// tests/conventions/CASE/: a spec with other conventions (spec.json, or spec.path naming a bundled
// one), a correct solution under it and one mutant per mistake of those conventions.
const fs::path kConventions = kSource / "tests/conventions";

struct Case {
  std::string name;
  fs::path dir;
  std::string spec = (kSource / "specs/cse167.json").string();
  bool correct = false;
  std::string term, mistake, variant;  // mistake "unexplained": the term fails, nothing named
  // With "unexplained": the substitution rule that must describe it as likely ("" for none).
  std::string likely;
  // With "unexplained": a quantity the diagnosis must have fitted (Diagnosis::fitted), e.g.
  // "shininess_constant" for a shader that hard-codes its shininess.
  std::string fitted;
};

void scan(const fs::path& corpus, const std::string& prefix, const std::string& spec,
          std::vector<Case>& out) {
  static const std::regex mutant(
      R"(// fiatlux-mutant: term=(\w+) mistake=(\w+)(?: likely=(\w+))?(?: fitted=(\w+))?)");
  static const std::regex correct(R"(// fiatlux-correct: .*?(variant=(\w+))?\s*$)");
  for (const auto& e : fs::directory_iterator(corpus)) {
    if (!e.is_directory() || !fs::exists(e.path() / "shader.frag")) continue;
    std::ifstream in(e.path() / "shader.frag");
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    Case c;
    c.name = prefix + e.path().filename().string();
    c.dir = e.path();
    if (!spec.empty()) c.spec = spec;
    std::smatch m;
    if (std::regex_search(line, m, mutant)) {
      c.term = m[1];
      c.mistake = m[2];
      c.likely = m[3];
      c.fitted = m[4];
    } else if (std::regex_search(line, m, correct)) {
      c.correct = true;
      c.variant = m[2];
    } else {
      continue;  // base/ and anything without a header
    }
    out.push_back(c);
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  scan(kCorpus, "", "", out);
  for (const auto& e : fs::directory_iterator(kConventions)) {
    if (!e.is_directory()) continue;
    std::string spec = (e.path() / "spec.json").string();
    if (std::ifstream named(e.path() / "spec.path"); named) {
      std::getline(named, spec);
      spec = (kSource / spec).string();
    }
    scan(e.path(), "conventions_" + e.path().filename().string() + "_", spec, out);
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
  return out;
}

struct Tally {
  int mutants = 0, detected = 0, named = 0, correct = 0, correct_pass = 0;
};
Tally tally;

class CorpusSummary : public ::testing::Environment {
 public:
  void TearDown() override {
    if (tally.mutants + tally.correct == 0) return;
    std::printf(
        "mutant corpus: %d/%d mutants detected, %d/%d named right, %d/%d correct variant "
        "runs passing\n",
        tally.detected, tally.mutants, tally.named, tally.mutants, tally.correct_pass,
        tally.correct);
  }
};
const auto* const kEnv = ::testing::AddGlobalTestEnvironment(new CorpusSummary);

SourceFile load(const fs::path& p) {
  auto f = load_text_file(p.string(), "shader");
  return f.ok() ? *f : SourceFile{p.string(), ""};
}

CheckResult run(const Case& c, gl::BackendKind backend, Quality quality = Quality::Standard) {
  auto spec = spec::load_spec(c.spec);
  EXPECT_TRUE(spec.ok()) << (spec.ok() ? "" : spec.error().format());
  CheckOptions options;
  options.backend = backend;
  options.quality = quality;
  return run_check(*spec, load(c.dir / "shader.vert"), load(c.dir / "shader.frag"), options);
}

class Mutants : public ::testing::TestWithParam<Case> {};

TEST_P(Mutants, FailsTheStatedTermWithTheStatedMistake) {
  const Case& c = GetParam();
  auto r = run(c, gl::BackendKind::Auto);
  if (r.verdict == Verdict::Error) GTEST_SKIP() << "no GL driver: " << r.error;
  ++tally.mutants;
  ASSERT_EQ(r.lint.errors(), 0) << "a mutant must get past lint to reach its term";
  EXPECT_EQ(r.verdict, Verdict::Fail);
  const TermResult* term = nullptr;
  for (const auto& t : r.terms)
    if (t.id == c.term) term = &t;
  ASSERT_NE(term, nullptr) << "no term " << c.term;
  ASSERT_EQ(term->status, TermStatus::Fail) << c.term << " passed";
  ++tally.detected;
  if (c.mistake == "unexplained") {  // a failure no catalogue entry describes: none is named
    const bool named = term->diagnosis && term->diagnosis->explained();
    EXPECT_FALSE(named) << c.term << " was given a name that cannot explain it: "
                        << term->diagnosis->explanation;
    const auto& likely = term->diagnosis ? term->diagnosis->likely : std::nullopt;
    const std::string got = likely ? likely->rule : "";
    EXPECT_EQ(got, c.likely) << c.term << ": "
                             << (term->diagnosis ? term->diagnosis->explanation : "");
    if (!c.fitted.empty()) {
      ASSERT_TRUE(term->diagnosis.has_value());
      EXPECT_TRUE(term->diagnosis->fitted.count(c.fitted))
          << c.term << " has no fitted " << c.fitted << ": " << term->diagnosis->explanation;
    }
    if (!named && got == c.likely) ++tally.named;
    return;
  }
  // A catalogued mistake is named, never described by a substitution rule instead.
  for (const auto& t : r.terms) {
    if (t.diagnosis && t.diagnosis->explained()) {
      EXPECT_FALSE(t.diagnosis->likely.has_value()) << t.id << " of " << c.name;
    }
  }
  ASSERT_TRUE(term->diagnosis.has_value());
  const auto& named = term->diagnosis->mistakes;
  const bool right = std::find(named.begin(), named.end(), c.mistake) != named.end();
  EXPECT_TRUE(right) << c.term << " diagnosed as " << term->diagnosis->explanation;
  if (right) ++tally.named;
  for (const auto& t : r.terms) {
    if (t.status != TermStatus::Fail || !t.diagnosis || !t.diagnosis->explained()) continue;
    const auto& m = t.diagnosis->mistakes;
    EXPECT_NE(std::find(m.begin(), m.end(), c.mistake), m.end())
        << "term " << t.id << " blames another mistake: " << t.diagnosis->explanation;
  }
}

class CorrectVariants
    : public ::testing::TestWithParam<std::tuple<Case, gl::BackendKind, Quality>> {};

// A false failure of a correct shader is the worst bug an autograder can have: every correct
// variant at every quality level on both backends.
TEST_P(CorrectVariants, PassEveryTerm) {
  const auto& [c, backend, quality] = GetParam();
  auto r = run(c, backend, quality);
  if (r.verdict == Verdict::Error) GTEST_SKIP() << "backend unavailable: " << r.error;
  ++tally.correct;
  for (const auto& t : r.terms)
    EXPECT_NE(t.status, TermStatus::Fail) << t.id << ": " << t.fit.failed << " samples failed"
                                          << (t.diagnosis ? "; " + t.diagnosis->explanation : "");
  EXPECT_EQ(r.verdict, Verdict::Pass);
  if (!c.variant.empty()) {
    bool noted = false;
    for (const auto& t : r.terms)
      for (const auto& n : t.notes) noted |= n.find(c.variant) != std::string::npos;
    EXPECT_TRUE(noted) << "the accepted variant " << c.variant << " was not reported";
  }
  if (r.verdict == Verdict::Pass) ++tally.correct_pass;
}

std::vector<Case> mutant_cases() {
  auto all = cases();
  all.erase(std::remove_if(all.begin(), all.end(), [](const Case& c) { return c.correct; }),
            all.end());
  return all;
}
std::vector<Case> correct_cases() {
  auto all = cases();
  all.erase(std::remove_if(all.begin(), all.end(), [](const Case& c) { return !c.correct; }),
            all.end());
  return all;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Mutants, ::testing::ValuesIn(mutant_cases()),
                         [](const auto& p) { return p.param.name; });
INSTANTIATE_TEST_SUITE_P(
    Corpus, CorrectVariants,
    ::testing::Combine(::testing::ValuesIn(correct_cases()),
                       ::testing::Values(gl::BackendKind::Egl, gl::BackendKind::OSMesa),
                       ::testing::Values(Quality::Quick, Quality::Standard, Quality::Thorough)),
    [](const auto& p) {
      return std::get<0>(p.param).name + "_" + gl::backend_kind_name(std::get<1>(p.param)) + "_" +
             quality_name(std::get<2>(p.param));
    });

class ThoroughMutants : public ::testing::TestWithParam<Case> {};

// The extreme probes must not cost the diagnosis anything.
TEST_P(ThoroughMutants, StillNamedAtThoroughQuality) {
  const Case& c = GetParam();
  auto r = run(c, gl::BackendKind::Auto, Quality::Thorough);
  if (r.verdict == Verdict::Error) GTEST_SKIP() << "no GL driver: " << r.error;
  for (const auto& t : r.terms) {
    if (t.id != c.term) continue;
    ASSERT_EQ(t.status, TermStatus::Fail);
    if (c.mistake == "unexplained") continue;
    ASSERT_TRUE(t.diagnosis.has_value());
    const auto& m = t.diagnosis->mistakes;
    EXPECT_NE(std::find(m.begin(), m.end(), c.mistake), m.end()) << t.diagnosis->explanation;
  }
}
INSTANTIATE_TEST_SUITE_P(Corpus, ThoroughMutants, ::testing::ValuesIn(mutant_cases()),
                         [](const auto& p) { return p.param.name; });

TEST(Corpus, EveryCatalogueEntryHasAMutant) {
  std::set<std::string> covered;
  for (const auto& c : mutant_cases()) covered.insert(c.mistake);
  for (const auto& e : mistake_catalogue()) {
    if (e.accepted || e.needs_arrays) continue;  // arrays: tests/unit/check/arrays_test.cc
    EXPECT_TRUE(covered.count(e.id)) << "no mutant for " << e.id;
  }
}

}  // namespace
}  // namespace fiatlux::check
