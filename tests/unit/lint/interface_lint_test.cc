// The interfaces of tests/conventions/ (flat, shared_color, textures, ...): their correct
// pairs lint clean of uniform findings under their specs, a flat name misspelled is reported, and
// a used uniform outside the model that "set" does not cover is reported with "set" suggested.
#include <gtest/gtest.h>

#include <fstream>

#include "lint/lint.h"

namespace fiatlux::lint {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

SourceFile file(const std::string& rel) {
  auto f = load_text_file(kSource + "/" + rel, "shader");
  EXPECT_TRUE(f.ok()) << rel;
  return f.ok() ? *f : SourceFile{};
}

std::string text_of(const std::string& rel) {
  std::ifstream in(kSource + "/" + rel);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

LintResult lint_case(const spec::Spec& spec, const std::string& dir) {
  return run_lint(spec, file(dir + "/shader.vert"), file(dir + "/shader.frag"));
}

TEST(InterfaceLint, CorrectPairsAreCleanUnderTheirSpecs) {
  for (const char* c :
       {"flat", "shared_color", "constants", "constant_shininess", "fixed_uniforms", "transforms",
        "transforms_view", "textures", "vec4_components", "flat_arrays"}) {
    const std::string dir = std::string("tests/conventions/") + c;
    auto spec = spec::load_spec(kSource + "/" + dir + "/spec.json");
    ASSERT_TRUE(spec.ok()) << spec.error().format();
    auto r = lint_case(*spec, dir + "/correct");
    EXPECT_TRUE(r.compiled.ok()) << c;
    for (const auto& d : r.diagnostics.items())
      if (d.severity != Severity::Note) ADD_FAILURE() << c << ": " << d.rule << ": " << d.message;
  }
}

// A flat light array's members are arrays of the array's size: a member declared with another
// size, or as one value, is a uniform-type error naming the declaration the spec wants.
TEST(InterfaceLint, AFlatLightArrayMemberMustBeAnArrayOfItsSize) {
  auto spec = spec::load_spec(kSource + "/tests/conventions/flat_arrays/spec.json");
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  std::string frag = text_of("tests/conventions/flat_arrays/correct/shader.frag");
  const std::string from = "uniform vec3 lightColors[4];";
  ASSERT_NE(frag.find(from), std::string::npos);
  frag.replace(frag.find(from), from.size(), "uniform vec3 lightColors[3];");
  auto r = run_lint(*spec, file("tests/conventions/flat_arrays/correct/shader.vert"),
                    SourceFile{"f.frag", frag});
  bool found = false;
  for (const auto& d : r.diagnostics.items())
    if (d.rule == "uniform-type" && d.message.find("lightColors") != std::string::npos) {
      found = true;
      EXPECT_NE(d.hint.find("uniform vec3 lightColors[4];"), std::string::npos) << d.hint;
    }
  EXPECT_TRUE(found) << "no uniform-type finding for a 3-element lightColors";
}

TEST(InterfaceLint, TheSharedAndTimesUniformsAreExpectedOnce) {
  auto spec = spec::load_spec(kSource + "/tests/conventions/shared_color/spec.json");
  ASSERT_TRUE(spec.ok());
  int color = 0, intensity = 0;
  for (const auto& e : expected_uniforms(*spec)) {
    color += e.name == "light.color";
    intensity += e.name == "sunIntensity";
    if (e.name == "light.color") {
      EXPECT_EQ(e.role, "the point light's diffuse and specular");
    }
    if (e.name == "sunIntensity") {
      EXPECT_EQ(e.type, spec::GlslType::Float);
    }
    EXPECT_NE(e.name, "") << "a constant has no uniform";
  }
  EXPECT_EQ(color, 1);
  EXPECT_EQ(intensity, 1);
  auto constants = spec::load_spec(kSource + "/tests/conventions/constants/spec.json");
  ASSERT_TRUE(constants.ok());
  for (const auto& e : expected_uniforms(*constants))
    EXPECT_NE(e.semantic, "shininess") << "the constant shininess is no uniform: " << e.name;
}

TEST(InterfaceLint, AMisspelledFlatUniformIsNamed) {
  auto spec = spec::load_spec(kSource + "/tests/conventions/flat/spec.json");
  ASSERT_TRUE(spec.ok());
  std::string frag = text_of("tests/conventions/flat/correct/shader.frag");
  for (size_t at; (at = frag.find("lightDiffuse")) != std::string::npos;)
    frag.replace(at, 12, "lightDifuse");
  auto r = run_lint(*spec, file("tests/conventions/flat/correct/shader.vert"),
                    SourceFile{"shader.frag", frag});
  bool named = false;
  for (const auto& d : r.diagnostics.items())
    named |= d.rule == "uniform-misspelled" && d.subject == "lightDiffuse";
  EXPECT_TRUE(named) << "lightDifuse is not reported as lightDiffuse misspelled";
}

TEST(InterfaceLint, AUsedUniformOutsideTheModelSuggestsSet) {
  auto spec = spec::load_spec(kSource + "/tests/conventions/fixed_uniforms/spec.json");
  ASSERT_TRUE(spec.ok());
  ASSERT_EQ(spec->set.size(), 3u);
  spec->set.erase(spec->set.begin());  // "mode" is no longer covered
  auto r = lint_case(*spec, "tests/conventions/fixed_uniforms/correct");
  int reported = 0;
  for (const auto& d : r.diagnostics.items()) {
    if (d.rule != "uniform-unknown") continue;
    ++reported;
    EXPECT_EQ(d.subject, "mode");
    EXPECT_NE(d.message.find("'mode'"), std::string::npos) << d.message;
    EXPECT_NE(d.hint.find("add it to the spec's \"set\""), std::string::npos) << d.hint;
    EXPECT_NE(d.hint.find("\"mode\": VALUE"), std::string::npos) << d.hint;
  }
  EXPECT_EQ(reported, 1);
  EXPECT_EQ(r.stopping(), 0) << "the check still runs";
}

}  // namespace
}  // namespace fiatlux::lint
