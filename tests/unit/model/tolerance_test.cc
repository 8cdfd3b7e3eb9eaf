// The per-sample bound: it grows where float32 loses precision, stays finite where derivatives
// blow up, flags discontinuities, and covers an honest float32 evaluation of the same formula.
#include "model/tolerance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <numbers>

#include "model/reference.h"
#include "test_scenes.h"

namespace fiatlux::model {
namespace {

using glm::dvec3;
using testing::SceneGen;

const dvec3 kWhite(1.0);

// One white directional light at angle θ from n = +z, eye straight above: r is l mirrored about
// n and v = n, so r·v = n·l = cos θ.
Scene highlight_scene(double cos_theta, double shininess) {
  Scene s;
  s.material = Material{dvec3(0), kWhite, kWhite, shininess};
  s.eye = dvec3(0, 0, 5);
  const double sin_theta = std::sqrt(1.0 - cos_theta * cos_theta);
  s.dir_lights.push_back(DirLight{
      .dir = -dvec3(sin_theta, 0, cos_theta), .diffuse = dvec3(0.5), .specular = dvec3(0.5)});
  return s;
}
const Surface kOrigin{dvec3(0), dvec3(0, 0, 1)};

TEST(Tolerance, SpecularBoundGrowsWithShininess) {
  // At the highlight's peak (r·v = 1, the value 1 for every α) the absolute bound grows with α;
  // off the peak the value falls with α, but the bound relative to it still grows.
  double previous_peak = 0.0, previous_relative = 0.0;
  double diffuse_bound = -1.0;
  for (double alpha : {1.0, 8.0, 64.0, 512.0, 4096.0}) {
    SCOPED_TRACE(alpha);
    const Tolerance peak = tolerance(highlight_scene(1.0, alpha), kOrigin);
    ASSERT_FALSE(peak.undecidable) << peak.reasons();
    EXPECT_GT(peak.lights[0].specular.x, previous_peak);
    previous_peak = peak.lights[0].specular.x;

    const Scene s = highlight_scene(0.999, alpha);
    const Shading sh = shade(s, kOrigin);
    const Tolerance t = tolerance(s, kOrigin, sh);
    ASSERT_FALSE(t.undecidable) << t.reasons();
    const double relative =
        (t.lights[0].specular.x - ToleranceConfig{}.absolute_floor) / sh.lights[0].specular.x;
    EXPECT_GT(relative, previous_relative);
    previous_relative = relative;
    if (diffuse_bound < 0) diffuse_bound = t.lights[0].diffuse.x;
    EXPECT_EQ(t.lights[0].diffuse.x, diffuse_bound);  // α does not touch the diffuse term
  }
}

TEST(Tolerance, SpecularBoundCoversTheMeasuredLlvmpipePowError) {
  // docs/PLATFORM.md: pow(x, α) is off by 8e−7 (α = 1), 6.4e−6 (64), 1.0e−4 (1000), 1.0e−3 (10000).
  const std::pair<double, double> measured[] = {
      {1, 8e-7}, {64, 6.4e-6}, {1000, 1.0e-4}, {10000, 1.0e-3}};
  for (const auto& [alpha, rel] : measured) {
    const Scene s = highlight_scene(0.9999, alpha);
    const Shading sh = shade(s, kOrigin);
    const Tolerance t = tolerance(s, kOrigin, sh);
    const double value = sh.lights[0].specular.x;
    ASSERT_GT(value, 0.0);
    EXPECT_GE(t.lights[0].specular.x, rel * value) << alpha;
    EXPECT_LT(t.lights[0].specular.x, 0.5 * value + 1e-6) << alpha;  // still says something
  }
}

TEST(Tolerance, FractionalShininessNearZeroStaysFinite) {
  // x^0.5 has an infinite derivative at 0: the bound is the interval image, at most δx^α.
  for (double rv : {0.0, 1e-12, 1e-9, 1e-6}) {
    const Scene s = highlight_scene(rv, 0.5);
    const Shading sh = shade(s, kOrigin);
    const Tolerance t = tolerance(s, kOrigin, sh);
    EXPECT_TRUE(std::isfinite(t.bound.x)) << rv;
    EXPECT_LT(t.lights[0].specular.x, 0.05) << rv;
    EXPECT_GE(t.lights[0].specular.x, std::sqrt(rv) * 0.5 * 1e-6) << rv;
    EXPECT_FALSE(t.undecidable) << rv << " " << t.reasons();
  }
}

TEST(Tolerance, KinksAreNotDiscontinuities) {
  // n·l = 0 (diffuse kink) and r·v = 0 (specular kink) are continuous.
  for (double c : {0.0, 1e-9, -1e-9}) {
    EXPECT_FALSE(tolerance(highlight_scene(c, 16.0), kOrigin).undecidable) << c;
  }
}

// A spot at (0, 0, 2) aimed down −z, cutoff 0.5 rad; the sample sits `angle` off the axis.
Scene spot_scene(bool lit = true) {
  Scene s;
  s.material = Material{kWhite, kWhite, kWhite, 8.0};
  s.eye = dvec3(0, 0, 5);
  s.spot_lights.push_back(SpotLight{.pos = dvec3(0, 0, 2),
                                    .dir = dvec3(0, 0, -1),
                                    .cutoff = 0.5,
                                    .exponent = 2.0,
                                    .ambient = dvec3(0.1),
                                    .diffuse = lit ? dvec3(0.5) : dvec3(0),
                                    .specular = lit ? dvec3(0.5) : dvec3(0),
                                    .attenuation = 0.25});
  return s;
}
Surface off_axis(double angle) {
  return Surface{dvec3(2.0 * std::tan(angle), 0, 0), dvec3(0, 0, 1)};
}

TEST(Tolerance, UndecidableAtTheConeEdge) {
  const Scene s = spot_scene();
  for (double offset : {0.0, 1e-5, -1e-5, 1.5e-4, -1.5e-4}) {
    const Tolerance t = tolerance(s, off_axis(0.5 + offset));
    EXPECT_TRUE(t.undecidable) << offset;
    EXPECT_TRUE(t.cone_edge) << offset;
    EXPECT_EQ(t.reasons(), "cone_edge");
  }
  for (double offset : {1e-2, -1e-2}) {
    EXPECT_FALSE(tolerance(s, off_axis(0.5 + offset)).undecidable) << offset;
  }
  // With nothing to switch on or off at the edge (ambient only), the edge is harmless.
  EXPECT_FALSE(tolerance(spot_scene(false), off_axis(0.5)).undecidable);
}

TEST(Tolerance, ConeEdgeFollowsTheVariant) {
  const Scene s = spot_scene();
  const Variant cosine = Variant::of(Deviation::kCutoffCosine);  // edge where ŝ·(−l) = 0.5
  const double edge = std::acos(0.5);
  EXPECT_TRUE(tolerance(s, off_axis(edge + 1e-6), cosine).cone_edge);
  EXPECT_FALSE(tolerance(s, off_axis(edge + 1e-3), cosine).undecidable);
  EXPECT_FALSE(tolerance(s, off_axis(0.5), cosine).undecidable);  // the exact edge is not its edge
  EXPECT_FALSE(tolerance(s, off_axis(edge + 1e-6)).undecidable);  // and vice versa
  const Variant degrees = Variant::of(Deviation::kCutoffDegrees);
  EXPECT_TRUE(tolerance(s, off_axis(0.5 * std::numbers::pi / 180), degrees).cone_edge);
}

TEST(Tolerance, TextbookGateIsADiscontinuityAtGrazingLight) {
  // l = +x grazing, eye along −x: r = −l = v, so the ungated specular is at its peak.
  Scene s;
  s.material = Material{dvec3(0), kWhite, kWhite, 8.0};
  s.eye = dvec3(-5, 0, 0);
  s.dir_lights.push_back(
      DirLight{.dir = dvec3(-1, 0, 1e-9), .diffuse = dvec3(0.5), .specular = dvec3(0.5)});
  const Tolerance gated = tolerance(s, kOrigin, Variant::of(Deviation::kSpecularGatedByNdotl));
  EXPECT_TRUE(gated.specular_gate_edge);
  EXPECT_TRUE(gated.undecidable);
  EXPECT_FALSE(tolerance(s, kOrigin).undecidable);  // the exact model has no gate
}

TEST(Tolerance, UndefinedPowIsUndecidable) {
  const Variant unclamped = Variant::of(Deviation::kSpecularUnclamped);
  // A light from the side and the eye opposite: r·v < 0 while n·l > 0.
  Scene side = highlight_scene(0.6, 8.0);
  side.eye = dvec3(5, 0, 0.1);
  EXPECT_TRUE(tolerance(side, kOrigin, unclamped).glsl_undefined);
  EXPECT_FALSE(tolerance(side, kOrigin).undecidable);
  EXPECT_TRUE(
      tolerance(highlight_scene(1e-12, 8.0), kOrigin, unclamped).glsl_undefined);  // within δ of 0
  EXPECT_FALSE(tolerance(highlight_scene(0.5, 8.0), kOrigin, unclamped).undecidable);
  // The exact model is fine with r·v < 0 (light from below: r·v = n·l = cos 2 here)...
  EXPECT_FALSE(tolerance(highlight_scene(std::cos(2.0), 8.0), kOrigin).undecidable);
  // ...but α = 0 makes pow(0, 0) undefined wherever the clamp bites.
  Scene zero = highlight_scene(0.6, 0.0);
  zero.eye = dvec3(5, 0, 0.1);
  EXPECT_TRUE(tolerance(zero, kOrigin).glsl_undefined);
}

TEST(Tolerance, DegenerateGeometryAndOverflow) {
  Scene s = spot_scene();
  s.spot_lights[0].pos = dvec3(0);  // the light sits on the sample
  EXPECT_TRUE(tolerance(s, kOrigin).degenerate);
  Scene eye_on_surface = spot_scene();
  eye_on_surface.eye = dvec3(0);
  EXPECT_TRUE(tolerance(eye_on_surface, kOrigin).degenerate);
  Scene bright = spot_scene();
  bright.spot_lights[0].attenuation = 1e-40;
  EXPECT_TRUE(tolerance(bright, kOrigin).out_of_range);
}

TEST(Tolerance, OffLightsAddOnlyTheFloor) {
  Scene s = spot_scene();
  s.spot_lights[0].on = false;
  const Tolerance t = tolerance(s, kOrigin);
  EXPECT_EQ(t.bound, dvec3(ToleranceConfig{}.absolute_floor));
  ToleranceConfig loose;
  loose.absolute_floor = 1e-3;
  EXPECT_EQ(tolerance(s, kOrigin, Variant(), loose).bound, dvec3(1e-3));
}

// The exact model evaluated in float32 the way a correct shader does, inputs rounded to float.
glm::vec3 shade_float(const Scene& s, const Surface& surf) {
  const auto f = [](const dvec3& v) { return glm::vec3(v); };
  const auto f1 = [](double x) { return static_cast<float>(x); };
  const glm::vec3 p = f(surf.p), n = glm::normalize(f(surf.n)), e = f(s.eye);
  const glm::vec3 v = glm::normalize(e - p);
  const Material& m = s.material;
  glm::vec3 total(0.0f);
  const auto add = [&](const glm::vec3& l, const dvec3& la, const dvec3& ld, const dvec3& ls,
                       float scale) {
    const glm::vec3 r = glm::reflect(-l, n);
    const float nl = std::max(glm::dot(n, l), 0.0f);
    const float spec = std::pow(std::max(glm::dot(r, v), 0.0f), f1(m.shininess));
    total +=
        f(m.ambient) * f(la) + scale * (f(m.diffuse) * f(ld) * nl + f(m.specular) * f(ls) * spec);
  };
  for (const DirLight& d : s.dir_lights)
    add(-glm::normalize(f(d.dir)), d.ambient, d.diffuse, d.specular, 1.0f);
  for (const PointLight& pl : s.point_lights) {
    const glm::vec3 to = f(pl.pos) - p;
    const float d = glm::length(to);
    add(glm::normalize(to), pl.ambient, pl.diffuse, pl.specular,
        1.0f / (f1(pl.attenuation) * d * d));
  }
  for (const SpotLight& sl : s.spot_lights) {
    const glm::vec3 to = f(sl.pos) - p;
    const float d = glm::length(to);
    const glm::vec3 l = glm::normalize(to);
    const float c = glm::dot(glm::normalize(f(sl.dir)), -l);
    const bool in = std::acos(std::clamp(c, -1.0f, 1.0f)) <= f1(sl.cutoff);
    const float sf = in ? std::pow(c, f1(sl.exponent)) : 0.0f;
    add(l, sl.ambient, in ? sl.diffuse : dvec3(0), in ? sl.specular : dvec3(0),
        1.0f / (f1(sl.attenuation) * d * d) * sf);
  }
  return total;
}

TEST(Tolerance, CoversAFloat32EvaluationOfTheSameFormula) {
  SceneGen gen(167);
  int decided = 0;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Scene s = gen.scene();
    const Surface surf = gen.surface();
    const Shading sh = shade(s, surf);
    const Tolerance t = tolerance(s, surf, sh);
    if (t.undecidable) continue;
    ++decided;
    const Comparison c = compare(sh.total, dvec3(shade_float(s, surf)), t.bound, false);
    EXPECT_TRUE(c.pass) << "sample " << i << " ratio " << c.ratio;
    worst = std::max(worst, c.ratio);
  }
  EXPECT_GT(decided, 2900);  // cone edges are rare
  ::testing::Test::RecordProperty("worst_ratio", std::to_string(worst));
  std::printf("float32 evaluation: worst |error|/bound = %.3g over %d samples\n", worst, decided);
}

TEST(Compare, WithinAndBeyondTheBound) {
  const dvec3 bound(1e-4);
  EXPECT_TRUE(compare(dvec3(0.5), dvec3(0.5 + 9e-5, 0.5, 0.5 - 9e-5), bound, false).pass);
  const Comparison fail = compare(dvec3(0.5), dvec3(0.5, 0.5 + 2e-4, 0.5), bound, false);
  EXPECT_FALSE(fail.pass);
  EXPECT_NEAR(fail.ratio, 2.0, 1e-9);
  EXPECT_NEAR(fail.error.y, 2e-4, 1e-12);
}

TEST(Compare, NonFiniteAlwaysFails) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const dvec3 huge(1e300);
  EXPECT_TRUE(compare(dvec3(0.5), dvec3(0.5, nan, 0.5), huge, true).got_non_finite);
  EXPECT_FALSE(compare(dvec3(0.5), dvec3(0.5, nan, 0.5), huge, true).pass);
  EXPECT_FALSE(compare(dvec3(0.5), dvec3(inf, 0.5, 0.5), huge, true).pass);
  const Comparison both = compare(dvec3(nan), dvec3(nan), huge, true);
  EXPECT_FALSE(both.pass);
  EXPECT_TRUE(both.expected_non_finite);
}

TEST(Compare, AcceptsTheShadersFinalClamp) {
  const dvec3 bound(1e-5);
  const dvec3 expected(1.5, 0.5, -0.2);  // the reference is unclamped
  const Comparison clamped = compare(expected, dvec3(1.0, 0.5, 0.0), bound, true);
  EXPECT_TRUE(clamped.pass);
  EXPECT_TRUE(clamped.clamped);
  EXPECT_FALSE(compare(expected, dvec3(1.0, 0.5, 0.0), bound, false).pass);
  const Comparison direct = compare(expected, expected, bound, true);
  EXPECT_TRUE(direct.pass);
  EXPECT_FALSE(direct.clamped);
  // All or nothing: a colour clamped in one component but not another is no shader's output.
  EXPECT_FALSE(compare(expected, dvec3(1.5, 0.5, 0.0), bound, true).pass);
  EXPECT_TRUE(compare(expected, dvec3(1.0 + 5e-6, 0.5, 0.0), bound, true).pass);
}

}  // namespace
}  // namespace fiatlux::model
