// The whole check (plan, lint, build, draw, score, diagnose, report data) on the stub backend, with
// C++ "student programs" that compute what a shader pair would: the reference's Phong model, and
// the same with one mistake put in. The check's logic is tested here without any GL driver: the
// correct program passes, each mistaken one fails the right term with the right mistake named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "check/check.h"
#include "gl/stub_backend.h"

namespace fiatlux::check {
namespace {

enum class Mistake { None, AttenuationLinear, AmbientMissing, DiffuseUnclamped };

struct Uniforms {
  const gl::StubUniforms& u;
  glm::vec3 v3(const std::string& name) const {
    auto it = u.find(name);
    if (it == u.end() || it->second.f.size() < 3) return glm::vec3(0.0f);
    return glm::make_vec3(it->second.f.data());
  }
  float f(const std::string& name) const {
    auto it = u.find(name);
    return it == u.end() || it->second.f.empty() ? 0.0f : it->second.f[0];
  }
  bool on(const std::string& name) const {
    auto it = u.find(name);
    return it != u.end() && !it->second.i.empty() && it->second.i[0] != 0;
  }
  glm::mat4 m4(const std::string& name) const {
    auto it = u.find(name);
    if (it == u.end() || it->second.f.size() < 16) return glm::mat4(1.0f);
    return glm::make_mat4(it->second.f.data());
  }
};

// shaders/reference/shader.frag's lighting, in float as a GPU computes it, per vertex.
struct Lit {
  const Uniforms& u;
  Mistake mistake;
  glm::vec3 n, v, p;

  glm::vec3 diffuse_specular(glm::vec3 l, const std::string& light) const {
    const glm::vec3 r = glm::reflect(-l, n);
    const float nl = glm::dot(n, l);
    const float diffuse = mistake == Mistake::DiffuseUnclamped ? nl : std::max(0.0f, nl);
    const float rv = std::pow(std::max(0.0f, glm::dot(r, v)), u.f("material.shininess"));
    return u.v3("material.diffuse") * u.v3(light + ".diffuse") * diffuse +
           u.v3("material.specular") * u.v3(light + ".specular") * rv;
  }
  glm::vec3 ambient(const std::string& light) const {
    if (mistake == Mistake::AmbientMissing) return glm::vec3(0.0f);
    return u.v3("material.ambient") * u.v3(light + ".ambient");
  }
  float attenuation(const std::string& light, float d) const {
    const float c = u.f(light + ".attenuation");
    return mistake == Mistake::AttenuationLinear ? 1.0f / (c * d) : 1.0f / (c * d * d);
  }
  glm::vec3 color() const {
    glm::vec3 out(0.0f);
    if (u.on("dirLight.on"))
      out +=
          ambient("dirLight") + diffuse_specular(glm::normalize(-u.v3("dirLight.dir")), "dirLight");
    for (const std::string light : {"pointLight", "spotLight"}) {
      if (!u.on(light + ".on")) continue;
      const glm::vec3 to = u.v3(light + ".pos") - p;
      const float d = glm::length(to);
      const glm::vec3 l = to / d;
      out += ambient(light);
      float spot = 1.0f;
      if (light == "spotLight") {
        const float cosine = glm::dot(glm::normalize(u.v3("spotLight.dir")), -l);
        if (std::acos(std::clamp(cosine, -1.0f, 1.0f)) > u.f("spotLight.cutoff")) continue;
        spot = std::pow(std::max(cosine, 0.0f), u.f("spotLight.exponent"));
      }
      out += spot * diffuse_specular(l, light) * attenuation(light, d);
    }
    return out;
  }
};

gl::StubShader student_program(Mistake mistake) {
  return [mistake](const gl::StubUniforms& uniforms, const gl::StubAttributes& attributes) {
    const Uniforms u{uniforms};
    auto input = [&](int location) {
      auto it = attributes.find(location);
      return it == attributes.end() || it->second.size() < 3 ? glm::vec3(0.0f)
                                                             : glm::make_vec3(it->second.data());
    };
    const glm::mat4 model = u.m4("model");
    const glm::vec4 world = model * glm::vec4(input(0), 1.0f);
    const glm::vec3 p = glm::vec3(world);
    const glm::vec3 n = glm::normalize(glm::transpose(glm::inverse(glm::mat3(model))) * input(1));
    const Lit lit{u, mistake, n, glm::normalize(u.v3("eye") - p), p};
    gl::StubVertex out;
    const glm::vec4 clip = u.m4("projection") * u.m4("view") * world;
    out.position = {clip.x, clip.y, clip.z, clip.w};
    const glm::vec3 c = lit.color();
    out.color = {c.x, c.y, c.z, 1.0f};
    return out;
  };
}

CheckResult check_on_stub(Mistake mistake) {
  const std::string root = FIATLUX_SOURCE_DIR;
  auto spec = spec::load_spec(root + "/specs/cse167.json");
  auto vs = load_text_file(root + "/shaders/reference/shader.vert", "vertex shader");
  auto fs = load_text_file(root + "/shaders/reference/shader.frag", "fragment shader");
  EXPECT_TRUE(spec.ok() && vs.ok() && fs.ok());
  auto backend = gl::make_stub_backend(student_program(mistake));
  BackendSource source(*backend);
  CheckOptions o;
  o.quality = Quality::Quick;  // point probes only: the stub draws no triangles
  o.cost = false;
  return run_check(*spec, *vs, *fs, o, source);
}

const TermResult* term(const CheckResult& r, const std::string& id) {
  for (const auto& t : r.terms)
    if (t.id == id) return &t;
  return nullptr;
}

bool names(const TermResult& t, const std::string& mistake) {
  return t.diagnosis && std::find(t.diagnosis->mistakes.begin(), t.diagnosis->mistakes.end(),
                                  mistake) != t.diagnosis->mistakes.end();
}

TEST(StubPipeline, TheModelPassesEveryTermItScores) {
  const auto r = check_on_stub(Mistake::None);
  EXPECT_EQ(r.renderer.backend, "stub");
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.error;
  int scored = 0;
  for (const auto& t : r.terms) {
    EXPECT_NE(t.status, TermStatus::Fail) << t.id;
    scored += t.status == TermStatus::Pass;
  }
  EXPECT_GE(scored, 5);
  EXPECT_TRUE(r.mistakes.empty());
}

TEST(StubPipeline, LinearAttenuationFailsTheAttenuationTermAndIsNamed) {
  const auto r = check_on_stub(Mistake::AttenuationLinear);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  const auto* t = term(r, "attenuation");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->status, TermStatus::Fail);
  EXPECT_TRUE(names(*t, "attenuation_linear"));
  EXPECT_EQ(term(r, "diffuse")->status, TermStatus::Pass);
}

TEST(StubPipeline, MissingAmbientFailsTheAmbientTermAndIsNamed) {
  const auto r = check_on_stub(Mistake::AmbientMissing);
  const auto* t = term(r, "ambient");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->status, TermStatus::Fail);
  EXPECT_TRUE(names(*t, "ambient_missing"));
}

TEST(StubPipeline, UnclampedDiffuseFailsTheClampAndIsNamed) {
  const auto r = check_on_stub(Mistake::DiffuseUnclamped);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  bool named = false;
  for (const auto& t : r.terms)
    named |= t.status == TermStatus::Fail && names(t, "diffuse_unclamped");
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace fiatlux::check
