// Uniform binding: every ValueType, struct members, arrays of structs and count > 1 reach the
// shader (echoed through transform feedback, which copies floats exactly); misses return false.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gl_test_util.h"

namespace fiatlux::gl {
namespace {

using testing_util::BackendTest;
using testing_util::floats;
using testing_util::ints;
using testing_util::same_floats;

constexpr const char* kEchoVs = R"(#version 330 core
struct Light { vec3 pos; float k; };
struct Dir { bool on; vec3 dir; };
uniform bool u_bool;
uniform int u_int;
uniform float u_float;
uniform vec2 u_vec2;
uniform vec3 u_vec3;
uniform vec4 u_vec4;
uniform mat3 u_mat3;
uniform mat4 u_mat4;
uniform Light lights[2];
uniform Dir dirLight;
uniform float weights[3];
uniform float u_unused;
layout(location = 0) in vec3 pos;
out vec4 e_scalars;
out vec2 e_vec2;
out vec3 e_vec3;
out vec4 e_vec4;
out mat3 e_mat3;
out mat4 e_mat4;
out vec4 e_light;
out vec4 e_weights;
void main() {
  gl_Position = vec4(pos, 1.0);
  e_scalars = vec4(u_bool ? 1.0 : 0.0, float(u_int), u_float, dirLight.on ? 1.0 : 0.0);
  e_vec2 = u_vec2;
  e_vec3 = u_vec3;
  e_vec4 = u_vec4;
  e_mat3 = u_mat3;
  e_mat4 = u_mat4;
  e_light = vec4(lights[1].pos, lights[0].k);
  e_weights = vec4(weights[0], weights[1], weights[2], dirLight.dir.x);
}
)";

constexpr const char* kEchoFs = R"(#version 330 core
out vec4 o;
void main() { o = vec4(1.0); }
)";

class GlUniforms : public BackendTest {
 protected:
  const ProgramBuild& echo() {
    ProgramSource s;
    s.vertex_text = kEchoVs;
    s.fragment_text = kEchoFs;
    s.feedback_varyings = {"gl_Position", "e_scalars", "e_vec2",  "e_vec3",   "e_vec4",
                           "e_mat3",      "e_mat4",    "e_light", "e_weights"};
    return program("echo", s);
  }
  // One point; returns the captured floats after gl_Position.
  std::vector<float> capture(ProgramId id) {
    DrawCall call;
    call.program = id;
    call.width = call.height = 1;
    call.vertex_count = 1;
    call.inputs = {VertexInput{0, 3, {0.0f, 0.0f, 0.0f}}};
    call.capture_feedback = true;
    Expected<Readback> r = backend_->draw(call);
    EXPECT_TRUE(r.ok()) << r.error().message;
    if (!r.ok() || r->feedback.size() < 4) return {};
    return std::vector<float>(r->feedback.begin() + 4, r->feedback.end());
  }
};

TEST_P(GlUniforms, EveryValueTypeRoundTrips) {
  const ProgramBuild& b = echo();
  ASSERT_TRUE(b.ok);
  EXPECT_EQ(b.feedback_components, (std::vector<int>{4, 4, 2, 3, 4, 9, 16, 4, 4}));
  const std::vector<float> m3 = {1.5f, -2.0f, 3.25f, 4e10f, -5e-10f, 6.0f, 7.0f, 8.0f, -9.0f};
  std::vector<float> m4(16);
  for (size_t k = 0; k < 16; ++k) m4[k] = static_cast<float>(k) * 0.1f - 0.7f;
  const ProgramId id = b.id;
  EXPECT_TRUE(backend_->set_uniform(id, "u_bool", ints(ValueType::Bool, {1})));
  EXPECT_TRUE(backend_->set_uniform(id, "u_int", ints(ValueType::Int, {-7})));
  EXPECT_TRUE(backend_->set_uniform(id, "u_float", floats(ValueType::Float, {0.1f})));
  EXPECT_TRUE(backend_->set_uniform(id, "u_vec2", floats(ValueType::Vec2, {-1e30f, 2.0f})));
  EXPECT_TRUE(backend_->set_uniform(id, "u_vec3", floats(ValueType::Vec3, {3.0f, -0.0f, 5.0f})));
  EXPECT_TRUE(
      backend_->set_uniform(id, "u_vec4", floats(ValueType::Vec4, {6.0f, 7.0f, 8.0f, 9.5f})));
  EXPECT_TRUE(backend_->set_uniform(id, "u_mat3", floats(ValueType::Mat3, m3)));
  EXPECT_TRUE(backend_->set_uniform(id, "u_mat4", floats(ValueType::Mat4, m4)));
  EXPECT_TRUE(
      backend_->set_uniform(id, "lights[1].pos", floats(ValueType::Vec3, {0.5f, 0.25f, 0.125f})));
  EXPECT_TRUE(backend_->set_uniform(id, "lights[0].k", floats(ValueType::Float, {42.0f})));
  EXPECT_TRUE(backend_->set_uniform(id, "dirLight.on", ints(ValueType::Bool, {0})));
  EXPECT_TRUE(backend_->set_uniform(id, "dirLight.dir", floats(ValueType::Vec3, {-3.0f, 0, 0})));
  // count > 1: the whole array in one call, through the name of the array.
  EXPECT_TRUE(
      backend_->set_uniform(id, "weights", floats(ValueType::Float, {11.0f, 12.0f, 13.0f}, 3)));

  std::vector<float> expected = {1.0f,  -7.0f, 0.1f, 0.0f, -1e30f, 2.0f, 3.0f,
                                 -0.0f, 5.0f,  6.0f, 7.0f, 8.0f,   9.5f};
  expected.insert(expected.end(), m3.begin(), m3.end());  // column-major in, column-major out
  expected.insert(expected.end(), m4.begin(), m4.end());
  expected.insert(expected.end(), {0.5f, 0.25f, 0.125f, 42.0f, 11.0f, 12.0f, 13.0f, -3.0f});
  EXPECT_TRUE(same_floats(capture(id), expected));

  // Values persist in the program; flip both bools and draw again.
  EXPECT_TRUE(backend_->set_uniform(id, "u_bool", ints(ValueType::Bool, {0})));
  EXPECT_TRUE(backend_->set_uniform(id, "dirLight.on", ints(ValueType::Bool, {5})));  // non-zero
  expected[0] = 0.0f;
  expected[3] = 1.0f;
  EXPECT_TRUE(same_floats(capture(id), expected));
}

TEST_P(GlUniforms, ActiveUniformsAreListedAsTheDriverNamesThem) {
  const ProgramBuild& b = echo();
  ASSERT_TRUE(b.ok);
  auto find = [&](const std::string& name) -> const ActiveUniform* {
    auto it = std::find_if(b.uniforms.begin(), b.uniforms.end(),
                           [&](const ActiveUniform& u) { return u.name == name; });
    return it == b.uniforms.end() ? nullptr : &*it;
  };
  for (const char* name : {"u_bool", "u_mat4", "dirLight.on", "lights[1].pos", "lights[0].k"}) {
    const ActiveUniform* u = find(name);
    ASSERT_NE(u, nullptr) << name;
    EXPECT_GE(u->location, 0) << name;
    EXPECT_NE(u->gl_type, 0u) << name;
  }
  const ActiveUniform* w = find("weights[0]");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->size, 3);
  EXPECT_EQ(find("u_unused"), nullptr);
  ASSERT_EQ(b.attributes.size(), 1u);
  EXPECT_EQ(b.attributes[0].name, "pos");
  EXPECT_EQ(b.attributes[0].location, 0);
}

TEST_P(GlUniforms, MissesAndMismatchesReturnFalse) {
  const ProgramBuild& b = echo();
  ASSERT_TRUE(b.ok);
  EXPECT_FALSE(backend_->set_uniform(b.id, "no_such_uniform", floats(ValueType::Float, {1.0f})));
  EXPECT_FALSE(backend_->set_uniform(b.id, "u_unused", floats(ValueType::Float, {1.0f})));
  EXPECT_FALSE(backend_->set_uniform(b.id, "lights[7].pos", floats(ValueType::Vec3, {1, 2, 3})));
  EXPECT_FALSE(backend_->set_uniform(b.id + 1000, "u_float", floats(ValueType::Float, {1.0f})));
  // The driver rejects a vec4 for a vec3; the call reports it instead of leaving a GL error.
  EXPECT_FALSE(backend_->set_uniform(b.id, "u_vec3", floats(ValueType::Vec4, {1, 2, 3, 4})));
  // Too few numbers for the type.
  EXPECT_FALSE(backend_->set_uniform(b.id, "u_mat3", floats(ValueType::Mat3, {1, 2, 3})));
  // Nothing pending afterwards: a good call still succeeds.
  EXPECT_TRUE(backend_->set_uniform(b.id, "u_float", floats(ValueType::Float, {2.0f})));
}

INSTANTIATE_TEST_SUITE_P(Backends, GlUniforms,
                         ::testing::Values(BackendKind::Egl, BackendKind::OSMesa),
                         testing_util::kind_param_name);

}  // namespace
}  // namespace fiatlux::gl
