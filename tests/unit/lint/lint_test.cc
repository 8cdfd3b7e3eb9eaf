// Inline cases with exact messages, and the two pairs every release must get right.
#include <gtest/gtest.h>

#include <set>

#include "lint/lint.h"
#include "lint/rules.h"

namespace fiatlux::lint {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

spec::Spec default_spec() {
  auto spec = spec::load_spec(kSource + "/specs/cse167.json");
  EXPECT_TRUE(spec.ok());
  return *spec;
}

SourceFile file(const std::string& rel) {
  auto f = load_text_file(kSource + "/" + rel, "shader");
  EXPECT_TRUE(f.ok()) << rel;
  return *f;
}

TEST(Lint, ReferenceSolutionIsClean) {
  auto r = run_lint(default_spec(), file("shaders/reference/shader.vert"),
                    file("shaders/reference/shader.frag"));
  EXPECT_EQ(r.errors(), 0);
  EXPECT_EQ(r.warnings(), 0);
  EXPECT_TRUE(r.compiled.ok());
  for (const auto& d : r.diagnostics.items()) ADD_FAILURE() << d.rule << ": " << d.message;
}

TEST(Lint, SlidesExampleIsFlaggedWithTheReason) {
  auto r = run_lint(default_spec(), file("shaders/examples/seed-slides/shader.vert"),
                    file("shaders/examples/seed-slides/shader.frag"));
  int bool_varyings = 0;
  for (const auto& d : r.diagnostics.items()) {
    if (d.rule != "varying-bool") continue;
    ++bool_varyings;
    EXPECT_NE(d.message.find("'fragDirLight' is a struct holding a bool"), std::string::npos);
    EXPECT_NE(d.message.find("GLSL forbids bool"), std::string::npos);
    EXPECT_NE(d.hint.find("uniform struct"), std::string::npos);
  }
  EXPECT_EQ(bool_varyings, 2);  // the vertex output and the fragment input
}

SourceFile inline_file(const std::string& name, const std::string& text) { return {name, text}; }

TEST(Lint, MisspelledMemberNamesTheSpecName) {
  auto spec = default_spec();
  auto vs = file("shaders/reference/shader.vert");
  auto fs = file("shaders/reference/shader.frag");
  auto pos = fs.text.find("    float cutoff;");
  fs.text.replace(pos, 17, "    float cutOff;");
  while ((pos = fs.text.find("spotLight.cutoff")) != std::string::npos)
    fs.text.replace(pos, 16, "spotLight.cutOff");
  auto r = run_lint(spec, vs, fs);
  ASSERT_TRUE(r.diagnostics.has_rule("uniform-misspelled"));
  for (const auto& d : r.diagnostics.items()) {
    if (d.rule != "uniform-misspelled") continue;
    EXPECT_EQ(d.message,
              "'spotLight.cutOff' is not the spec's name: the host looks up 'spotLight.cutoff' "
              "(the spot light's cutoff), gets -1, and never sets it");
    EXPECT_EQ(d.hint, "did you mean 'spotLight.cutoff'? rename it to match the spec exactly");
  }
}

TEST(Lint, CompileErrorIsRemappedWithLineAndColumn) {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = inline_file("student.frag", "#version 330 core\nout vec4 color;\nvoid main() {\n"
                                        "  color = vec4(lightColour, 1.0);\n}\n");
  auto r = run_lint(default_spec(), vs, fs);
  ASSERT_GE(r.errors(), 1);
  const auto& d = r.diagnostics.items().front();
  EXPECT_EQ(d.rule, "compile-error");
  EXPECT_EQ(d.where.str(), "student.frag:4:16");
  EXPECT_EQ(d.message, "'lightColour': undeclared identifier");
}

TEST(Lint, NoFragmentOutputIsAnError) {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = file("shaders/reference/shader.frag");
  auto pos = fs.text.find("out vec4 color;");
  fs.text.replace(pos, 15, "vec4 color;");
  auto r = run_lint(default_spec(), vs, fs);
  EXPECT_TRUE(r.diagnostics.has_rule("fragment-output"));
}

TEST(Lint, NearNameIsComponentWise) {
  EXPECT_TRUE(near_name("spotLight.cutoff", "spotLight.cutOff"));
  EXPECT_TRUE(near_name("pointLight.pos", "pointLights.pos"));
  EXPECT_FALSE(near_name("spotLight.pos", "spotLight.dir"));
  EXPECT_FALSE(near_name("dirLight.on", "dirLight"));
}

TEST(Lint, ExpectedUniformsFlattenArraysOfLights) {
  auto spec = default_spec();
  spec.lights[1].uniform.name = "pointLights";
  spec.lights[1].uniform.array_size = 2;
  auto names = expected_uniforms(spec);
  int element1 = 0;
  for (const auto& e : names)
    if (e.name.rfind("pointLights[1].", 0) == 0) ++element1;
  EXPECT_EQ(element1, 6);
}

TEST(Lint, EveryCatalogueRuleHasTextAndAUniqueId) {
  std::set<std::string> ids;
  for (const auto& r : rule_catalog()) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_GT(std::string(r.summary).size(), 5u);
    EXPECT_GT(std::string(r.description).size(), 10u);
  }
}

}  // namespace
}  // namespace fiatlux::lint
