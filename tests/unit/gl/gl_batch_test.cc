// draw_batch: point draws in tiles of one framebuffer give, bit for bit, what each draw gives
// alone — colours, transform feedback, the cleared pixels, a point on a tile's far edge — and a
// uniform the program lacks is reported per draw.
#include <gtest/gtest.h>

#include <vector>

#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::BackendTest;
using testing_util::floats;
using testing_util::pixel_centre_ndc;
using testing_util::same_floats;

constexpr const char* kVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 value;
uniform float u_add;
flat out vec4 v_value;
out vec3 v_twice;
void main() {
  gl_Position = vec4(pos, 1.0);
  v_value = value + vec4(u_add);
  v_twice = value.xyz * 2.0;
}
)";

constexpr const char* kFs = R"(#version 330 core
flat in vec4 v_value;
out vec4 o;
void main() { o = v_value; }
)";

constexpr int kW = 7, kH = 5;  // odd sizes: tiles that do not fall on any alignment

ProgramSource source() {
  ProgramSource s{"batch.vert", kVs, "batch.frag", kFs, {"gl_Position", "v_twice"}};
  return s;
}

// Draw d: every other pixel of the grid, values depending on d, plus a point on each edge of the
// viewport (x_w = 0 or width, y_w = 0 or height), exactly between two pixel centres. Alone, GL
// rasterises it into the pixel inside or into none; in tiles it must do the same and never reach
// the neighbouring tile (which the scissor prevents).
BatchDraw draw_for(ProgramId program, int d) {
  BatchDraw b;
  b.uniforms = {{"u_add", floats(ValueType::Float, {0.25f * static_cast<float>(d)})},
                {"u_absent", floats(ValueType::Float, {1.0f})}};
  DrawCall& c = b.call;
  c.program = program;
  c.primitive = Primitive::Points;
  c.width = kW;
  c.height = kH;
  c.depth_test = true;
  c.capture_feedback = true;
  c.clear_color = {-7.0f, -7.0f, -7.0f, -7.0f};
  VertexInput pos{0, 3, {}}, value{1, 4, {}};
  for (int k = (d % 2); k < kW * kH; k += 2) {
    pos.data.insert(pos.data.end(), {pixel_centre_ndc(k % kW, kW), pixel_centre_ndc(k / kW, kH),
                                     0.1f * static_cast<float>(d) - 0.5f});
    value.data.insert(value.data.end(), {static_cast<float>(k), static_cast<float>(d), -1.5f,
                                         1.0f / static_cast<float>(k + 1)});
  }
  pos.data.insert(pos.data.end(), {1.0f, pixel_centre_ndc(2, kH), 0.0f});   // right edge
  pos.data.insert(pos.data.end(), {pixel_centre_ndc(3, kW), 1.0f, 0.0f});   // top edge
  pos.data.insert(pos.data.end(), {-1.0f, pixel_centre_ndc(1, kH), 0.0f});  // left edge
  pos.data.insert(pos.data.end(), {pixel_centre_ndc(5, kW), -1.0f, 0.0f});  // bottom edge
  for (int e = 0; e < 4; ++e) value.data.insert(value.data.end(), {99.0f, 99.0f, 99.0f, 99.0f});
  c.vertex_count = pos.data.size() / 3;
  c.inputs = {pos, value};
  return b;
}

class GlBatch : public BackendTest {};

TEST_P(GlBatch, TilesGiveWhatEachDrawGivesAlone) {
  const ProgramBuild& b = program("batch", source());
  ASSERT_TRUE(b.ok);
  std::vector<BatchDraw> draws;
  for (int d = 0; d < 5; ++d) draws.push_back(draw_for(b.id, d));
  draws[3].call.vertex_count = 0;  // an empty draw: its tile stays cleared
  draws[3].call.inputs.clear();

  auto alone = backend_->draw_batch(draws, /*tiles=*/false);
  ASSERT_TRUE(alone.ok()) << alone.error().message;
  auto tiled = backend_->draw_batch(draws, /*tiles=*/true);
  ASSERT_TRUE(tiled.ok()) << tiled.error().message;
  ASSERT_EQ(alone->size(), draws.size());
  ASSERT_EQ(tiled->size(), draws.size());
  for (size_t d = 0; d < draws.size(); ++d) {
    const Readback& a = (*alone)[d].readback;
    const Readback& t = (*tiled)[d].readback;
    EXPECT_EQ(t.width, kW);
    EXPECT_EQ(t.height, kH);
    ASSERT_EQ(t.attachments.size(), 1u);
    EXPECT_TRUE(same_floats(a.attachments[0], t.attachments[0])) << "draw " << d;
    EXPECT_TRUE(same_floats(a.feedback, t.feedback)) << "draw " << d;
    EXPECT_EQ((*tiled)[d].unset, std::vector<std::string>{"u_absent"});
    // Away from the edge points' pixels: drawn where drawn, cleared between.
    for (size_t i = 0; i < t.attachments[0].size(); i += 4) {
      const int k = static_cast<int>(i / 4);
      if (k == 2 * kW + kW - 1 || k == (kH - 1) * kW + 3 || k == kW || k == 5) continue;
      if (d == 3 || k % 2 != static_cast<int>(d % 2))
        EXPECT_EQ(t.attachments[0][i], -7.0f) << "draw " << d << " pixel " << k;
      else EXPECT_EQ(t.attachments[0][i], static_cast<float>(k) + 0.25f * static_cast<float>(d));
    }
  }
  EXPECT_TRUE((*tiled)[3].readback.feedback.empty());
}

// Draws too big to share a round (more points than one round takes) go one round each, with the
// same results.
TEST_P(GlBatch, DrawsOfManyPointsTakeSeveralRounds) {
  const ProgramBuild& b = program("batch", source());
  ASSERT_TRUE(b.ok);
  std::vector<BatchDraw> draws;
  for (int d = 0; d < 3; ++d) {
    BatchDraw one = draw_for(b.id, d);
    // The same points 300 times over (about 6000 a draw; a round takes at most 16384).
    for (auto& in : one.call.inputs) {
      const auto once = in.data;
      for (int r = 1; r < 300; ++r) in.data.insert(in.data.end(), once.begin(), once.end());
    }
    one.call.vertex_count *= 300;
    draws.push_back(std::move(one));
  }
  auto alone = backend_->draw_batch(draws, /*tiles=*/false);
  auto tiled = backend_->draw_batch(draws, /*tiles=*/true);
  ASSERT_TRUE(alone.ok()) << alone.error().message;
  ASSERT_TRUE(tiled.ok()) << tiled.error().message;
  for (size_t d = 0; d < draws.size(); ++d) {
    EXPECT_TRUE(
        same_floats((*alone)[d].readback.attachments[0], (*tiled)[d].readback.attachments[0]))
        << "draw " << d;
    EXPECT_TRUE(same_floats((*alone)[d].readback.feedback, (*tiled)[d].readback.feedback)) << d;
    EXPECT_EQ((*tiled)[d].readback.feedback.size(), draws[d].call.vertex_count * 7) << d;
  }
}

TEST_P(GlBatch, AnInvalidDrawNamesItsIndexAndDrawsNothing) {
  const ProgramBuild& b = program("batch", source());
  ASSERT_TRUE(b.ok);
  std::vector<BatchDraw> draws = {draw_for(b.id, 0), draw_for(b.id, 1), draw_for(b.id, 2)};
  draws[1].call.inputs[0].data.resize(3);  // fewer positions than vertices
  size_t failed = 99;
  auto r = backend_->draw_batch(draws, /*tiles=*/true, &failed);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(failed, 1u);
  EXPECT_NE(r.error().message.find("draw 2 of 3"), std::string::npos) << r.error().message;
}

INSTANTIATE_TEST_SUITE_P(Backends, GlBatch,
                         ::testing::Values(BackendKind::Egl, BackendKind::OSMesa),
                         testing_util::kind_param_name);

}  // namespace
}  // namespace fiatlux::gl
