// Context creation and info, program build failures, triangles with indices and depth.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::BackendTest;

constexpr const char* kGoodVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 color;
flat out vec3 v_color;
void main() {
  gl_Position = vec4(pos, 1.0);
  v_color = color;
}
)";

constexpr const char* kGoodFs = R"(#version 330 core
flat in vec3 v_color;
out vec4 o;
void main() { o = vec4(v_color, 1.0); }
)";

ProgramSource source(const char* vs, const char* fs, std::vector<std::string> feedback = {}) {
  ProgramSource s;
  s.vertex_path = "test.vert";
  s.vertex_text = vs;
  s.fragment_path = "test.frag";
  s.fragment_text = fs;
  s.feedback_varyings = std::move(feedback);
  return s;
}

class GlContext : public BackendTest {};

TEST_P(GlContext, InfoStringsAreFilledAndNameTheBackend) {
  const RendererInfo& info = backend_->info();
  EXPECT_EQ(info.backend, backend_kind_name(GetParam()));
  EXPECT_FALSE(info.vendor.empty());
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_FALSE(info.version.empty());
  EXPECT_EQ(info.device.empty(), GetParam() != BackendKind::EglDevice) << info.device;
  RecordProperty("renderer", info.renderer + " / " + info.version);
}

// Two overlapping quads, the near one (red, left half) drawn first: with depth test it stays in
// front of the far one (green, rows below y = 0.5); without, the far one covers it. The top rows
// hold the sentinel clear colour.
TEST_P(GlContext, IndexedTrianglesWithAndWithoutDepthTest) {
  const ProgramBuild& b = program("triangles", source(kGoodVs, kGoodFs));
  ASSERT_TRUE(b.ok);
  DrawCall call;
  call.program = b.id;
  call.primitive = Primitive::Triangles;
  call.width = call.height = 16;
  call.vertex_count = 8;
  call.inputs = {
      VertexInput{0, 3, {-1, -1, 0.5f,  1, -1, 0.5f,  1, 0.5f, 0.5f,  -1, 0.5f, 0.5f,     // far
                         -1, -1, -0.5f, 0, -1, -0.5f, 0, 1,    -0.5f, -1, 1,    -0.5f}},  // near
      VertexInput{1, 3, {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0}},
  };
  call.indices = {4, 5, 6, 4, 6, 7, 0, 1, 2, 0, 2, 3};
  call.clear_color = {-1, -1, -1, -1};
  auto pixel = [](const Readback& r, int x, int y) {
    const float* p = &r.attachments[0][(static_cast<size_t>(y) * 16 + static_cast<size_t>(x)) * 4];
    return std::vector<float>(p, p + 4);
  };
  const std::vector<float> red = {1, 0, 0, 1}, green = {0, 1, 0, 1}, clear = {-1, -1, -1, -1};

  call.depth_test = true;
  Expected<Readback> r = backend_->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(pixel(*r, 3, 4), red);      // near quad in front
  EXPECT_EQ(pixel(*r, 12, 4), green);   // only the far quad
  EXPECT_EQ(pixel(*r, 3, 14), red);     // near quad above the far one
  EXPECT_EQ(pixel(*r, 12, 14), clear);  // nothing there

  call.depth_test = false;
  r = backend_->draw(call);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(pixel(*r, 3, 4), green);  // drawn last, no depth test
  EXPECT_EQ(pixel(*r, 3, 14), red);
}

TEST_P(GlContext, CompileErrorGivesTheDriverLogAndNoProgram) {
  ProgramBuild b = backend_->build_program(
      source("#version 330 core\nvoid main() { gl_Position = vec4(1.0) + ; }\n", kGoodFs));
  EXPECT_FALSE(b.ok);
  EXPECT_FALSE(b.vertex_compiled);
  EXPECT_TRUE(b.fragment_compiled) << b.fragment_log;
  EXPECT_FALSE(b.vertex_log.empty());
  EXPECT_EQ(b.id, -1);
  // Garbage, an empty shader and embedded NULs are logs too, not crashes.
  ProgramSource garbage = source("", "");
  garbage.fragment_text = std::string("\0\xff garbage", 10);
  b = backend_->build_program(garbage);
  EXPECT_FALSE(b.ok);
  EXPECT_FALSE(b.vertex_log.empty() && b.fragment_log.empty());
}

TEST_P(GlContext, LinkErrorGivesTheLinkLog) {
  // Mesa links a fragment input no vertex output writes (it reads undefined values), but not a
  // varying whose type differs between the stages.
  constexpr const char* kFs = R"(#version 330 core
flat in vec4 v_color;
out vec4 o;
void main() { o = v_color; }
)";
  ProgramBuild b = backend_->build_program(source(kGoodVs, kFs));
  EXPECT_TRUE(b.vertex_compiled && b.fragment_compiled);
  EXPECT_FALSE(b.ok);
  EXPECT_FALSE(b.link_log.empty());
}

TEST_P(GlContext, MissingFeedbackVaryingRelinksWithoutFeedback) {
  ProgramBuild b =
      backend_->build_program(source(kGoodVs, kGoodFs, {"gl_Position", "no_such_output"}));
  ASSERT_TRUE(b.ok) << b.link_log;
  EXPECT_TRUE(b.feedback_dropped);
  EXPECT_TRUE(b.feedback_components.empty());
  EXPECT_NE(b.link_log.find("no_such_output"), std::string::npos) << b.link_log;
  DrawCall call;
  call.program = b.id;
  call.width = call.height = 1;
  call.vertex_count = 1;
  call.inputs = {VertexInput{0, 3, {0, 0, 0}}};
  call.capture_feedback = true;
  EXPECT_FALSE(backend_->draw(call).ok());
}

TEST_P(GlContext, BadDrawCallsAreErrors) {
  DrawCall call;
  call.program = 12345;
  call.width = call.height = 4;
  EXPECT_EQ(backend_->draw(call).error().kind, ErrorKind::Internal);
  const ProgramBuild& b = program("triangles", source(kGoodVs, kGoodFs));
  ASSERT_TRUE(b.ok);
  call.program = b.id;
  call.primitive = Primitive::Triangles;
  call.vertex_count = 3;
  call.inputs = {VertexInput{0, 3, {0, 0, 0}}};  // too little data for 3 vertices
  EXPECT_FALSE(backend_->draw(call).ok());
  call.inputs = {VertexInput{0, 3, std::vector<float>(9, 0.0f)}};
  call.indices = {0, 1, 3};  // out of range
  EXPECT_FALSE(backend_->draw(call).ok());
  call.indices = {0, 1, 2};
  call.width = 0;
  EXPECT_FALSE(backend_->draw(call).ok());
}

INSTANTIATE_TEST_SUITE_P(Backends, GlContext,
                         ::testing::Values(BackendKind::Egl, BackendKind::EglDevice,
                                           BackendKind::OSMesa),
                         testing_util::kind_param_name);

TEST(GlCreate, AutoReportsWhichBackendItGot) {
  Expected<std::unique_ptr<RenderBackend>> b = RenderBackend::create(BackendKind::Auto);
  if (!b) {
    EXPECT_EQ(b.error().kind, ErrorKind::Unavailable);
    // Both reasons are given.
    EXPECT_NE(b.error().message.find("EGL"), std::string::npos) << b.error().message;
    EXPECT_NE(b.error().message.find("OSMesa"), std::string::npos) << b.error().message;
    GTEST_SKIP() << b.error().message;
  }
  // The shader-cache policy the CLI sets unless the user chose one, set here by the tests' own
  // setup (tests/unit/driver_environment.cc, gl/environment.h): create() sets nothing.
  if (!std::getenv("MESA_SHADER_CACHE_DIR") && !std::getenv("MESA_GLSL_CACHE_DIR") &&
      !std::getenv("MESA_GLSL_CACHE_DISABLE")) {
    EXPECT_NE(std::getenv("MESA_SHADER_CACHE_DISABLE"), nullptr);
  }
  const std::string got = (*b)->info().backend;
  EXPECT_TRUE(got == "egl" || got == "osmesa") << got;
  RecordProperty("auto_backend", got);
  std::cout << "auto chose " << got << ": " << (*b)->info().renderer << "\n";
}

// Two contexts on the same EGL display, and an OSMesa one, come and go while the shared EGL
// backend keeps working: the display is not terminated under it, and it is made current again.
TEST(GlCreate, DestroyingOtherBackendsLeavesOneWorking) {
  auto& shared = testing_util::shared_backend(BackendKind::Egl);
  if (!shared.backend) GTEST_SKIP() << shared.backend.error().message;
  DrawCall call;
  call.primitive = Primitive::Triangles;
  call.width = call.height = 2;
  call.vertex_count = 3;
  call.inputs = {VertexInput{0, 3, {-1, -1, 0, 3, -1, 0, -1, 3, 0}},
                 VertexInput{1, 3, {0.25f, 0.5f, 0.75f, 0.25f, 0.5f, 0.75f, 0.25f, 0.5f, 0.75f}}};
  auto draw_with = [&](RenderBackend& b, ProgramId id) {
    call.program = id;
    Expected<Readback> r = b.draw(call);
    EXPECT_TRUE(r.ok()) << b.info().backend << ": " << r.error().message;
    return r.ok() ? r->attachments[0] : std::vector<float>{};
  };
  RenderBackend& kept = **shared.backend;
  ProgramBuild kept_program = kept.build_program(source(kGoodVs, kGoodFs));
  ASSERT_TRUE(kept_program.ok);
  const std::vector<float> before = draw_with(kept, kept_program.id);
  ASSERT_EQ(before.size(), 16u);
  EXPECT_EQ(before[0], 0.25f);
  for (BackendKind kind : {BackendKind::Egl, BackendKind::OSMesa}) {
    Expected<std::unique_ptr<RenderBackend>> other = RenderBackend::create(kind);
    if (!other) continue;
    ProgramBuild p = (*other)->build_program(source(kGoodVs, kGoodFs));
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(draw_with(**other, p.id), before);
    EXPECT_EQ(draw_with(kept, kept_program.id), before);  // interleaved
  }                                                       // `other` destroyed here
  EXPECT_EQ(draw_with(kept, kept_program.id), before);
}

}  // namespace
}  // namespace fiatlux::gl
