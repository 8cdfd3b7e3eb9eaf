// A compatibility-profile context's fixed-function lights, material and light model, set through
// set_uniform under the legacy built-ins' names (gl_fixed_function.cc) and read back from a legacy
// GLSL shader: the values arrive as sent, a light's position untouched by the modelview matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::floats;

constexpr const char* kVs = R"(#version 120
void main() { gl_Position = gl_Vertex; }
)";

constexpr const char* kFs = R"(#version 120
void main() {
  gl_FragData[0] = gl_LightSource[0].diffuse;
  gl_FragData[1] = gl_LightSource[0].position;
  gl_FragData[2] = vec4(gl_FrontMaterial.shininess, gl_LightSource[0].spotCosCutoff,
                        gl_LightSource[0].quadraticAttenuation, gl_LightModel.ambient.g);
  gl_FragData[3] = vec4(gl_LightSource[0].spotDirection, gl_FrontLightProduct[0].diffuse.r);
}
)";

class FixedFunction : public ::testing::TestWithParam<BackendKind> {
 protected:
  void SetUp() override {
    auto made = RenderBackend::create(GetParam(), ContextApi::Compatibility);
    if (!made) GTEST_SKIP() << made.error().message;
    backend_ = std::move(*made);
    ProgramSource s{"ff.vert", kVs, "ff.frag", kFs, {}};
    build_ = backend_->build_program(s);
    ASSERT_TRUE(build_.ok) << build_.vertex_log << build_.fragment_log << build_.link_log;
  }

  std::vector<std::vector<float>> draw() {
    DrawCall call;
    call.program = build_.id;
    call.width = call.height = 1;
    call.color_attachments = 4;
    VertexInput pos;
    pos.fixed = FixedArray::Vertex;
    pos.data = {0.0f, 0.0f, 0.0f};
    call.inputs = {pos};
    call.vertex_count = 1;
    auto r = backend_->draw(call);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? r->attachments : std::vector<std::vector<float>>{};
  }

  bool set(const char* name, UniformValue v) { return backend_->set_uniform(build_.id, name, v); }

  std::unique_ptr<RenderBackend> backend_;
  ProgramBuild build_;
};

TEST_P(FixedFunction, LightMaterialAndModelReachTheShaderAsSent) {
  // A modelview that moves everything: the light's position and direction must not follow it.
  std::vector<float> translate(16, 0.0f);
  for (int i = 0; i < 4; ++i) translate[static_cast<size_t>(i * 5)] = 1.0f;
  translate[12] = 5.0f, translate[13] = -3.0f;
  ASSERT_TRUE(set("gl_ModelViewMatrix", floats(ValueType::Mat4, translate)));
  ASSERT_TRUE(
      set("gl_LightSource[0].diffuse", floats(ValueType::Vec4, {0.25f, 0.5f, 0.75f, 1.0f})));
  ASSERT_TRUE(
      set("gl_LightSource[0].position", floats(ValueType::Vec4, {1.5f, -2.0f, 3.0f, 1.0f})));
  ASSERT_TRUE(set("gl_LightSource[0].spotDirection", floats(ValueType::Vec3, {0.0f, 0.6f, -0.8f})));
  ASSERT_TRUE(set("gl_LightSource[0].spotCosCutoff", floats(ValueType::Float, {0.875f})));
  ASSERT_TRUE(set("gl_LightSource[0].quadraticAttenuation", floats(ValueType::Float, {0.125f})));
  ASSERT_TRUE(set("gl_FrontMaterial.shininess", floats(ValueType::Float, {64.0f})));
  ASSERT_TRUE(set("gl_FrontMaterial.diffuse", floats(ValueType::Vec4, {0.5f, 0.5f, 0.5f, 1.0f})));
  ASSERT_TRUE(set("gl_LightModel.ambient", floats(ValueType::Vec4, {0.0f, 0.375f, 0.0f, 1.0f})));
  const auto a = draw();
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(std::vector<float>(a[0].begin(), a[0].begin() + 4),
            (std::vector<float>{0.25f, 0.5f, 0.75f, 1.0f}));
  EXPECT_EQ(std::vector<float>(a[1].begin(), a[1].begin() + 4),
            (std::vector<float>{1.5f, -2.0f, 3.0f, 1.0f}));
  EXPECT_EQ(a[2][0], 64.0f);
  EXPECT_NEAR(a[2][1], 0.875f, 1e-6f);  // sent as the cosine, kept by GL as its angle
  EXPECT_EQ(a[2][2], 0.125f);
  EXPECT_EQ(a[2][3], 0.375f);
  EXPECT_NEAR(a[3][0], 0.0f, 1e-7f);
  EXPECT_NEAR(a[3][1], 0.6f, 1e-7f);
  EXPECT_NEAR(a[3][2], -0.8f, 1e-7f);
  EXPECT_EQ(a[3][3], 0.125f);  // gl_FrontLightProduct[0].diffuse: material × light
}

TEST_P(FixedFunction, ValuesTheFixedFunctionCannotTakeAreRefused) {
  EXPECT_FALSE(set("gl_FrontMaterial.shininess", floats(ValueType::Float, {1000.0f})));
  EXPECT_FALSE(set("gl_LightSource[0].spotCutoff", floats(ValueType::Float, {120.0f})));
  EXPECT_FALSE(set("gl_LightSource[0].on", floats(ValueType::Float, {1.0f})));
  EXPECT_TRUE(set("gl_LightSource[7].specular", floats(ValueType::Vec3, {1.0f, 1.0f, 1.0f})));
}

TEST(FixedFunctionCore, ACoreContextHasNoFixedFunctionState) {
  auto made = RenderBackend::create(BackendKind::Egl, ContextApi::Core);
  if (!made) GTEST_SKIP() << made.error().message;
  ProgramSource s{"c.vert",
                  "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n",
                  "c.frag",
                  "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
                  {}};
  const ProgramBuild b = (*made)->build_program(s);
  ASSERT_TRUE(b.ok) << b.link_log;
  EXPECT_FALSE((*made)->set_uniform(b.id, "gl_LightSource[0].diffuse",
                                    floats(ValueType::Vec4, {1.0f, 1.0f, 1.0f, 1.0f})));
}

INSTANTIATE_TEST_SUITE_P(Backends, FixedFunction,
                         ::testing::Values(BackendKind::Egl, BackendKind::OSMesa),
                         testing_util::kind_param_name);

}  // namespace
}  // namespace fiatlux::gl
