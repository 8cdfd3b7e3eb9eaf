// The vertex stage checked on its own through transform feedback (needs a GL driver).
#include <gtest/gtest.h>

#include "check/check.h"

namespace fiatlux::check {
namespace {

CheckResult check_pair(const std::string& dir) {
  auto spec = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  auto vs = load_text_file(std::string(FIATLUX_SOURCE_DIR) + "/" + dir + "/shader.vert", "v");
  auto fs = load_text_file(std::string(FIATLUX_SOURCE_DIR) + "/" + dir + "/shader.frag", "f");
  EXPECT_TRUE(spec.ok() && vs.ok() && fs.ok());
  CheckOptions o;
  o.quality = Quality::Quick;
  return run_check(*spec, *vs, *fs, o);
}

TEST(VertexStage, ReferenceOutputsAreTheWorldPositionAndNormal) {
  auto r = check_pair("shaders/reference");
  if (r.verdict == Verdict::Error) GTEST_SKIP() << r.error;
  ASSERT_EQ(r.vertex_outputs.size(), 2u);
  EXPECT_EQ(r.vertex_outputs[0].name, "fragPos");
  EXPECT_EQ(r.vertex_outputs[0].matches, "the world-space position (model * position)");
  EXPECT_EQ(r.vertex_outputs[1].name, "fragNormal");
  EXPECT_EQ(r.vertex_outputs[1].matches,
            "the world-space normal (inverse transpose of the model matrix)");
  EXPECT_FALSE(r.vertex_outputs[1].normal_matrix_missing);
}

TEST(VertexStage, NormalThroughTheModelMatrixIsFoundAtTheVertexStage) {
  auto r = check_pair("tests/mutants/normal_matrix_missing");
  if (r.verdict == Verdict::Error) GTEST_SKIP() << r.error;
  bool flagged = false;
  for (const auto& v : r.vertex_outputs) flagged |= v.normal_matrix_missing && v.name == "Normal";
  EXPECT_TRUE(flagged);
}

}  // namespace
}  // namespace fiatlux::check
