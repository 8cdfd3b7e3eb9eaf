// The harness above the GL seam, driven by the stub backend: uniforms by the spec's names and
// conventions, object-space inputs, and the landing check.
#include <gtest/gtest.h>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <map>

#include "common/rule_ids.h"
#include "gl/stub_backend.h"
#include "harness/harness.h"
#include "probes/catalogue.h"

namespace fiatlux::harness {
namespace {

spec::Spec default_spec() {
  auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  EXPECT_TRUE(s.ok());
  return *s;
}

std::map<std::string, gl::UniformValue> as_map(
    const std::vector<std::pair<std::string, gl::UniformValue>>& v) {
  return {v.begin(), v.end()};
}

probes::Probe spot_probe() {
  probes::CatalogueOptions o;
  o.lights = probes::Available::kinds(true, true, true);
  o.grid = 8;
  for (auto& p : probes::catalogue(o))
    if (p.term == probes::Term::Spot) return p;
  return {};
}

TEST(Uniforms, EverySpecNameIsSetWithTheSpecsConventions) {
  auto spec = default_spec();
  const auto probe = spot_probe();
  auto u = as_map(uniforms_for(spec, probe));
  for (const char* name :
       {"model", "view", "projection", "eye", "material.shininess", "dirLight.on", "dirLight.dir",
        "pointLight.attenuation", "spotLight.cutoff", "spotLight.exponent", "spotLight.dir"})
    EXPECT_TRUE(u.count(name)) << name;
  EXPECT_EQ(u["spotLight.on"].i, std::vector<int>{1});
  EXPECT_EQ(u["dirLight.on"].i, std::vector<int>{0});  // the spot probe has no directional light
  EXPECT_FLOAT_EQ(u["spotLight.cutoff"].f[0],
                  static_cast<float>(probe.scene.spot_lights[0].cutoff));
  EXPECT_EQ(u["model"].type, gl::ValueType::Mat4);
  EXPECT_EQ(u["model"].f.size(), 16u);

  spec.conventions.cutoff_units = spec::CutoffUnits::kDegrees;
  u = as_map(uniforms_for(spec, probe));
  EXPECT_NEAR(u["spotLight.cutoff"].f[0], probe.scene.spot_lights[0].cutoff * 180.0 / M_PI, 1e-4);
}

TEST(Uniforms, DirectionTowardTheLightIsNegated) {
  auto spec = default_spec();
  probes::CatalogueOptions o;
  o.lights = probes::Available::kinds(true, false, false);
  o.grid = 4;
  const auto probe = probes::catalogue(o).front();
  auto a = as_map(uniforms_for(spec, probe))["dirLight.dir"].f;
  spec.conventions.dir_light_dir_toward_scene = false;
  auto b = as_map(uniforms_for(spec, probe))["dirLight.dir"].f;
  for (int k = 0; k < 3; ++k)
    EXPECT_FLOAT_EQ(a[static_cast<size_t>(k)], -b[static_cast<size_t>(k)]);
}

TEST(Uniforms, ArraysOfLightsSetEveryElementAndTheCount) {
  auto spec = default_spec();
  for (auto& l : spec.lights)
    if (l.kind == spec::LightKind::Point) {
      l.uniform.name = "pointLights";
      l.uniform.array_size = 3;
      l.uniform.count = spec::Field{"count", "numPointLights", spec::GlslType::Int, {}, {}};
    }
  const auto probe = spot_probe();
  auto u = as_map(uniforms_for(spec, probe));
  EXPECT_EQ(u["pointLights[2].on"].i, std::vector<int>{0});
  EXPECT_EQ(u["numPointLights"].i, std::vector<int>{0});
}

// A stub program that transforms like a correct vertex shader: gl_Position = P·V·M·position.
gl::StubVertex transform_shader(const gl::StubUniforms& u, const gl::StubAttributes& a,
                                bool wrong) {
  auto mat = [&](const char* n) { return glm::make_mat4(u.at(n).f.data()); };
  const auto& p = a.at(0);
  glm::vec4 clip = mat("projection") * mat("view") * mat("model") * glm::vec4(p[0], p[1], p[2], 1);
  if (wrong) clip = mat("projection") * mat("model") * glm::vec4(p[0], p[1], p[2], 1);  // no view
  gl::StubVertex v;
  v.position = {clip.x, clip.y, clip.z, clip.w};
  v.color = {0.25f, 0.5f, 0.75f, 1.0f};
  return v;
}

TEST(Harness, PointsLandOnTheirPixelsUnderAnyModelMatrix) {
  for (bool wrong : {false, true}) {
    auto backend =
        gl::make_stub_backend([wrong](const gl::StubUniforms& u, const gl::StubAttributes& a) {
          return transform_shader(u, a, wrong);
        });
    const auto spec = default_spec();
    Harness harness(*backend, spec);
    DiagnosticSink sink;
    auto program = harness.build({"v", "x"}, {"f", "x"}, sink);
    ASSERT_TRUE(program.build.ok);
    probes::CatalogueOptions o;
    o.lights = probes::Available::kinds(true, true, true);
    o.grid = 16;
    for (const auto& probe : probes::catalogue(o)) {
      if (probe.term != probes::Term::NormalTransform) continue;  // non-uniform scale, rotation
      auto r = harness.run(program, probe);
      ASSERT_TRUE(r.ok()) << r.error().message;
      if (!wrong) {
        EXPECT_EQ(r->misplaced, 0);
        EXPECT_FLOAT_EQ(r->color[5].y, 0.5f);
      } else {
        EXPECT_GT(r->misplaced, static_cast<int>(probe.samples.size()) / 2);
      }
    }
  }
}

TEST(Harness, UnsetUniformsAreRecordedNotFatal) {
  gl::StubOptions options;
  options.absent_uniforms = {"spotLight.exponent"};
  auto backend = gl::make_stub_backend(
      [](const gl::StubUniforms& u, const gl::StubAttributes& a) {
        return transform_shader(u, a, false);
      },
      options);
  const auto spec = default_spec();
  Harness harness(*backend, spec);
  DiagnosticSink sink;
  auto program = harness.build({"v", "x"}, {"f", "x"}, sink);
  auto r = harness.run(program, spot_probe());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->unset, std::vector<std::string>{"spotLight.exponent"});
}

TEST(Harness, MesaLogsAreRemappedToTheUsersFile) {
  DiagnosticSink sink;
  SourceFile f{"student.frag", "a\nb\nc\n"};
  remap_driver_log("0:3(12): error: `lightColor' undeclared\n", f, rules::kDriverCompileError,
                   sink);
  ASSERT_EQ(sink.items().size(), 1u);
  EXPECT_EQ(sink.items()[0].rule, "driver-compile-error");
  EXPECT_EQ(sink.items()[0].severity, Severity::Error);
  EXPECT_EQ(sink.items()[0].where.str(), "student.frag:3:12");
  EXPECT_EQ(sink.items()[0].message, "`lightColor' undeclared");
}

}  // namespace
}  // namespace fiatlux::harness
