// When glslang rejects a pair, the check asks the GL driver too, so that a student whose own
// driver compiled the shader learns why fiatlux does not (check.cc, driver_second_opinion).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "check/check.h"

namespace fiatlux::check {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Opinion {
  CheckResult result;
  bool accepts = false, rejects = false;
};

Opinion ask(const std::string& fragment_text, bool second_opinion = true,
            gl::BackendKind backend = gl::BackendKind::Auto) {
  const std::string dir = std::string(FIATLUX_SOURCE_DIR) + "/shaders/reference/";
  auto spec = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  EXPECT_TRUE(spec.ok());
  CheckOptions o;
  o.quality = Quality::Quick;
  o.driver_second_opinion = second_opinion;
  o.backend = backend;
  Opinion out;
  out.result = run_check(*spec, SourceFile{dir + "shader.vert", read(dir + "shader.vert")},
                         SourceFile{dir + "shader.frag", fragment_text}, o);
  for (const auto& n : out.result.notes) {
    out.accepts |= n.find("glslang rejects the pair but the GL driver") != std::string::npos;
    out.rejects |= n.find("rejects the pair too") != std::string::npos;
  }
  return out;
}

std::string reference_frag() {
  return read(std::string(FIATLUX_SOURCE_DIR) + "/shaders/reference/shader.frag");
}

bool have_driver() {
  auto b = gl::RenderBackend::create(gl::BackendKind::Auto);
  return b.ok();
}

TEST(DriverOpinion, ASyntaxErrorIsRejectedByBoth) {
  if (!have_driver()) GTEST_SKIP() << "no GL driver";
  std::string f = reference_frag();
  f.replace(f.find("vec3 result = vec3(0.0);"), 24, "vec3 result = vec3(0.0)");  // no ';'
  const auto o = ask(f);
  EXPECT_EQ(o.result.verdict, Verdict::Fail);
  EXPECT_TRUE(o.rejects);
  EXPECT_FALSE(o.accepts);
  // glslang's errors point at the line; the driver's repeat them and stay out of the report.
  EXPECT_EQ(o.result.driver.errors(), 0);
  EXPECT_GT(o.result.lint.errors(), 0);
}

TEST(DriverOpinion, WhatOnlyGlslangRejectsIsSaid) {
  if (!have_driver()) GTEST_SKIP() << "no GL driver";
  // `binding` needs GLSL 4.20 or ARB_shading_language_420pack; glslang holds #version 330 to it.
  std::string f = reference_frag();
  f.replace(f.find("out vec4 color;"), 15,
            "out vec4 color;\nlayout(binding = 0) uniform sampler2D unusedMap;");
  const auto o = ask(f);
  EXPECT_EQ(o.result.verdict, Verdict::Fail);
  EXPECT_GT(o.result.lint.errors(), 0);
  // Exactly one opinion, whichever the driver holds; printed so the run shows which.
  EXPECT_NE(o.accepts, o.rejects);
  std::printf("driver on `binding` under #version 330: %s\n", o.accepts ? "accepts" : "rejects");
}

TEST(DriverOpinion, NotAskedForLintErrorsThatCompile) {
  // A misnamed uniform compiles in glslang: nothing to ask the driver about, nothing said.
  std::string f = reference_frag();
  for (std::size_t at; (at = f.find("pointLight")) != std::string::npos;)
    f.replace(at, 10, "pointLite");
  const auto o = ask(f);
  EXPECT_GT(o.result.lint.errors(), 0);
  EXPECT_EQ(o.result.verdict, Verdict::Fail);
  EXPECT_FALSE(o.accepts);
  EXPECT_FALSE(o.rejects);
  // And switched off, never asked.
  std::string g = reference_frag();
  g.replace(g.find("vec3 result = vec3(0.0);"), 24, "vec3 result = vec3(0.0)");
  const auto off = ask(g, false);
  EXPECT_FALSE(off.accepts || off.rejects);
}

// The branch a lenient driver takes, on the stub backend (which accepts every program).
TEST(DriverOpinion, ADriverThatAcceptsIsNamedWithTheAdvice) {
  std::string f = reference_frag();
  f.replace(f.find("vec3 result = vec3(0.0);"), 24, "vec3 result = vec3(0.0)");
  const auto o = ask(f, true, gl::BackendKind::Stub);
  EXPECT_EQ(o.result.verdict, Verdict::Fail);  // glslang's errors still decide
  EXPECT_TRUE(o.accepts);
  EXPECT_FALSE(o.rejects);
  bool advice = false;
  for (const auto& n : o.result.notes)
    advice |= n.find("fix the errors above") != std::string::npos;
  EXPECT_TRUE(advice);
}

}  // namespace
}  // namespace fiatlux::check
