// Points at pixel centres: placement, exact values (NaN, ±Inf, -0.0, > 1, negative), MRT,
// transform feedback, and agreement between EGL and OSMesa.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::BackendTest;
using testing_util::floats;
using testing_util::pixel_centre_ndc;
using testing_util::same_float;
using testing_util::same_floats;

// u_zero is 0 at run time, so Mesa cannot fold 1/u_zero and friends at compile time.
constexpr const char* kPointsVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 value;
uniform float u_zero;
flat out vec4 v_value;
flat out vec4 v_special;
out vec3 v_twice;
void main() {
  gl_Position = vec4(pos, 1.0);
  v_value = value;
  v_twice = value.xyz * 2.0;
  v_special = vec4(value.w * 3.0 - 1.0, 1.0 / u_zero, u_zero / u_zero, -u_zero);
}
)";

constexpr const char* kPointsFs = R"(#version 330 core
flat in vec4 v_value;
flat in vec4 v_special;
layout(location = 0) out vec4 o_value;
layout(location = 1) out vec4 o_special;
void main() {
  o_value = v_value;
  o_special = v_special;
}
)";

constexpr int kW = 16, kH = 12;  // not square: catches swapped rows and columns

ProgramSource points_source() {
  ProgramSource s;
  s.vertex_path = "points.vert";
  s.vertex_text = kPointsVs;
  s.fragment_path = "points.frag";
  s.fragment_text = kPointsFs;
  s.feedback_varyings = {"gl_Position", "v_twice"};
  return s;
}

// value.y cycles through these; they must pass through a flat varying and readback unchanged.
const std::vector<float>& specials() {
  static const std::vector<float> v = {std::numeric_limits<float>::quiet_NaN(),
                                       std::numeric_limits<float>::infinity(),
                                       -std::numeric_limits<float>::infinity(),
                                       -0.0f,
                                       0.0f,
                                       1e30f,
                                       -1e-30f,
                                       2.5f};
  return v;
}

// Vertex k (pixel k % kW, k / kW): value = (k, special, -(k / 4 + 1), 1.1 + k / 100).
DrawCall points_call(ProgramId program) {
  DrawCall call;
  call.program = program;
  call.primitive = Primitive::Points;
  call.width = kW;
  call.height = kH;
  call.color_attachments = 2;
  call.vertex_count = static_cast<size_t>(kW * kH);
  VertexInput pos{0, 3, {}}, value{1, 4, {}};
  for (int k = 0; k < kW * kH; ++k) {
    pos.data.insert(pos.data.end(),
                    {pixel_centre_ndc(k % kW, kW), pixel_centre_ndc(k / kW, kH), 0.0f});
    value.data.insert(
        value.data.end(),
        {static_cast<float>(k), specials()[static_cast<size_t>(k) % 8],
         -(static_cast<float>(k) / 4.0f + 1.0f), 1.1f + static_cast<float>(k) / 100.0f});
  }
  call.inputs = {pos, value};
  return call;
}

class GlPoints : public BackendTest {
 protected:
  ProgramId points_program() {
    const ProgramBuild& b = program("points", points_source());
    if (b.ok) {
      EXPECT_TRUE(backend_->set_uniform(b.id, "u_zero", floats(ValueType::Float, {0.0f})));
    }
    return b.id;
  }
};

TEST_P(GlPoints, EveryPointLandsOnItsPixelWithExactValues) {
  ProgramId id = points_program();
  ASSERT_GE(id, 0);
  DrawCall call = points_call(id);
  Expected<Readback> r = backend_->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->width, kW);
  ASSERT_EQ(r->height, kH);
  ASSERT_EQ(r->attachments.size(), 2u);
  const std::vector<float>& values = call.inputs[1].data;
  int misses = 0;
  for (int k = 0; k < kW * kH; ++k) {
    const size_t p = static_cast<size_t>(k) * 4;  // row k / kW from the bottom, as GL orders it
    const float* got = &r->attachments[0][p];
    // Component 0 is the vertex number: a point on the wrong pixel shows here first.
    if (got[0] != static_cast<float>(k)) {
      ++misses;
      continue;
    }
    for (size_t c = 0; c < 4; ++c) {
      EXPECT_TRUE(same_float(got[c], values[p + c]))
          << "pixel " << k << " component " << c << ": " << got[c] << " vs " << values[p + c];
    }
  }
  EXPECT_EQ(misses, 0);

  // The second attachment: arithmetic and specials made from a uniform at run time.
  const float* s = &r->attachments[1][4 * 37];
  const float w = values[4 * 37 + 3];
  const float separate = w * 3.0f - 1.0f, fused = std::fma(w, 3.0f, -1.0f);
  EXPECT_TRUE(s[0] == separate || s[0] == fused) << s[0];
  EXPECT_EQ(s[1], std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(s[2])) << s[2];
  EXPECT_EQ(s[3], 0.0f);
  EXPECT_TRUE(std::signbit(s[3])) << "-u_zero should read back as -0.0";
}

TEST_P(GlPoints, UnwrittenPixelsHoldTheClearColour) {
  ProgramId id = points_program();
  ASSERT_GE(id, 0);
  DrawCall call = points_call(id);
  call.vertex_count = 1;  // only pixel 0 written
  call.color_attachments = 1;
  call.clear_color = {-1.0f, 2.0f, -0.0f, 1e30f};
  Expected<Readback> r = backend_->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->attachments.size(), 1u);
  EXPECT_EQ(r->attachments[0][0], 0.0f);  // vertex 0 wrote its number
  const std::vector<float> clear(r->attachments[0].begin() + 4, r->attachments[0].begin() + 8);
  EXPECT_TRUE(same_floats(clear, {-1.0f, 2.0f, -0.0f, 1e30f}));
}

TEST_P(GlPoints, FeedbackCapturesPositionAndVec3WhileStillRasterising) {
  ProgramId id = points_program();
  ASSERT_GE(id, 0);
  const ProgramBuild& b = shared_->programs.at("points");
  EXPECT_EQ(b.feedback_components, (std::vector<int>{4, 3}));
  EXPECT_FALSE(b.feedback_dropped);
  DrawCall call = points_call(id);
  call.capture_feedback = true;
  Expected<Readback> r = backend_->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->feedback.size(), call.vertex_count * 7);
  std::vector<float> expected;
  for (size_t k = 0; k < call.vertex_count; ++k) {
    const float* pos = &call.inputs[0].data[k * 3];
    const float* val = &call.inputs[1].data[k * 4];
    expected.insert(expected.end(),
                    {pos[0], pos[1], pos[2], 1.0f, val[0] * 2.0f, val[1] * 2.0f, val[2] * 2.0f});
  }
  EXPECT_TRUE(same_floats(r->feedback, expected));
  // GL_RASTERIZER_DISCARD stays off: the colour is drawn in the same pass.
  EXPECT_EQ(r->attachments[0][4 * 5], 5.0f);
}

TEST_P(GlPoints, FeedbackFromAProgramWithoutVaryingsIsAnErrorNotACrash) {
  ProgramSource s = points_source();
  s.feedback_varyings.clear();
  const ProgramBuild& b = program("points-no-feedback", s);
  ASSERT_TRUE(b.ok);
  DrawCall call = points_call(b.id);
  call.capture_feedback = true;
  Expected<Readback> r = backend_->draw(call);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("feedback"), std::string::npos) << r.error().message;
}

TEST_P(GlPoints, EmptyDrawOnlyClears) {
  ProgramId id = points_program();
  ASSERT_GE(id, 0);
  DrawCall call = points_call(id);
  call.vertex_count = 0;
  call.capture_feedback = true;
  call.clear_color = {0.5f, 0.5f, 0.5f, 0.5f};
  Expected<Readback> r = backend_->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->feedback.empty());
  EXPECT_EQ(r->attachments[1], std::vector<float>(kW * kH * 4, 0.5f));
}

INSTANTIATE_TEST_SUITE_P(Backends, GlPoints,
                         ::testing::Values(BackendKind::Egl, BackendKind::OSMesa),
                         testing_util::kind_param_name);

// Same draw, both backends alive at once and used alternately: identical bits, and the context
// switching between libEGL and libOSMesa (which share libglapi) sends each call to its context.
TEST(GlAgreement, EglAndOSMesaGiveIdenticalReadback) {
  auto& egl = testing_util::shared_backend(BackendKind::Egl);
  auto& osm = testing_util::shared_backend(BackendKind::OSMesa);
  if (!egl.backend) GTEST_SKIP() << egl.backend.error().message;
  if (!osm.backend) GTEST_SKIP() << osm.backend.error().message;
  std::vector<Readback> results;
  for (auto* shared : {&egl, &osm, &egl, &osm}) {
    RenderBackend& b = **shared->backend;
    auto it = shared->programs.find("points");
    if (it == shared->programs.end()) {
      it = shared->programs.emplace("points", b.build_program(points_source())).first;
    }
    ASSERT_TRUE(it->second.ok) << it->second.link_log;
    ASSERT_TRUE(b.set_uniform(it->second.id, "u_zero", floats(ValueType::Float, {0.0f})));
    DrawCall call = points_call(it->second.id);
    call.capture_feedback = true;
    Expected<Readback> r = b.draw(call);
    ASSERT_TRUE(r.ok()) << b.info().backend << ": " << r.error().message;
    results.push_back(std::move(*r));
  }
  for (size_t i = 1; i < results.size(); ++i) {
    for (size_t a = 0; a < 2; ++a) {
      EXPECT_TRUE(same_floats(results[0].attachments[a], results[i].attachments[a]))
          << "draw " << i << " attachment " << a;
    }
    EXPECT_TRUE(same_floats(results[0].feedback, results[i].feedback)) << "draw " << i;
  }
}

}  // namespace
}  // namespace fiatlux::gl
