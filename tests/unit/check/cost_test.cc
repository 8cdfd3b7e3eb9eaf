// The shader's informative cost: SPIR-V counts and the timed fragment draw. Never scored.
#include <gtest/gtest.h>

#include "check/check.h"
#include "probes/catalogue.h"
#include "probes/mesh.h"
#include "check/internal/cost.h"

namespace fiatlux::check {
namespace {

SourceFile file(const std::string& path, const std::string& text) { return {path, text}; }

const char* kVs = R"(#version 330 core
layout (location = 0) in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)";

TEST(Cost, SpirvCountsGrowWithTheShadersWork) {
  const auto vs = file("a.vert", kVs);
  ShaderCost small, big;
  count_spirv(vs,
              file("a.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"),
              small);
  count_spirv(vs, file("b.frag", R"(#version 330 core
uniform vec3 a;
out vec4 c;
void main() {
  vec3 n = normalize(a);
  float s = pow(max(dot(n, vec3(0.0, 0.0, 1.0)), 0.0), 16.0);
  c = vec4(n * s + cross(n, a), 1.0);
}
)"),
              big);
  EXPECT_TRUE(small.spirv_error.empty()) << small.spirv_error;
  EXPECT_GT(small.vertex_spirv, 0);
  EXPECT_EQ(small.vertex_spirv, big.vertex_spirv);  // the same vertex stage
  EXPECT_GT(small.fragment_spirv, 0);
  EXPECT_GT(big.fragment_spirv, small.fragment_spirv + 4);
}

TEST(Cost, ASourceGlslangRejectsHasNoCounts) {
  ShaderCost c;
  count_spirv(file("a.vert", kVs), file("a.frag", "#version 330 core\nvoid main() { nope; }\n"), c);
  EXPECT_EQ(c.vertex_spirv, -1);
  EXPECT_EQ(c.fragment_spirv, -1);
  EXPECT_FALSE(c.spirv_error.empty());
}

CheckResult check_reference(bool cost, Quality quality) {
  auto spec = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  auto vs = load_text_file(std::string(FIATLUX_SOURCE_DIR) + "/shaders/reference/shader.vert", "v");
  auto fs = load_text_file(std::string(FIATLUX_SOURCE_DIR) + "/shaders/reference/shader.frag", "f");
  EXPECT_TRUE(spec.ok() && vs.ok() && fs.ok());
  CheckOptions o;
  o.quality = quality;
  o.cost = cost;
  return run_check(*spec, *vs, *fs, o);
}

TEST(Cost, MeasuredBesideTheVerdictAndChangingNoTerm) {
  const auto with = check_reference(true, Quality::Standard);
  if (with.verdict == Verdict::Error) GTEST_SKIP() << with.error;
  const auto without = check_reference(false, Quality::Standard);
  ASSERT_EQ(with.verdict, Verdict::Pass);
  ASSERT_TRUE(with.cost.timed) << with.cost.not_timed;
  // Timed on the check's first mesh probe (the sphere), at its own size.
  probes::CatalogueOptions copt;
  copt.lights = probes::Available::kinds(true, true, true);
  copt.grid = 32;  // standard
  const auto meshes = probes::mesh_probes(copt);
  ASSERT_FALSE(meshes.empty());
  EXPECT_EQ(with.cost.width, kCostSize);
  EXPECT_EQ(with.cost.height, kCostSize);
  EXPECT_EQ(with.cost.repeats, kCostRepeats);
  const auto frame = static_cast<uint64_t>(with.cost.width * with.cost.height);
  EXPECT_GT(with.cost.pixels, frame / 8);  // the sphere covers a good part of the frame
  EXPECT_LE(with.cost.pixels, frame);
  EXPECT_GT(with.cost.wall_ms_per_mpixel, 0.0);
  EXPECT_GT(with.cost.fragment_spirv, 0);

  EXPECT_FALSE(without.cost.timed);
  EXPECT_EQ(without.cost.fragment_spirv, -1);
  ASSERT_EQ(with.terms.size(), without.terms.size());
  for (size_t i = 0; i < with.terms.size(); ++i) {
    EXPECT_EQ(with.terms[i].status, without.terms[i].status) << with.terms[i].id;
    EXPECT_EQ(with.terms[i].fit.failed, without.terms[i].fit.failed) << with.terms[i].id;
    EXPECT_EQ(with.terms[i].fit.decidable, without.terms[i].fit.decidable) << with.terms[i].id;
  }
}

TEST(Cost, QuickQualityCountsButDoesNotTime) {
  const auto r = check_reference(true, Quality::Quick);
  if (r.verdict == Verdict::Error) GTEST_SKIP() << r.error;
  EXPECT_FALSE(r.cost.timed);
  EXPECT_FALSE(r.cost.not_timed.empty());
  EXPECT_GT(r.cost.fragment_spirv, 0);
}

}  // namespace
}  // namespace fiatlux::check
