// A spec binding legacy GLSL's fixed-function lights and material: the harness sends each member
// under the built-in's name and type, and a built-in the context cannot take stops the draw with
// an error that names it (the check's verdict is then error, never fail).
#include <gtest/gtest.h>

#include <map>

#include "gl/stub_backend.h"
#include "harness/harness.h"
#include "probes/catalogue.h"

namespace fiatlux::harness {
namespace {

spec::Spec fixed_spec() {
  auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) +
                           "/tests/conventions/legacy_fixed_function/spec.json");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  return s.ok() ? *s : spec::Spec{};
}

probes::Probe spot_probe() {
  probes::CatalogueOptions o;
  o.lights = probes::Available::kinds(false, true, true);
  o.grid = 8;
  for (auto& p : probes::catalogue(o))
    if (p.term == probes::Term::Spot) return p;
  return {};
}

TEST(FixedFunctionUniforms, EachMemberIsSentUnderTheBuiltInsNameAndType) {
  const auto spec = fixed_spec();
  const auto probe = spot_probe();
  std::map<std::string, gl::UniformValue> sent;
  for (const auto& [name, value] : uniforms_for(spec, probe)) sent[name] = value;
  ASSERT_TRUE(sent.count("gl_LightSource[0].position"));
  EXPECT_EQ(sent.at("gl_LightSource[0].position").type, gl::ValueType::Vec4);
  EXPECT_EQ(sent.at("gl_LightSource[0].position").f[3], 1.0f);
  ASSERT_TRUE(sent.count("gl_LightSource[1].spotDirection"));
  EXPECT_EQ(sent.at("gl_LightSource[1].spotDirection").type, gl::ValueType::Vec3);
  ASSERT_TRUE(sent.count("gl_LightSource[1].spotCutoff"));
  ASSERT_FALSE(probe.scene.spot_lights.empty());
  EXPECT_NEAR(sent.at("gl_LightSource[1].spotCutoff").f[0],
              probe.scene.spot_lights[0].cutoff * 180.0 / M_PI, 1e-4);  // degrees
  ASSERT_TRUE(sent.count("gl_FrontMaterial.diffuse"));
  EXPECT_EQ(sent.at("gl_FrontMaterial.diffuse").type, gl::ValueType::Vec4);
  EXPECT_EQ(sent.at("gl_FrontMaterial.diffuse").f[3], 1.0f);
  EXPECT_TRUE(sent.count("gl_LightSource[1].quadraticAttenuation"));
}

TEST(FixedFunctionUniforms, ABuiltInTheContextCannotTakeIsAnErrorNamingIt) {
  gl::StubOptions options;
  options.absent_uniforms = {"gl_FrontMaterial.shininess"};
  auto backend = gl::make_stub_backend(
      [](const gl::StubUniforms&, const gl::StubAttributes&) { return gl::StubVertex{}; }, options);
  const auto spec = fixed_spec();
  Harness harness(*backend, spec);
  DiagnosticSink sink;
  auto program = harness.build({"v", "x"}, {"f", "x"}, sink);
  ASSERT_TRUE(program.build.ok);
  std::string failed;
  auto r = harness.run_all(program, {spot_probe()}, &failed);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Unavailable);
  EXPECT_EQ(r.error().message,
            "gl_FrontMaterial.shininess needs a compatibility-profile context, and this one is "
            "core: the spec's fixed-function lights and material are for legacy GLSL pairs "
            "(#version 110 to 130)");
  EXPECT_FALSE(failed.empty());
}

}  // namespace
}  // namespace fiatlux::harness
