// DrawCall::timed_repeats: the timed repeats of a draw (the shader's informative cost).
#include <gtest/gtest.h>

#include "gl/stub_backend.h"
#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::BackendTest;

constexpr const char* kVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
void main() { gl_Position = vec4(pos, 1.0); }
)";
// Enough work per pixel that a draw of 128x128 takes measurable time.
constexpr const char* kFs = R"(#version 330 core
uniform float k;
out vec4 o;
void main() {
  float s = 0.0;
  for (int i = 0; i < 64; ++i) s += sin(gl_FragCoord.x * k + float(i));
  o = vec4(s, gl_FragCoord.xy, 1.0);
}
)";

class GlTiming : public BackendTest {};

DrawCall quad(ProgramId id) {
  DrawCall call;
  call.program = id;
  call.primitive = Primitive::Triangles;
  call.width = call.height = 128;
  call.vertex_count = 6;
  call.inputs = {VertexInput{0, 3, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0}}};
  call.depth_test = true;
  return call;
}

TEST_P(GlTiming, RepeatsAreTimedAndChangeNothingReadBack) {
  const ProgramBuild& b = program("timing", {"t.vert", kVs, "t.frag", kFs, {}});
  ASSERT_TRUE(b.ok);
  ASSERT_TRUE(backend_->set_uniform(b.id, "k", testing_util::floats(ValueType::Float, {0.01f})));
  DrawCall call = quad(b.id);
  auto plain = backend_->draw(call);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(plain->timing.repeats, 0);  // not asked

  call.timed_repeats = 4;
  auto timed = backend_->draw(call);
  ASSERT_TRUE(timed.ok()) << timed.error().message;
  EXPECT_EQ(timed->timing.repeats, 4);
  EXPECT_GT(timed->timing.wall_ms, 0.0);
  EXPECT_LT(timed->timing.wall_ms, 10000.0);
  EXPECT_TRUE(testing_util::same_floats(plain->attachments.at(0), timed->attachments.at(0)));

  // A draw after timed ones still starts from the cleared framebuffer and reads back the same.
  call.timed_repeats = 0;
  auto after = backend_->draw(call);
  ASSERT_TRUE(after.ok());
  EXPECT_TRUE(testing_util::same_floats(plain->attachments.at(0), after->attachments.at(0)));
}

INSTANTIATE_TEST_SUITE_P(Backends, GlTiming,
                         ::testing::Values(BackendKind::Egl, BackendKind::OSMesa),
                         testing_util::kind_param_name);

TEST(GlTimingStub, TheStubTimesNothing) {
  auto b = RenderBackend::create(BackendKind::Stub);
  ASSERT_TRUE(b.ok());
  auto build = (*b)->build_program({"t.vert", kVs, "t.frag", kFs, {}});
  ASSERT_TRUE(build.ok);
  DrawCall call = quad(build.id);
  call.primitive = Primitive::Points;  // the stub rasterises points only
  call.depth_test = false;
  call.timed_repeats = 3;
  auto r = (*b)->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->timing.repeats, 0);
}

}  // namespace
}  // namespace fiatlux::gl
