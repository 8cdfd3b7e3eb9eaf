// What the host sends for the interfaces of tests/conventions: flat names, a colour shared by
// several quantities sent once, a colour divided by its scale and its "times" uniform, no
// constant, the spec's "set" in the type the driver reports, and the transforms' products.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <map>

#include "harness/harness.h"
#include "probes/catalogue.h"

namespace fiatlux::harness {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

spec::Spec load(const char* dir) {
  auto s = spec::load_spec(kSource + "/tests/conventions/" + dir + "/spec.json");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  return s.ok() ? *s : spec::Spec{};
}

probes::Probe probe_with_lights() {
  probes::Probe p;
  p.scene.material = probes::probe_material(8.0);
  model::DirLight d;
  d.diffuse = d.specular = {0.8, 0.6, 0.4};
  p.scene.dir_lights = {d};
  model::PointLight l;
  l.pos = {1.0, 2.0, 3.0};
  l.ambient = {0.1, 0.1, 0.1};
  l.diffuse = {1.0, 0.5, 0.2};
  l.specular = {0.5, 0.25, 0.1};
  p.scene.point_lights = {l};
  return p;
}

std::multimap<std::string, gl::UniformValue> sent(
    const spec::Spec& s, const probes::Probe& p,
    const std::vector<gl::ActiveUniform>* active = nullptr) {
  std::multimap<std::string, gl::UniformValue> out;
  for (auto& [name, value] : uniforms_for(s, p, active)) out.emplace(name, value);
  return out;
}

TEST(InterfaceUniforms, FlatNamesAreTopLevel) {
  auto u = sent(load("flat"), probe_with_lights());
  for (const char* n : {"ka", "kd", "ks", "shininess", "sunDir", "lightPos", "lightAtten"})
    EXPECT_EQ(u.count(n), 1u) << n;
  EXPECT_FLOAT_EQ(u.find("kd")->second.f[1], 0.70f);
}

TEST(InterfaceUniforms, ASharedColourIsSentOnceDividedByItsTimes) {
  const auto spec = load("shared_color");
  auto u = sent(spec, probe_with_lights());
  ASSERT_EQ(u.count("light.color"), 1u);
  ASSERT_EQ(u.count("sunColor"), 1u);
  ASSERT_EQ(u.count("sunIntensity"), 1u);
  EXPECT_FLOAT_EQ(u.find("sunIntensity")->second.f[0], static_cast<float>(spec::kIntensity));
  EXPECT_FLOAT_EQ(u.find("sunColor")->second.f[0], static_cast<float>(0.8 / spec::kIntensity));
}

TEST(InterfaceUniforms, ConstantsAreNotSentAndScalesDivide) {
  auto u = sent(load("constants"), probe_with_lights());
  EXPECT_EQ(u.count("shininess"), 0u);
  ASSERT_EQ(u.count("lightColor"), 1u);
  ASSERT_EQ(u.count("objectColor"), 1u);
  // The first use of lightColor is the ambient, 0.1 × the uniform.
  EXPECT_FLOAT_EQ(u.find("lightColor")->second.f[0], static_cast<float>(0.1 / 0.1));
}

TEST(InterfaceUniforms, SetIsSentInTheDeclaredType) {
  const auto spec = load("fixed_uniforms");
  std::vector<gl::ActiveUniform> active = {
      {"mode", 0x1404}, {"useLighting", 0x8B56}, {"tint", 0x8B51}};
  auto u = sent(spec, probe_with_lights(), &active);
  ASSERT_EQ(u.count("mode"), 1u);
  EXPECT_EQ(u.find("mode")->second.type, gl::ValueType::Int);
  EXPECT_EQ(u.find("mode")->second.i, std::vector<int>{3});
  EXPECT_EQ(u.find("useLighting")->second.type, gl::ValueType::Bool);
  EXPECT_EQ(u.find("tint")->second.type, gl::ValueType::Vec3);
  // A float uniform the spec wrote as 3 gets a float.
  active[0].gl_type = 0x1406;
  EXPECT_EQ(sent(spec, probe_with_lights(), &active).find("mode")->second.type,
            gl::ValueType::Float);
}

TEST(InterfaceUniforms, TheTransformsProductsComeFromTheProbe) {
  auto p = probe_with_lights();
  p.model_matrix = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 2.0, 4.0));
  auto u = sent(load("transforms"), p);
  ASSERT_EQ(u.count("uMVP"), 1u);
  ASSERT_EQ(u.count("uNormalMatrix"), 1u);
  const auto& n = u.find("uNormalMatrix")->second;
  EXPECT_EQ(n.type, gl::ValueType::Mat3);
  ASSERT_EQ(n.f.size(), 9u);
  EXPECT_FLOAT_EQ(n.f[4], 0.5f);  // inverse transpose of diag(1, 2, 4)
  EXPECT_FLOAT_EQ(n.f[8], 0.25f);
  const glm::dmat4 mvp = p.camera.projection() * p.camera.view() * p.model_matrix;
  EXPECT_FLOAT_EQ(u.find("uMVP")->second.f[5], static_cast<float>(mvp[1][1]));
}

}  // namespace
}  // namespace fiatlux::harness
