#include "model/half.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "model/reference.h"

namespace fiatlux::model {
namespace {

TEST(Half, RoundsToBinary16) {
  EXPECT_EQ(to_half(1.0), 1.0);
  EXPECT_EQ(to_half(65504.0), 65504.0);  // the largest half
  EXPECT_TRUE(std::isinf(to_half(70000.0)));
  EXPECT_EQ(to_half(1.0 / 3.0), 0.333251953125);  // 11 significant bits
  EXPECT_EQ(to_half(2049.0), 2048.0);             // a tie goes to the even neighbour
  EXPECT_EQ(to_half(2051.0), 2052.0);
  EXPECT_EQ(to_half(-0.1), -0.0999755859375);
  EXPECT_EQ(to_half(std::ldexp(1.0, -24)), std::ldexp(1.0, -24));  // the smallest subnormal
  EXPECT_EQ(to_half(1e-8), 0.0);
}

Scene one_point_light(double shininess) {
  Scene s;
  s.material.ambient = {0.1, 0.1, 0.1};
  s.material.diffuse = {0.6, 0.5, 0.4};
  s.material.specular = {0.5, 0.5, 0.5};
  s.material.shininess = shininess;
  s.eye = {0.0, 0.0, 5.0};
  PointLight p;
  p.pos = {0.3, 0.2, 3.0};
  p.ambient = {0.2, 0.2, 0.2};
  p.diffuse = {0.8, 0.8, 0.8};
  p.specular = {1.0, 1.0, 1.0};
  p.attenuation = 0.1;
  s.point_lights = {p};
  return s;
}

TEST(Half, CloseToTheModelWhereHalfSuffices) {
  const Scene s = one_point_light(8.0);
  const Surface at{{0.1, -0.2, 0.0}, glm::normalize(glm::dvec3(0.1, 0.2, 1.0))};
  const glm::dvec3 exact = shade(s, at).total;
  const glm::dvec3 half = shade_half(s, at);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(half[k], exact[k], 4e-3 * std::max(1.0, exact[k])) << k;
    EXPECT_NE(half[k], exact[k]) << k;  // but not equal: it did round
  }
}

TEST(Half, ASharpHighlightLosesFarMoreThanFloat32Would) {
  // Near the highlight with α = 200, r·v rounded to 11 bits moves pow(r·v, α) by percents.
  Scene s = one_point_light(200.0);
  s.point_lights[0].pos = {0.0, 0.0, 3.0};
  const Surface at{{0.011, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  const double exact = shade(s, at).total.x, half = shade_half(s, at).x;
  EXPECT_GT(std::fabs(half - exact), 1e-3);
  EXPECT_LT(std::fabs(half - exact), 0.5 * exact);
}

}  // namespace
}  // namespace fiatlux::model
