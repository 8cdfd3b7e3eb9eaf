// A scene requires only its own uniforms; a later stage's uniforms are no error.
#include <gtest/gtest.h>

#include "lint/lint.h"
#include "spec/scenes.h"

namespace fiatlux::lint {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

SourceFile file(const std::string& rel) {
  auto f = load_text_file(kSource + "/" + rel, "shader");
  EXPECT_TRUE(f.ok()) << rel;
  return *f;
}

spec::Spec scene(const std::string& name) {
  auto spec = spec::load_spec(kSource + "/specs/cse167.json");
  auto s = spec::select_scene(*spec, name);
  EXPECT_TRUE(s.ok());
  return *s;
}

TEST(Scenes, PartOneSolutionPassesPartOneAndIsToldWhatPartTwoNeeds) {
  auto vs = file("shaders/reference-part1/shader.vert");
  auto fs = file("shaders/reference-part1/shader.frag");
  auto one = run_lint(scene("part1"), vs, fs);
  EXPECT_EQ(one.errors(), 0);
  EXPECT_EQ(one.warnings(), 0);
  // Part two's point light is not declared: a warning (a check renders, and its point-light terms
  // fail on the output), not an error.
  auto two = run_lint(scene("part2"), vs, fs);
  EXPECT_EQ(two.errors(), 0);
  ASSERT_EQ(two.warnings(), 1);
  const auto& d = two.diagnostics.items().front();
  EXPECT_EQ(d.rule, "uniform-missing");
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_NE(d.message.find("scene 'part2' provides uniform struct 'pointLight'"), std::string::npos)
      << d.message;
}

TEST(Scenes, TheFullSolutionIsCleanInEveryScene) {
  auto vs = file("shaders/reference/shader.vert");
  auto fs = file("shaders/reference/shader.frag");
  for (const char* name : {"part1", "part2", "part3"}) {
    auto r = run_lint(scene(name), vs, fs);
    EXPECT_EQ(r.errors(), 0) << name;
    EXPECT_EQ(r.warnings(), 0) << name;
  }
}

}  // namespace
}  // namespace fiatlux::lint
