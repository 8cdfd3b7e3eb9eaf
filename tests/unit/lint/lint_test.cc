// Inline cases with exact messages, and the two pairs every release must get right.
#include <gtest/gtest.h>

#include <algorithm>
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
              "'cutOff' should be 'cutoff': the host sets 'spotLight.cutoff' (the spot light's "
              "cutoff); its lookup of that name returns -1, so 'spotLight.cutOff' is never set");
    EXPECT_EQ(d.hint, "rename 'spotLight.cutOff' to 'spotLight.cutoff'");
  }
}

TEST(Lint, CompileErrorIsRemappedWithLineAndColumn) {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = inline_file("student.frag",
                        "#version 330 core\nout vec4 color;\nvoid main() {\n"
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

TEST(Lint, LegacyGlFragColorIsAFragmentOutput) {
  SourceFile vs{"legacy.vert",
                "#version 120\nattribute vec3 position;\nvoid main() { gl_Position = "
                "vec4(position, 1.0); }\n"};
  SourceFile fs{"legacy.frag", "#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n"};
  EXPECT_FALSE(run_lint(default_spec(), vs, fs).diagnostics.has_rule("fragment-output"));
  fs.text = "#version 150 compatibility\nvoid main() { gl_FragData[0] = vec4(1.0); }\n";
  vs.text =
      "#version 150 compatibility\nin vec3 position;\nvoid main() { gl_Position = "
      "vec4(position, 1.0); }\n";
  EXPECT_FALSE(run_lint(default_spec(), vs, fs).diagnostics.has_rule("fragment-output"));
  // A legacy shader that writes nothing still has no colour.
  fs.text = "#version 120\nvoid main() { vec4 c = vec4(1.0); }\n";
  EXPECT_TRUE(run_lint(default_spec(), vs, fs).diagnostics.has_rule("fragment-output"));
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

namespace fiatlux::lint {
namespace {

// The reference pair with the eye uniform taken out and v computed from inverse(view): a correct
// solution that never declares `eye`.
std::pair<SourceFile, SourceFile> reference_without_eye() {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = file("shaders/reference/shader.frag");
  auto pos = fs.text.find("uniform vec3 eye;");
  fs.text.replace(pos, 17, "uniform mat4 view;");
  pos = fs.text.find("normalize(eye - fragPos)");
  fs.text.replace(pos, 24, "normalize(inverse(view)[3].xyz - fragPos)");
  return {vs, fs};
}

TEST(Lint, AMissingUniformIsAWarningUnlessTheSpecRequiresIt) {
  auto [vs, fs] = reference_without_eye();
  auto r = run_lint(default_spec(), vs, fs);
  EXPECT_EQ(r.errors(), 0);
  ASSERT_TRUE(r.diagnostics.has_rule("uniform-missing"));
  for (const auto& d : r.diagnostics.items()) {
    if (d.rule != "uniform-missing") continue;
    EXPECT_EQ(d.severity, Severity::Warning);
    EXPECT_EQ(d.subject, "eye");
    EXPECT_NE(d.message.find("never declare"), std::string::npos) << d.message;
  }
  EXPECT_EQ(r.stopping(), 0) << "a missing uniform never stops a check";

  auto required = default_spec();
  for (auto& t : required.transforms)
    if (t.semantic == "eye") t.required = true;
  auto strict = run_lint(required, vs, fs);
  ASSERT_EQ(strict.errors(), 1);
  EXPECT_EQ(strict.diagnostics.items().front().rule, "uniform-missing");
  EXPECT_NE(strict.diagnostics.items().front().message.find("required"), std::string::npos);
}

TEST(Lint, TheSpecLoaderReadsRequired) {
  auto text = load_text_file(kSource + "/specs/cse167.json", "spec");
  ASSERT_TRUE(text.ok());
  std::string json = text->text;
  const std::string eye = R"("eye":        { "name": "eye",        "type": "vec3" })";
  auto pos = json.find(eye);
  ASSERT_NE(pos, std::string::npos);
  json.replace(pos, eye.size(), R"("eye": { "name": "eye", "type": "vec3", "required": true })");
  auto spec = spec::parse_spec("required.json", json);
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_TRUE(spec->transform("eye")->required);
  EXPECT_FALSE(spec->transform("view")->required);
  pos = json.find(R"("required": true)");
  json.replace(pos, 16, R"("required": 1)");
  EXPECT_FALSE(spec::parse_spec("required.json", json).ok()) << "required must be a boolean";
}

TEST(Lint, ASynonymIsPairedWithTheMissingNameInOneError) {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = file("shaders/reference/shader.frag");
  // pos → position in the point light, cutoff → cutOffAngle is too far: only a synonym pairs.
  auto pos = fs.text.find("    vec3 pos;\n    vec3 ambient;");
  fs.text.replace(pos, 13, "    vec3 position;");
  while ((pos = fs.text.find("pointLight.pos ")) != std::string::npos)
    fs.text.replace(pos, 15, "pointLight.position ");
  auto r = run_lint(default_spec(), vs, fs);
  ASSERT_EQ(r.errors(), 1) << (r.diagnostics.items().empty() ? ""
                                                             : r.diagnostics.items()[0].message);
  const auto& d = r.diagnostics.items().front();
  EXPECT_EQ(d.rule, "uniform-misspelled");
  EXPECT_EQ(d.subject, "pointLight.pos");
  EXPECT_NE(d.message.find("'position' should be 'pos'"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("the host sets 'pointLight.pos'"), std::string::npos) << d.message;
  EXPECT_FALSE(r.diagnostics.has_rule("uniform-missing"));
  EXPECT_FALSE(r.diagnostics.has_rule("uniform-unknown"));
}

TEST(Lint, AUsedUnknownUniformReadsZeroAndIsAnError) {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = file("shaders/reference/shader.frag");
  auto pos = fs.text.find("uniform vec3 eye;");
  fs.text.insert(pos, "uniform float exposure;\nuniform float unusedKnob;\n");
  pos = fs.text.find("color = vec4(result, 1.0);");
  fs.text.replace(pos, 26, "color = vec4(result * exposure, 1.0);");
  auto r = run_lint(default_spec(), vs, fs);
  ASSERT_TRUE(r.diagnostics.has_rule("uniform-unknown"));
  int unknown = 0;
  for (const auto& d : r.diagnostics.items()) {
    if (d.rule != "uniform-unknown") continue;
    ++unknown;
    EXPECT_EQ(d.subject, "exposure") << "an unused unknown uniform has no effect: not reported";
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_NE(d.message.find("reads as zero"), std::string::npos);
  }
  EXPECT_EQ(unknown, 1);
  EXPECT_EQ(r.stopping(), 0);
}

TEST(Lint, OnlyCompileLinkAndUnfeedableInterfacesStopACheck) {
  Diagnostic d{Severity::Error, "uniform-misspelled", {}, "m", "", "pointLight.pos"};
  EXPECT_FALSE(stops_check(d));
  for (const char* rule : {"compile-error", "link-error", "fragment-output"}) {
    d.rule = rule;
    EXPECT_TRUE(stops_check(d)) << rule;
  }
  d.rule = "attribute-missing";
  d.subject = "normal";
  EXPECT_FALSE(stops_check(d)) << "without normals the output is wrong, which the probes show";
  d.subject = "position";
  EXPECT_TRUE(stops_check(d)) << "without a position input nothing can be drawn";
  d.severity = Severity::Warning;
  d.rule = "compile-error";
  EXPECT_FALSE(stops_check(d));
}

TEST(Lint, TermsFedByAUniformIncludeItsOwnTerm) {
  auto has = [](const std::vector<std::string>& v, const char* t) {
    return std::find(v.begin(), v.end(), t) != v.end();
  };
  EXPECT_TRUE(has(terms_fed_by("eye", ""), "specular"));
  EXPECT_FALSE(has(terms_fed_by("eye", ""), "ambient"));
  EXPECT_TRUE(has(terms_fed_by("attenuation", "point"), "attenuation"));
  EXPECT_FALSE(has(terms_fed_by("attenuation", "point"), "diffuse"));
  EXPECT_TRUE(has(terms_fed_by("cutoff", "spot"), "spot"));
  EXPECT_TRUE(has(terms_fed_by("ambient", ""), "ambient"));
  EXPECT_TRUE(has(terms_fed_by("model", ""), "normal_transform"));
}

}  // namespace
}  // namespace fiatlux::lint
