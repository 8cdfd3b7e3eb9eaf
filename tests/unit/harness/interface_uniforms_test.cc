// What the host sends for the interfaces of tests/conventions: flat names, a colour shared by
// several quantities sent once, a colour divided by its scale and its "times" uniform, no
// constant, the spec's "set" in the type the driver reports, and the transforms' products.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>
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

TEST(InterfaceUniforms, DeclaredTypesBeyondTheModelsAreSentAsDeclared) {
  auto p = probe_with_lights();
  p.scene.material.shininess = 7.6;
  model::SpotLight s;
  s.pos = {0.0, 3.0, 0.0};
  s.dir = {0.0, -1.0, 0.0};
  s.exponent = 4.0;
  p.scene.spot_lights = {s};
  p.scene.point_lights[0].constant = 0.25;
  p.scene.point_lights[0].linear = 0.5;
  p.scene.point_lights[0].quadratic = 0.75;
  auto u = sent(load("vec4_components"), p);
  // A vec4 colour has alpha 1, a vec4 position w = 1, a vec4 direction w = 0.
  const auto& kd = u.find("uMaterial.diffuse")->second;
  ASSERT_EQ(kd.type, gl::ValueType::Vec4);
  EXPECT_FLOAT_EQ(kd.f[3], 1.0f);
  EXPECT_FLOAT_EQ(u.find("uLamp.position")->second.f[3], 1.0f);
  EXPECT_FLOAT_EQ(u.find("uSpot.direction")->second.f[3], 0.0f);
  EXPECT_FLOAT_EQ(u.find("uCameraPos")->second.f[3], 1.0f);
  // An int shininess gets the whole number nearest the probe's (which fit_scene makes whole).
  const auto& shininess = u.find("uMaterial.shininess")->second;
  EXPECT_EQ(shininess.type, gl::ValueType::Int);
  EXPECT_EQ(shininess.i, std::vector<int>{8});
  EXPECT_EQ(u.find("uLamp.enabled")->second.type, gl::ValueType::Int);
  // The three coefficients fill one vec3, sent once.
  ASSERT_EQ(u.count("uLamp.attenuation"), 1u);
  EXPECT_EQ(u.find("uLamp.attenuation")->second.f, (std::vector<float>{0.25f, 0.5f, 0.75f}));
}

// Any float quantity may sit in a component of a vec3: a spot's cutoff and exponent in one.
TEST(InterfaceUniforms, FloatsInComponentsOfOneVec3) {
  std::ifstream in(kSource + "/tests/conventions/vec4_components/spec.json");
  std::string text(std::istreambuf_iterator<char>(in), {});
  for (auto [from, to] :
       {std::pair{R"("cutoff": { "name": "cosCutoff", "type": "float" })",
                  R"("cutoff": { "name": "cone", "type": "vec3", "component": 0 })"},
        std::pair{R"("exponent": { "name": "exponent", "type": "int" })",
                  R"("exponent": { "name": "cone", "type": "vec3", "component": 2 })"}}) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), std::string(from).size(), to);
  }
  auto spec = spec::parse_spec("x.json", text);
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  probes::Probe p;
  model::SpotLight s;
  s.cutoff = 0.5;
  s.exponent = 6.0;
  p.scene.spot_lights = {s};
  auto u = sent(*spec, p);
  ASSERT_EQ(u.count("uSpot.cone"), 1u);
  const auto& cone = u.find("uSpot.cone")->second.f;
  EXPECT_FLOAT_EQ(cone[0], static_cast<float>(std::cos(0.5)));  // the spec's cutoff is a cosine
  EXPECT_FLOAT_EQ(cone[1], 0.0f);
  EXPECT_FLOAT_EQ(cone[2], 6.0f);
}

TEST(InterfaceUniforms, MaterialMapsAndNeutralSamplersGetTexels) {
  const auto spec = load("textures");
  std::vector<gl::ActiveUniform> active = {{"shadowMap", 0x8B62}, {"decal", 0x8B5E}};
  auto u = sent(spec, probe_with_lights(), &active);
  // The diffuse map (ambient and diffuse) is sent once, a texel of the first colour bound to it
  // (k_a; fit_scene makes k_a and k_d agree) with alpha 1.
  ASSERT_EQ(u.count("material.diffuse"), 1u);
  const auto& map = u.find("material.diffuse")->second;
  EXPECT_EQ(map.type, gl::ValueType::Sampler2D);
  ASSERT_EQ(map.f.size(), 4u);
  EXPECT_FLOAT_EQ(map.f[1], static_cast<float>(probe_with_lights().scene.material.ambient.y));
  EXPECT_FLOAT_EQ(map.f[3], 1.0f);
  EXPECT_EQ(u.find("shadowMap")->second.type, gl::ValueType::Sampler2DShadow);
  EXPECT_FLOAT_EQ(u.find("shadowMap")->second.f[0], 1.0f);
  EXPECT_EQ(u.find("decal")->second.type, gl::ValueType::Sampler2D);
  EXPECT_EQ(u.find("decal")->second.f, (std::vector<float>{1.0f, 1.0f, 1.0f, 1.0f}));
}

TEST(InterfaceUniforms, AFlatLightArrayIndexesEachMember) {
  auto p = probe_with_lights();
  p.scene.point_lights.push_back(p.scene.point_lights[0]);
  p.scene.point_lights[1].pos = {4.0, 5.0, 6.0};
  auto u = sent(load("flat_arrays"), p);
  ASSERT_EQ(u.count("lightPositions[1]"), 1u);
  EXPECT_FLOAT_EQ(u.find("lightPositions[1]")->second.f[0], 4.0f);
  EXPECT_EQ(u.count("lightColors[3]"), 1u);  // an element left off is sent too (black)
  EXPECT_EQ(u.find("numLights")->second.i, std::vector<int>{2});
}

// One struct for every kind: the probe's one kind is sent with its selector value, and no other
// kind's values overwrite the shared members.
TEST(InterfaceUniforms, ASharedStructCarriesTheProbesKindAndItsSelector) {
  const auto spec = load("light_type");
  probes::Probe p;
  p.scene.material = probes::probe_material(8.0);
  model::PointLight l;
  l.pos = {1.0, 2.0, 3.0};
  l.diffuse = {0.9, 0.5, 0.1};
  p.scene.point_lights = {l};
  auto u = sent(spec, p);
  ASSERT_EQ(u.count("light.type"), 1u);
  EXPECT_EQ(u.find("light.type")->second.i, std::vector<int>{1});
  ASSERT_EQ(u.count("light.diffuse"), 1u);  // the point's, not an absent directional's black
  EXPECT_FLOAT_EQ(u.find("light.diffuse")->second.f[0], 0.9f);
  EXPECT_EQ(u.count("light.cosCutoff"), 0u);  // the spot's own member is not sent
  model::SpotLight s;
  s.pos = {0.0, 3.0, 0.0};
  p.scene.point_lights.clear();
  p.scene.spot_lights = {s};
  EXPECT_EQ(sent(spec, p).find("light.type")->second.i, std::vector<int>{2});
}

}  // namespace
}  // namespace fiatlux::harness
