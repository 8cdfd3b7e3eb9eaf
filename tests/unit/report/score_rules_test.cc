// The scoring rules (report/score.h): a mistake charged once under per_mistake, every failing term
// under per_term, unexplained failures per term, and partial credit's arithmetic and rounding.
#include <gtest/gtest.h>

#include "report/check_report.h"
#include "report/gradescope.h"
#include "report/junit.h"
#include "report/score.h"
#include "fixtures.h"

namespace fiatlux::report {
namespace {

using testing::term;

check::Diagnosis named(const std::string& mistake) {
  check::Diagnosis d;
  d.mistakes = {mistake};
  d.explanation = "your light falls off as 1/(c d)";
  d.hint = "divide by attenuation * d * d";
  return d;
}

// The bundled student example's shape: one mistake (attenuation_linear) fails its own term and
// three others; ambient, diffuse and position pass.
check::CheckResult one_mistake() {
  check::CheckResult r;
  r.verdict = check::Verdict::Fail;
  r.terms = {term("ambient", check::TermStatus::Pass),
             term("diffuse", check::TermStatus::Pass),
             term("attenuation", check::TermStatus::Fail, 1024),
             term("on_flags", check::TermStatus::Fail, 256),
             term("sum", check::TermStatus::Fail, 512),
             term("interpolation", check::TermStatus::Fail, 100),
             term("position", check::TermStatus::Pass)};
  for (size_t i = 2; i < 6; ++i) r.terms[i].diagnosis = named("attenuation_linear");
  r.mistakes = {"attenuation_linear"};
  return r;
}

const ScoreItem& item(const Score& s, const std::string& id) {
  for (const auto& i : s.items)
    if (i.id == id) return i;
  ADD_FAILURE() << "no item " << id;
  return s.items.front();
}

spec::Scoring rules(const std::string& mode, const std::string& partial = "none") {
  spec::Scoring r;
  r.mode = mode;
  r.partial = partial;
  return r;
}

TEST(ScoreRules, PerMistakeTakesOnlyTheMistakesPointsAtItsOwnTerm) {
  const Score s = score_check(one_mistake(), {}, rules("per_mistake"));
  // ambient 1 + diffuse 2 + attenuation 1 + on_flags 1 + sum 1 + interpolation 1 + position 1.
  EXPECT_DOUBLE_EQ(s.max_points, 8);
  EXPECT_DOUBLE_EQ(s.points, 7);
  EXPECT_EQ(item(s, "attenuation").charge, Charge::Mistake);
  EXPECT_DOUBLE_EQ(item(s, "attenuation").points, 0);
  for (const char* id : {"on_flags", "sum", "interpolation"}) {
    const auto& i = item(s, id);
    EXPECT_EQ(i.charge, Charge::Excused) << id;
    EXPECT_FALSE(i.passed) << id;
    EXPECT_DOUBLE_EQ(i.points, i.max_points) << id;
    EXPECT_EQ(i.charged_under, "attenuation") << id;
    EXPECT_NE(
        score_note(i).find("fails because of `attenuation_linear`, charged under Attenuation"),
        std::string::npos)
        << score_note(i);
  }
}

TEST(ScoreRules, PerTermTakesEveryFailingTermsPoints) {
  const Score s = score_check(one_mistake(), {}, rules("per_term"));
  EXPECT_DOUBLE_EQ(s.points, 4);  // ambient, diffuse, position
  for (const char* id : {"attenuation", "on_flags", "sum", "interpolation"}) {
    EXPECT_DOUBLE_EQ(item(s, id).points, 0) << id;
    EXPECT_EQ(item(s, id).charge, Charge::Mistake) << id;
  }
}

TEST(ScoreRules, WithoutItsHomeTermAMistakeIsChargedAtTheFirstTermNamingIt) {
  auto r = one_mistake();
  r.terms.erase(r.terms.begin() + 2);  // no attenuation term (a scene without a point light)
  const Score s = score_check(r, {}, rules("per_mistake"));
  EXPECT_EQ(item(s, "on_flags").charge, Charge::Mistake);
  EXPECT_DOUBLE_EQ(item(s, "on_flags").points, 0);
  EXPECT_EQ(item(s, "sum").charge, Charge::Excused);
  EXPECT_EQ(item(s, "sum").charged_under, "on_flags");
  EXPECT_DOUBLE_EQ(s.points, s.max_points - 1);
}

TEST(ScoreRules, UnexplainedFailuresAreChargedPerTerm) {
  auto r = one_mistake();
  check::Diagnosis none;
  none.explanation = "no known mistake explains this term";
  r.terms[4].diagnosis = none;   // sum: unexplained
  r.terms[5].diagnosis.reset();  // interpolation: no diagnosis at all
  const Score s = score_check(r, {}, rules("per_mistake"));
  EXPECT_EQ(item(s, "sum").charge, Charge::Unexplained);
  EXPECT_EQ(item(s, "interpolation").charge, Charge::Unexplained);
  EXPECT_DOUBLE_EQ(s.points, 8 - 3);  // attenuation, sum, interpolation
}

TEST(ScoreRules, TwoMistakesAreEachChargedOnce) {
  auto r = one_mistake();
  r.terms[1] = term("diffuse", check::TermStatus::Fail, 10);
  r.terms[1].diagnosis = named("diffuse_unclamped");
  r.terms[4].diagnosis = named("diffuse_unclamped");  // sum explained by the diffuse mistake
  const Score s = score_check(r, {}, rules("per_mistake"));
  EXPECT_DOUBLE_EQ(s.points, 8 - 2 - 1);
  EXPECT_EQ(item(s, "sum").charged_under, "diffuse");
}

TEST(ScoreRules, PartialCreditIsTheFractionOfDecidedSamplesWithinTolerance) {
  // diffuse: weight 2, 312 of 1024 failed: 2 × 712/1024 = 1.390625.
  auto r = testing::failing_result();
  r.terms[1].diagnosis.reset();
  auto partial = rules("per_mistake", "samples");
  EXPECT_DOUBLE_EQ(item(score_check(r, {}, partial), "diffuse").points, 1.39);
  partial.round_to = 0.5;
  EXPECT_DOUBLE_EQ(item(score_check(r, {}, partial), "diffuse").points, 1.0);
  partial.rounding = "nearest";
  EXPECT_DOUBLE_EQ(item(score_check(r, {}, partial), "diffuse").points, 1.5);
  partial.rounding = "up";
  EXPECT_DOUBLE_EQ(item(score_check(r, {}, partial), "diffuse").points, 1.5);
  const auto& i = item(score_check(r, {}, partial), "diffuse");
  EXPECT_TRUE(i.partial);
  EXPECT_EQ(i.within, 712);
  EXPECT_EQ(i.decided, 1024);
  EXPECT_NE(score_note(i).find("712 of 1024"), std::string::npos) << score_note(i);
}

TEST(ScoreRules, PartialRoundingHasNoFloatingPointSurprises) {
  spec::Scoring r = rules("per_term", "samples");
  EXPECT_DOUBLE_EQ(partial_points(1, 0.29, r), 0.29);  // 0.29 / 0.01 is 28.999...
  EXPECT_DOUBLE_EQ(partial_points(3, 0.1, r), 0.3);
  EXPECT_DOUBLE_EQ(partial_points(2, 1.0, r), 2.0);
  EXPECT_DOUBLE_EQ(partial_points(2, 0.0, r), 0.0);
  r.rounding = "up";
  r.round_to = 1;
  EXPECT_DOUBLE_EQ(partial_points(0.5, 0.9, r), 0.5);  // never beyond the weight
}

TEST(ScoreRules, PartialCreditLeavesExcusedTermsWholeAndUnrenderedOnesAtZero) {
  const Score s = score_check(one_mistake(), {}, rules("per_mistake", "samples"));
  EXPECT_DOUBLE_EQ(item(s, "sum").points, 1);          // excused: its weight, no fraction
  EXPECT_DOUBLE_EQ(item(s, "attenuation").points, 0);  // 1024 of 1024 failed
  const Score none =
      score_check(testing::compile_error_result(), {}, rules("per_mistake", "samples"));
  EXPECT_DOUBLE_EQ(none.points, 0);
}

TEST(ScoreRules, EveryFormatShowsTheSameArithmetic) {
  auto c = testing::context();
  c.scoring = rules("per_mistake");
  const auto r = one_mistake();
  const Score s = score_check(r, c);
  const auto j = check_json(r, c);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), s.points);
  EXPECT_EQ(j["score_items"].size(), s.items.size());
  const auto g = gradescope_json(r, c);
  EXPECT_DOUBLE_EQ(g["score"].get<double>(), s.points);
  const std::string text = check_text(r, {false}, c);
  EXPECT_NE(text.find("7 of 8 points"), std::string::npos) << text;
  EXPECT_NE(text.find("charged under Attenuation"), std::string::npos) << text;
  EXPECT_NE(junit_xml(r, c).find("charged under Attenuation"), std::string::npos);
}

}  // namespace
}  // namespace fiatlux::report
