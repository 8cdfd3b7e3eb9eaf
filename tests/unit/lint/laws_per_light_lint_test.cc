// tests/conventions/laws_per_light: each light's members follow its own law. The two correct
// pairs lint clean; a spot light attenuated like LearnOpenGL's, whose spec has no attenuation,
// reads three uniforms the host never sets, each an error at its use.
#include <gtest/gtest.h>

#include <set>

#include "lint/lint.h"

namespace fiatlux::lint {
namespace {

const std::string kDir = std::string(FIATLUX_SOURCE_DIR) + "/tests/conventions/laws_per_light";

SourceFile file(const std::string& rel) {
  auto f = load_text_file(kDir + "/" + rel, "shader");
  EXPECT_TRUE(f.ok()) << rel;
  return f.ok() ? *f : SourceFile{};
}

LintResult lint_case(const std::string& dir) {
  auto spec = spec::load_spec(kDir + "/spec.json");
  EXPECT_TRUE(spec.ok()) << spec.error().format();
  return run_lint(*spec, file(dir + "/shader.vert"), file(dir + "/shader.frag"));
}

TEST(LawsPerLightLint, CorrectPairsAreClean) {
  for (const char* c : {"correct", "correct_inline"}) {
    auto r = lint_case(c);
    EXPECT_TRUE(r.compiled.ok()) << c;
    for (const auto& d : r.diagnostics.items())
      if (d.severity != Severity::Note) ADD_FAILURE() << c << ": " << d.rule << ": " << d.message;
  }
}

TEST(LawsPerLightLint, AnAttenuatedSpotWithoutAttenuationMembersIsAnError) {
  auto r = lint_case("spot_attenuated_lint");
  std::set<std::string> unknown;
  for (const auto& d : r.diagnostics.items()) {
    if (d.rule != "uniform-unknown") continue;
    EXPECT_EQ(d.severity, Severity::Error) << d.message;
    EXPECT_GT(d.where.line, 0) << d.message;
    unknown.insert(d.message.substr(
        d.message.find('\'') + 1,
        d.message.find('\'', d.message.find('\'') + 1) - d.message.find('\'') - 1));
  }
  EXPECT_EQ(unknown, (std::set<std::string>{"spotLight.constant", "spotLight.linear",
                                            "spotLight.quadratic"}));
}

}  // namespace
}  // namespace fiatlux::lint
