// The stub backend and the seam's small functions (names, value types); no GL needed.
#include "gl/stub_backend.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gl/backend.h"
#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::floats;
using testing_util::pixel_centre_ndc;

TEST(GlNames, BackendKindsRoundTrip) {
  for (BackendKind k : {BackendKind::Auto, BackendKind::Egl, BackendKind::EglDevice,
                        BackendKind::OSMesa, BackendKind::Stub}) {
    Expected<BackendKind> parsed = parse_backend_kind(backend_kind_name(k));
    ASSERT_TRUE(parsed.ok()) << backend_kind_name(k);
    EXPECT_EQ(*parsed, k);
  }
  EXPECT_STREQ(backend_kind_name(BackendKind::EglDevice), "egl-device");
  EXPECT_STREQ(backend_kind_name(BackendKind::OSMesa), "osmesa");
}

TEST(GlNames, UnknownBackendIsAUsageErrorListingTheValidOnes) {
  Expected<BackendKind> parsed = parse_backend_kind("vulkan");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().kind, ErrorKind::Usage);
  const std::string& m = parsed.error().message;
  EXPECT_NE(m.find("vulkan"), std::string::npos) << m;
  EXPECT_NE(m.find("auto, egl, egl-device, osmesa, stub"), std::string::npos) << m;
  EXPECT_FALSE(parse_backend_kind("EGL").ok());  // case matters, as on the command line
}

TEST(GlNames, ValueTypes) {
  EXPECT_STREQ(value_type_glsl(ValueType::Bool), "bool");
  EXPECT_STREQ(value_type_glsl(ValueType::Vec3), "vec3");
  EXPECT_STREQ(value_type_glsl(ValueType::Mat4), "mat4");
  const std::vector<std::pair<ValueType, int>> components = {
      {ValueType::Bool, 1}, {ValueType::Int, 1},  {ValueType::Float, 1}, {ValueType::Vec2, 2},
      {ValueType::Vec3, 3}, {ValueType::Vec4, 4}, {ValueType::Mat3, 9},  {ValueType::Mat4, 16}};
  for (auto [t, n] : components) EXPECT_EQ(value_type_components(t), n) << value_type_glsl(t);
}

// A StubShader: position from location 0, colour = tint uniform × the vertex's id (location 1).
StubVertex tinted(const StubUniforms& u, const StubAttributes& a) {
  StubVertex v;
  const std::vector<float>& p = a.at(0);
  v.position = {p[0], p[1], p[2], 1.0f};
  auto it = u.find("tint");
  const float tint = it == u.end() ? 1.0f : it->second.f[0];
  v.color = {a.at(1)[0] * tint, 0.0f, 0.0f, 1.0f};
  return v;
}

DrawCall grid_points(ProgramId id, int w, int h) {
  DrawCall call;
  call.program = id;
  call.width = w;
  call.height = h;
  call.vertex_count = static_cast<size_t>(w * h);
  VertexInput pos{0, 3, {}}, number{1, 1, {}};
  for (int k = 0; k < w * h; ++k) {
    pos.data.insert(pos.data.end(), {pixel_centre_ndc(k % w, w), pixel_centre_ndc(k / w, h), 0});
    number.data.push_back(static_cast<float>(k));
  }
  call.inputs = {pos, number};
  return call;
}

TEST(GlStub, PointsLandOnTheirPixelAndUniformsReachTheShader) {
  auto stub = make_stub_backend(tinted);
  ProgramBuild b = stub->build_program({});
  ASSERT_TRUE(b.ok);
  EXPECT_TRUE(stub->set_uniform(b.id, "tint", floats(ValueType::Float, {2.0f})));
  DrawCall call = grid_points(b.id, 8, 4);
  call.color_attachments = 2;
  Expected<Readback> r = stub->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->attachments.size(), 2u);
  for (size_t k = 0; k < 32; ++k) {
    EXPECT_EQ(r->attachments[0][k * 4], 2.0f * static_cast<float>(k)) << k;
    EXPECT_EQ(r->attachments[1][k * 4], 2.0f * static_cast<float>(k)) << k;
  }
}

TEST(GlStub, ClippedAndEdgePointsAreNotDrawn) {
  auto stub = make_stub_backend(tinted);
  ProgramBuild b = stub->build_program({});
  DrawCall call = grid_points(b.id, 4, 4);
  call.vertex_count = 3;
  call.inputs[0].data = {1.0f, 0.0f, 0.0f, -1.0f, -1.0f, 0.0f, 0.0f, 0.0f, 2.0f};
  call.clear_color = {-1, -1, -1, -1};
  Expected<Readback> r = stub->draw(call);
  ASSERT_TRUE(r.ok());
  // x = 1 is on the right edge (no pixel), z = 2 is clipped; only (-1, -1) lands, on pixel 0.
  EXPECT_EQ(r->attachments[0][0], 1.0f);
  int written = 0;
  for (size_t p = 0; p < 16; ++p) written += r->attachments[0][p * 4] != -1.0f;
  EXPECT_EQ(written, 1);
}

TEST(GlStub, AbsentUniformsAreRefusedAndNotStored) {
  StubOptions options;
  options.absent_uniforms = {"tint"};
  auto stub = make_stub_backend(tinted, options);
  ProgramBuild b = stub->build_program({});
  EXPECT_FALSE(stub->set_uniform(b.id, "tint", floats(ValueType::Float, {5.0f})));
  EXPECT_FALSE(stub->set_uniform(b.id + 1, "other", floats(ValueType::Float, {5.0f})));
  Expected<Readback> r = stub->draw(grid_points(b.id, 2, 1));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->attachments[0][4], 1.0f);  // tint stayed at its default 1
}

TEST(GlStub, FeedbackGivesPositionThenColour) {
  auto stub = make_stub_backend(tinted);
  ProgramSource s;
  s.feedback_varyings = {"gl_Position", "fragColor"};
  ProgramBuild b = stub->build_program(s);
  EXPECT_EQ(b.feedback_components, (std::vector<int>{4, 4}));
  DrawCall call = grid_points(b.id, 2, 1);
  call.capture_feedback = true;
  Expected<Readback> r = stub->draw(call);
  ASSERT_TRUE(r.ok());
  const std::vector<float> expected = {-0.5f, 0, 0, 1, 0, 0, 0, 1, 0.5f, 0, 0, 1, 1, 0, 0, 1};
  EXPECT_EQ(r->feedback, expected);
}

TEST(GlStub, TrianglesAreUnavailable) {
  auto stub = make_stub_backend(tinted);
  ProgramBuild b = stub->build_program({});
  DrawCall call = grid_points(b.id, 2, 2);
  call.primitive = Primitive::Triangles;
  Expected<Readback> r = stub->draw(call);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Unavailable);
}

TEST(GlStub, CreateStubUsesThePositionAsColour) {
  Expected<std::unique_ptr<RenderBackend>> stub = RenderBackend::create(BackendKind::Stub);
  ASSERT_TRUE(stub.ok());
  EXPECT_EQ((*stub)->info().backend, "stub");
  ProgramBuild b = (*stub)->build_program({});
  DrawCall call = grid_points(b.id, 2, 2);
  Expected<Readback> r = (*stub)->draw(call);
  ASSERT_TRUE(r.ok());
  const std::vector<float> px3(r->attachments[0].begin() + 12, r->attachments[0].end());
  EXPECT_EQ(px3, (std::vector<float>{0.5f, 0.5f, 0.0f, 1.0f}));
}

}  // namespace
}  // namespace fiatlux::gl
