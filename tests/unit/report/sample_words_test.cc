// A failing term's worst sample in words: its probe's lights (check::sample_setting) and the
// short vectors of report::worst_words.
#include <gtest/gtest.h>

#include "check/check.h"
#include "report/term_text.h"

namespace fiatlux::report {
namespace {

model::Scene point_light_at(const glm::dvec3& pos) {
  model::Scene s;
  model::PointLight l;
  l.pos = pos;
  s.point_lights.push_back(l);
  return s;
}

TEST(SampleWords, DistanceAndIncidenceOfAPointLight) {
  const auto above = check::sample_setting(point_light_at({0, 0, 3.2}), {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(above, "at 3.2 units from the point light, straight above the surface");
  const auto tilted = check::sample_setting(point_light_at({0, 2, 2}), {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(tilted, "at 2.828 units from the point light, at 45° from the normal");
  const auto behind = check::sample_setting(point_light_at({0, 0, -1}), {0, 0, 0}, {0, 0, 1});
  EXPECT_NE(behind.find("behind the surface"), std::string::npos) << behind;
}

TEST(SampleWords, LightsThatAreOffAreLeftOutAndViewSpaceSaysNothing) {
  auto s = point_light_at({0, 0, 1});
  model::DirLight d;
  d.dir = {0, 0, -1};  // travelling down onto the surface: l = +z
  s.dir_lights.push_back(d);
  s.point_lights[0].on = false;
  EXPECT_EQ(check::sample_setting(s, {0, 0, 0}, {0, 0, 1}),
            "under the directional light straight above the surface");
  s.conventions.view_space = true;
  EXPECT_EQ(check::sample_setting(s, {0, 0, 0}, {0, 0, 1}), "");
}

TEST(SampleWords, TheWorstSampleOnOneLineInShortVectors) {
  check::SampleEval w;
  w.probe = "attenuation.c_0.25";
  w.expected = {0.0641234567, 0.0681234567, 0.0401234567};
  w.got = {0.281234567, 0.281234567, 0.181234567};
  w.ratio = 114123.456;
  const std::string s =
      worst_words(w, "at 3.2 units from the point light, straight above the surface");
  EXPECT_EQ(s,
            "probe attenuation.c_0.25, at 3.2 units from the point light, straight above the "
            "surface: expected (0.06412, 0.06812, 0.04012), got (0.2812, 0.2812, 0.1812), "
            "1.141e+05 times the tolerance");
  EXPECT_NE(worst_words(w).find("at (0, 0, 0) facing (0, 0, 0)"), std::string::npos);
}

}  // namespace
}  // namespace fiatlux::report
