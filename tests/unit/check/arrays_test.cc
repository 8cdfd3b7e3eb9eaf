// Arrays of lights with a count uniform (tests/arrays/spec.json): every element is checked on its
// own, and a shader that only ever reads element 0 fails with that named.
#include <gtest/gtest.h>

#include <algorithm>

#include "check/check.h"
#include "spec/scenes.h"

namespace fiatlux::check {
namespace {

const std::string kDir = std::string(FIATLUX_SOURCE_DIR) + "/tests/arrays/";

CheckResult check_dir(const std::string& dir, const std::string& scene = "") {
  auto spec = spec::load_spec(kDir + "spec.json");
  EXPECT_TRUE(spec.ok()) << (spec.ok() ? "" : spec.error().format());
  if (!scene.empty()) spec = spec::select_scene(*spec, scene);
  auto vs = load_text_file(kDir + dir + "/shader.vert", "v");
  auto fs = load_text_file(kDir + dir + "/shader.frag", "f");
  CheckOptions o;
  o.quality = Quality::Quick;
  return run_check(*spec, *vs, *fs, o);
}

const TermResult* term(const CheckResult& r, const std::string& id) {
  for (const auto& t : r.terms)
    if (t.id == id) return &t;
  return nullptr;
}

TEST(Arrays, TheLoopOverTheCountPasses) {
  for (const char* scene : {"", "two_points"}) {
    auto r = check_dir("correct", scene);
    if (r.verdict == Verdict::Error) GTEST_SKIP() << r.error;
    EXPECT_EQ(r.verdict, Verdict::Pass) << scene;
    ASSERT_NE(term(r, "elements"), nullptr);
    EXPECT_EQ(term(r, "elements")->status, TermStatus::Pass);
    // Elements 1 and 2 alone, then all together (3 probes); 1 and all in the two-light scene.
    EXPECT_EQ(term(r, "elements")->probes.size(), std::string(scene).empty() ? 3u : 2u);
  }
}

TEST(Arrays, ReadingOnlyElementZeroFailsAndIsNamed) {
  auto r = check_dir("first_element_only");
  if (r.verdict == Verdict::Error) GTEST_SKIP() << r.error;
  const auto* t = term(r, "elements");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->status, TermStatus::Fail);
  ASSERT_TRUE(t->diagnosis.has_value());
  const auto& m = t->diagnosis->mistakes;
  EXPECT_NE(std::find(m.begin(), m.end(), "first_element_only"), m.end())
      << t->diagnosis->explanation;
  // Element 0 is right: every other term passes.
  for (const auto& other : r.terms) {
    if (other.id != "elements") {
      EXPECT_NE(other.status, TermStatus::Fail) << other.id;
    }
  }
}

}  // namespace
}  // namespace fiatlux::check
