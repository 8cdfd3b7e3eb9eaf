// CheckOptions::parallel moves work onto a second thread (the lint, the mesh probes' capture pass
// in a context of its own, the exact model's predictions); it must change the time, never the
// result. Both ways, on the reference and on mutants that fail and get a diagnosis.
#include <gtest/gtest.h>

#include <string>

#include "check/check.h"

namespace fiatlux::check {
namespace {

CheckResult check_pair(const std::string& dir, const std::string& vert, const std::string& frag,
                       bool parallel) {
  const std::string root = FIATLUX_SOURCE_DIR;
  auto spec = spec::load_spec(root + "/specs/cse167.json");
  auto vs = load_text_file(root + "/" + dir + "/" + vert, "vertex shader");
  auto fs = load_text_file(root + "/" + dir + "/" + frag, "fragment shader");
  EXPECT_TRUE(spec.ok() && vs.ok() && fs.ok()) << dir;
  CheckOptions o;
  o.cost = false;  // timings differ by nature
  o.parallel = parallel;
  return run_check(*spec, *vs, *fs, o);
}

void expect_same_fit(const Fit& a, const Fit& b, const std::string& where) {
  EXPECT_EQ(a.samples, b.samples) << where;
  EXPECT_EQ(a.decidable, b.decidable) << where;
  EXPECT_EQ(a.failed, b.failed) << where;
  EXPECT_EQ(a.undecidable, b.undecidable) << where;
  EXPECT_EQ(a.nan, b.nan) << where;
  EXPECT_EQ(a.inf, b.inf) << where;
  EXPECT_EQ(a.max_abs_error, b.max_abs_error) << where;  // bit for bit: same numbers, same order
  EXPECT_EQ(a.max_ratio, b.max_ratio) << where;
  ASSERT_EQ(a.worst.has_value(), b.worst.has_value()) << where;
  if (a.worst) {
    EXPECT_EQ(a.worst->probe, b.worst->probe) << where;
    EXPECT_EQ(a.worst->index, b.worst->index) << where;
    EXPECT_EQ(a.worst->expected, b.worst->expected) << where;
    EXPECT_EQ(a.worst->bound, b.worst->bound) << where;
  }
}

struct Case {
  const char* dir;
  const char* vert;
  const char* frag;
  Verdict verdict;
};

class Parallel : public ::testing::TestWithParam<Case> {};

TEST_P(Parallel, SameResultOnOneThreadAndOnTwo) {
  const Case c = GetParam();
  const auto one = check_pair(c.dir, c.vert, c.frag, false);
  const auto two = check_pair(c.dir, c.vert, c.frag, true);
  if (one.verdict == Verdict::Error && one.error.find("no headless") != std::string::npos) {
    GTEST_SKIP() << one.error;
  }
  EXPECT_EQ(one.verdict, c.verdict) << one.error;
  EXPECT_EQ(two.verdict, one.verdict) << two.error;
  EXPECT_EQ(two.mistakes, one.mistakes);
  EXPECT_EQ(two.notes, one.notes);
  EXPECT_EQ(two.jit, one.jit);
  ASSERT_EQ(two.terms.size(), one.terms.size());
  for (size_t k = 0; k < one.terms.size(); ++k) {
    const auto& a = one.terms[k];
    const auto& b = two.terms[k];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.status, b.status) << a.id;
    EXPECT_EQ(a.misplaced, b.misplaced) << a.id;
    EXPECT_EQ(a.notes, b.notes) << a.id;
    expect_same_fit(a.fit, b.fit, a.id);
    ASSERT_EQ(a.diagnosis.has_value(), b.diagnosis.has_value()) << a.id;
    if (a.diagnosis) {
      EXPECT_EQ(a.diagnosis->mistakes, b.diagnosis->mistakes) << a.id;
      EXPECT_EQ(a.diagnosis->residual, b.diagnosis->residual) << a.id;
      EXPECT_EQ(a.diagnosis->closest, b.diagnosis->closest) << a.id;
    }
  }
  if (c.verdict == Verdict::Fail) {
    EXPECT_FALSE(one.mistakes.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Pairs, Parallel,
    ::testing::Values(Case{"shaders/reference", "shader.vert", "shader.frag", Verdict::Pass},
                      Case{"tests/mutants/ambient_missing", "shader.vert", "shader.frag",
                           Verdict::Fail},
                      Case{"tests/mutants/gouraud", "shader.vert", "shader.frag", Verdict::Fail}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string name = p.param.dir;
      return name.substr(name.rfind('/') + 1);
    });

// On one thread the lint comes first: a pair with lint errors makes no GL context (grade's
// template of unrendered terms runs in the parent, which forks afterwards). On two, the context
// is made beside the lint and the result is the same.
// Only findings that stop a check (lint::stops_check: here a compile error) keep it from
// rendering; on one thread such a pair then makes no GL context at all.
TEST(Parallel, OnOneThreadALintFailureMakesNoContext) {
  for (bool parallel : {false, true}) {
    const auto r =
        check_pair("tests/lint/cases/compile_error", "shader.vert", "shader.frag", parallel);
    EXPECT_EQ(r.verdict, Verdict::Fail) << parallel;
    EXPECT_GT(r.lint.stopping(), 0) << parallel;
    EXPECT_EQ(r.jit, "") << "nothing was rendered";
    if (!parallel) {
      EXPECT_EQ(r.timings.context_ms, 0.0) << "a context was made";
    }
  }
}

}  // namespace
}  // namespace fiatlux::check
