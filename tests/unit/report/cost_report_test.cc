// The shader's cost in the text and JSON reports: marked informative, never scored.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "report/check_report.h"
#include "report/internal/cost_report.h"
#include "report/score.h"

namespace fiatlux::report {
namespace {

check::ShaderCost measured() {
  check::ShaderCost c;
  c.vertex_spirv = 34;
  c.fragment_spirv = 251;
  c.timed = true;
  c.width = c.height = 256;
  c.repeats = 3;
  c.pixels = 65536;
  c.wall_ms_per_mpixel = 74.94;
  c.query_ms_per_mpixel = 30.0;
  return c;
}

TEST(CostReport, TextLineSaysInformativeAndGivesBothMeasures) {
  const std::string s = cost_text(measured());
  EXPECT_EQ(s,
            "cost (informative, not scored): fragment 74.9 ms per million shaded pixels (65536 "
            "pixels of a 256x256 render, median of 3 draws); SPIR-V instructions: vertex 34, "
            "fragment 251\n");
  check::ShaderCost counts_only;
  counts_only.vertex_spirv = 3;
  counts_only.fragment_spirv = 5;
  EXPECT_EQ(cost_text(counts_only),
            "cost (informative, not scored): SPIR-V instructions: vertex 3, fragment 5\n");
  EXPECT_EQ(cost_text(check::ShaderCost{}), "");
}

TEST(CostReport, JsonMarksItUnscored) {
  const auto j = cost_json(measured());
  EXPECT_EQ(j.at("informative"), true);
  EXPECT_EQ(j.at("scored"), false);
  EXPECT_DOUBLE_EQ(j.at("fragment").at("wall_ms_per_mpixel").get<double>(), 74.94);
  EXPECT_EQ(j.at("fragment").at("pixels"), 65536);
  EXPECT_EQ(j.at("spirv_instructions").at("fragment"), 251);
  EXPECT_TRUE(cost_json(check::ShaderCost{}).is_null());
  check::ShaderCost untimed;
  untimed.vertex_spirv = untimed.fragment_spirv = 1;
  untimed.not_timed = "quick quality draws no mesh";
  EXPECT_TRUE(cost_json(untimed).at("fragment").is_null());
  EXPECT_EQ(cost_json(untimed).at("not_timed"), "quick quality draws no mesh");
}

TEST(CostReport, TheScoreAndVerdictIgnoreIt) {
  auto plain = testing::failing_result();
  auto costly = plain;
  costly.cost = measured();
  costly.cost.wall_ms_per_mpixel = 1e9;  // however slow
  const auto a = score_check(plain), b = score_check(costly);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.max_points, b.max_points);
  auto ja = check_json(plain), jb = check_json(costly);
  EXPECT_FALSE(ja.contains("cost"));
  ASSERT_TRUE(jb.contains("cost"));
  jb.erase("cost");
  EXPECT_EQ(ja, jb);
  const std::string ta = check_text(plain, {}), tb = check_text(costly, {});
  EXPECT_NE(tb.find("cost (informative, not scored): "), std::string::npos);
  EXPECT_NE(ta, tb);
}

}  // namespace
}  // namespace fiatlux::report
