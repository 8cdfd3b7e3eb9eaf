// Hand-computed values for every term of the exact model. Inputs are chosen so that the double
// results are exact (powers of two, 3-4-5 triangles), hence EXPECT_EQ where possible.
#include "model/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_scenes.h"

namespace fiatlux::model {
namespace {

using glm::dvec3;
using testing::max_abs_diff;
using testing::SceneGen;

void expect_vec_eq(const dvec3& want, const dvec3& got) {
  EXPECT_EQ(want.x, got.x);
  EXPECT_EQ(want.y, got.y);
  EXPECT_EQ(want.z, got.z);
}

void expect_vec_near(const dvec3& want, const dvec3& got, double eps = 1e-14) {
  EXPECT_NEAR(want.x, got.x, eps);
  EXPECT_NEAR(want.y, got.y, eps);
  EXPECT_NEAR(want.z, got.z, eps);
}

TEST(GlslPow, DefinedWhereGlslDefinesIt) {
  EXPECT_EQ(glsl_pow(4.0, 0.5), 2.0);
  EXPECT_EQ(glsl_pow(0.5, 3.0), 0.125);
  EXPECT_EQ(glsl_pow(0.0, 2.0), 0.0);
  EXPECT_EQ(glsl_pow(3.0, 0.0), 1.0);
  EXPECT_TRUE(std::isnan(glsl_pow(-2.0, 2.0)));  // llvmpipe at run time: NaN
  EXPECT_TRUE(std::isnan(glsl_pow(0.0, 0.0)));   // undefined in GLSL
  EXPECT_TRUE(std::isnan(glsl_pow(0.0, -1.0)));
}

TEST(Geometry, DirectionalLightVectorPointsAgainstTheTravelDirection) {
  expect_vec_eq(dvec3(0, 0, 1), dir_light_vector(dvec3(0, 0, -2)));
  expect_vec_eq(dvec3(0, 0, -1),
                dir_light_vector(dvec3(0, 0, -2), Variant::of(Deviation::kLightDirSign)));
}

TEST(Geometry, PointLightVectorAndDistance) {
  expect_vec_near(dvec3(0.6, 0.8, 0), point_light_vector(dvec3(4, 6, 1), dvec3(1, 2, 1)), 1e-15);
  EXPECT_EQ(light_distance(dvec3(4, 6, 1), dvec3(1, 2, 1)), 5.0);
}

TEST(Geometry, ViewVectorPointsAtTheEye) {
  expect_vec_eq(dvec3(0, 0, 1), view_vector(dvec3(0, 0, 5), dvec3(0, 0, 1)));
  expect_vec_eq(dvec3(0, 0, -1), view_vector(dvec3(0, 0, 5), dvec3(0, 0, 1),
                                             Variant::of(Deviation::kViewVectorReversed)));
}

TEST(Geometry, ReflectionMirrorsTheIncomingLight) {
  // l = (0.6, 0.8, 0) towards the light, n = +y: the light arrives along −l = (−0.6, −0.8, 0) and
  // leaves mirrored about n as (−0.6, 0.8, 0).
  const dvec3 n(0, 1, 0), l(0.6, 0.8, 0);
  expect_vec_near(dvec3(-0.6, 0.8, 0), reflection(l, n));
  expect_vec_near(dvec3(0.6, -0.8, 0), reflection(l, n, Variant::of(Deviation::kReflectWrongSign)));
}

TEST(Geometry, ReflectionEqualsTheHandBuiltFormOnRandomVectors) {
  // The accepted variant r = 2(n·l)n − l is the same vector, so it needs no flag.
  SceneGen gen(7);
  for (int i = 0; i < 500; ++i) {
    const dvec3 n = gen.unit(), l = gen.unit();
    expect_vec_near(2.0 * glm::dot(n, l) * n - l, reflection(l, n), 1e-15);
    EXPECT_NEAR(glm::length(reflection(l, n)), 1.0, 1e-14);
  }
}

TEST(Geometry, HalfVectorAndSpecularCosine) {
  const dvec3 n(0, 0, 1), l(0.6, 0, 0.8), v(-0.6, 0, 0.8);  // the mirror pair: r = v
  EXPECT_NEAR(specular_cosine(n, l, v), 1.0, 1e-15);
  expect_vec_near(dvec3(0, 0, 1), half_vector(l, v));
  EXPECT_NEAR(specular_cosine(n, l, v, Variant::of(Deviation::kBlinnPhong)), 1.0, 1e-15);
  const dvec3 v2(0, 0, 1);  // r·v = 0.8, n·h = cos(half of acos 0.8) = sqrt(0.9)
  EXPECT_NEAR(specular_cosine(n, l, v2), 0.8, 1e-15);
  EXPECT_NEAR(specular_cosine(n, l, v2, Variant::of(Deviation::kBlinnPhong)), std::sqrt(0.9),
              1e-15);
}

TEST(Terms, Ambient) {
  expect_vec_eq(dvec3(0.125, 0.25, 0.5), ambient_term(dvec3(0.25, 0.5, 1), dvec3(0.5)));
  expect_vec_eq(dvec3(0),
                ambient_term(dvec3(0.25), dvec3(0.5), Variant::of(Deviation::kAmbientMissing)));
}

TEST(Terms, DiffuseAtHalfCosine) {
  // k_d·L_d = (0.5, 0.5, 0.5); n·l = 0.5 exactly.
  const dvec3 kd(0.5, 0.25, 1), ld(1, 2, 0.5);
  const dvec3 n(0, 0, 1), l(std::sqrt(0.75), 0, 0.5);
  expect_vec_eq(dvec3(0.25), diffuse_term(kd, ld, n, l));
  expect_vec_eq(dvec3(0.25), diffuse_term(kd, ld, 0.5));
}

TEST(Terms, DiffuseClampsLightFromBehind) {
  const dvec3 kd(0.5, 0.25, 1), ld(1, 2, 0.5);
  expect_vec_eq(dvec3(0), diffuse_term(kd, ld, -0.5));
  expect_vec_eq(dvec3(-0.25),
                diffuse_term(kd, ld, -0.5, Variant::of(Deviation::kDiffuseUnclamped)));
}

TEST(Terms, SpecularViaReflect) {
  // n = +y, l = (0.6, 0.8, 0) → r = (−0.6, 0.8, 0); v = +y → r·v = 0.8; α = 2 → 0.64.
  const dvec3 n(0, 1, 0), l(0.6, 0.8, 0), v(0, 1, 0);
  const dvec3 ks(1, 0.5, 0.25), ls(0.5, 1, 2);  // k_s·L_s = 0.5
  expect_vec_near(dvec3(0.32), specular_term(ks, ls, 2.0, n, l, v));
  expect_vec_eq(dvec3(0.5 * 0.8 * 0.8 * 0.8), specular_term(ks, ls, 0.8, 3.0, 0.8));
}

TEST(Terms, SpecularClampAndGate) {
  const dvec3 ks(1), ls(1);
  expect_vec_eq(dvec3(0), specular_term(ks, ls, -0.5, 4.0, 0.5));
  EXPECT_TRUE(testing::any_nan(
      specular_term(ks, ls, -0.5, 4.0, 0.5, Variant::of(Deviation::kSpecularUnclamped))));
  // The exact model does not gate by n·l; the textbook form does.
  expect_vec_eq(dvec3(0.0625), specular_term(ks, ls, 0.5, 4.0, -0.1));
  expect_vec_eq(dvec3(0), specular_term(ks, ls, 0.5, 4.0, -0.1,
                                        Variant::of(Deviation::kSpecularGatedByNdotl)));
  expect_vec_eq(dvec3(0.0625), specular_term(ks, ls, 0.5, 4.0, 0.1,
                                             Variant::of(Deviation::kSpecularGatedByNdotl)));
}

TEST(Terms, AttenuationAtDistanceTwo) {
  EXPECT_EQ(attenuation_law(0.5, 2.0), 0.5);  // 1/(0.5·2²)
  EXPECT_EQ(attenuation_factor(0.5, 2.0), 0.5);
  EXPECT_EQ(ambient_attenuation_factor(0.5, 2.0), 1.0);  // ambient is never attenuated
  EXPECT_EQ(attenuation_factor(0.5, 2.0, Variant::of(Deviation::kAttenuationLinear)), 1.0);
  EXPECT_EQ(attenuation_factor(0.5, 2.0, Variant::of(Deviation::kAttenuationMissing)), 1.0);
  EXPECT_EQ(ambient_attenuation_factor(0.5, 2.0, Variant::of(Deviation::kAttenuationOnAmbient)),
            0.5);
  EXPECT_EQ(
      ambient_attenuation_factor(
          0.5, 4.0, Variant::of({Deviation::kAttenuationOnAmbient, Deviation::kAttenuationLinear})),
      0.5);
}

// A spot at (0, 0, 2) shining down −z; the sample at (x, 0, 0) sees it at angle atan(x/2).
SpotCone cone_at(double angle, double cutoff, double exponent, const Variant& variant = {}) {
  const dvec3 pos(0, 0, 2), p(2.0 * std::tan(angle), 0, 0);
  return spot_cone(dvec3(0, 0, -1), point_light_vector(pos, p), cutoff, exponent, variant);
}

TEST(Terms, SpotInsideAndOutsideTheCone) {
  const double a = std::numbers::pi / 6;  // 30°, cos² = 0.75
  const SpotCone in = cone_at(a, 0.6, 2.0);
  EXPECT_NEAR(in.cos_angle, std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(in.angle, a, 1e-14);
  EXPECT_TRUE(in.in_cone);
  EXPECT_NEAR(in.factor, 0.75, 1e-15);
  const SpotCone out = cone_at(a, 0.5, 2.0);
  EXPECT_FALSE(out.in_cone);
  EXPECT_EQ(out.factor, 0.0);
  const SpotCone axis = cone_at(0.0, 0.5, 7.0);
  EXPECT_TRUE(axis.in_cone);
  EXPECT_EQ(axis.factor, 1.0);
}

TEST(Terms, SpotVariantsMoveTheTest) {
  const double a = std::numbers::pi / 6;
  // cutoff_cosine: cos 30° = 0.866 ≥ 0.5 passes although 30° > 0.5 rad (28.6°).
  EXPECT_TRUE(cone_at(a, 0.5, 2.0, Variant::of(Deviation::kCutoffCosine)).in_cone);
  // cutoff_degrees: 0.6 "degrees" is 0.0105 rad.
  EXPECT_FALSE(cone_at(a, 0.6, 2.0, Variant::of(Deviation::kCutoffDegrees)).in_cone);
  EXPECT_NEAR(cone_at(a, 0.6, 2.0, Variant::of(Deviation::kCutoffDegrees)).threshold,
              0.6 * std::numbers::pi / 180, 1e-17);
  // spot_dir_sign: ŝ·l = −cos 30°, the angle is 150°.
  const SpotCone flipped = cone_at(a, 0.6, 2.0, Variant::of(Deviation::kSpotDirSign));
  EXPECT_NEAR(flipped.cos_angle, -std::sqrt(0.75), 1e-15);
  EXPECT_FALSE(flipped.in_cone);
  EXPECT_EQ(cone_at(a, 0.6, 2.0, Variant::of(Deviation::kSpotExponentMissing)).factor, 1.0);
}

// Three lights, one per colour channel, at the origin with n = +z and the eye on the axis, so that
// l = v = r = n for all of them and every value is exact.
Scene channel_scene() {
  Scene s;
  s.material = Material{dvec3(1), dvec3(1), dvec3(1), 8.0};
  s.eye = dvec3(0, 0, 4);
  s.dir_lights.push_back(DirLight{.dir = dvec3(0, 0, -1),
                                  .ambient = dvec3(0.125, 0, 0),
                                  .diffuse = dvec3(0.5, 0, 0),
                                  .specular = dvec3(0.25, 0, 0)});
  s.point_lights.push_back(PointLight{.pos = dvec3(0, 0, 2),
                                      .ambient = dvec3(0, 0.125, 0),
                                      .diffuse = dvec3(0, 0.5, 0),
                                      .specular = dvec3(0, 0.25, 0),
                                      .attenuation = 0.5});
  s.spot_lights.push_back(SpotLight{.pos = dvec3(0, 0, 2),
                                    .dir = dvec3(0, 0, -1),
                                    .cutoff = 0.5,
                                    .exponent = 3.0,
                                    .ambient = dvec3(0, 0, 0.25),
                                    .diffuse = dvec3(0, 0, 1),
                                    .specular = dvec3(0, 0, 1),
                                    .attenuation = 1.0});
  return s;
}

TEST(Shade, SumOverLightsWithBreakdown) {
  const Shading sh = shade(channel_scene(), Surface{dvec3(0), dvec3(0, 0, 1)});
  ASSERT_EQ(sh.lights.size(), 3u);
  // red: 0.125 + 0.5 + 0.25; green: 0.125 + 0.5·(0.5 + 0.25); blue: 0.25 + 0.25·(1 + 1).
  expect_vec_eq(dvec3(0.875, 0.5, 0.75), sh.total);
  expect_vec_eq(dvec3(0.125, 0.125, 0.25), sh.ambient);
  expect_vec_eq(dvec3(0.5, 0.25, 0.25), sh.diffuse);
  expect_vec_eq(dvec3(0.25, 0.125, 0.25), sh.specular);
  expect_vec_eq(dvec3(0, 0, 1), sh.v);

  const LightTerms& d = sh.lights[0];
  EXPECT_EQ(d.kind, LightKind::Directional);
  EXPECT_EQ(d.n_dot_l, 1.0);
  EXPECT_EQ(d.spec_cos, 1.0);
  EXPECT_EQ(d.distance, 0.0);
  EXPECT_EQ(d.attenuation, 1.0);
  const LightTerms& p = sh.lights[1];
  EXPECT_EQ(p.kind, LightKind::Point);
  EXPECT_EQ(p.distance, 2.0);
  EXPECT_EQ(p.attenuation, 0.5);
  expect_vec_eq(dvec3(0, 0.125 + 0.25 + 0.125, 0), p.total());
  const LightTerms& s = sh.lights[2];
  EXPECT_EQ(s.kind, LightKind::Spot);
  EXPECT_EQ(s.attenuation, 0.25);
  EXPECT_EQ(s.cone.cos_angle, 1.0);
  EXPECT_EQ(s.cone.angle, 0.0);
  EXPECT_TRUE(s.cone.in_cone);
  EXPECT_EQ(s.cone.factor, 1.0);
}

// Each positional light follows its own law: the point light's quadratic 1/(k_c + k_l d + k_q d²)
// with its ambient attenuated, the spot's none (the factor 1, whatever its coefficients).
TEST(Shade, EachLightFollowsItsOwnLaw) {
  Scene s = channel_scene();
  s.conventions.point = {AttenuationLaw::kQuadratic, true};
  s.conventions.spot = {AttenuationLaw::kNone, false};
  s.point_lights[0].constant = 1.0;  // d = 2: 1/(1 + 0.5·2 + 0.5·4) = 1/4
  s.point_lights[0].linear = 0.5;
  s.point_lights[0].quadratic = 0.5;
  s.spot_lights[0].attenuation = 0.125;  // unused under "none"
  const Shading sh = shade(s, Surface{dvec3(0), dvec3(0, 0, 1)});
  ASSERT_EQ(sh.lights.size(), 3u);
  const LightTerms& p = sh.lights[1];
  EXPECT_EQ(p.attenuation, 0.25);
  EXPECT_EQ(p.ambient_attenuation, 0.25);
  expect_vec_eq(dvec3(0, 0.25 * (0.125 + 0.5 + 0.25), 0), p.total());
  const LightTerms& spot = sh.lights[2];
  EXPECT_EQ(spot.attenuation, 1.0);
  EXPECT_EQ(spot.ambient_attenuation, 1.0);
  expect_vec_eq(dvec3(0, 0, 0.25 + 1 + 1), spot.total());
  // The attenuation deviations change the point light only: the spot has nothing to get wrong.
  for (auto d : {Deviation::kAttenuationMissing, Deviation::kAttenuationLinear,
                 Deviation::kAttenuationTermsSwapped, Deviation::kAttenuationOnAmbient}) {
    const Shading v = shade(s, Surface{dvec3(0), dvec3(0, 0, 1)}, Variant::of(d));
    EXPECT_EQ(v.lights[2].attenuation, 1.0) << deviation_id(d);
    EXPECT_EQ(v.lights[2].ambient_attenuation, 1.0) << deviation_id(d);
  }
  EXPECT_EQ(shade(s, Surface{dvec3(0), dvec3(0, 0, 1)}, Variant::of(Deviation::kAttenuationMissing))
                .lights[1]
                .attenuation,
            1.0);
  // Which mistakes each light can have: none of the law's for the spot, the quadratic law's for
  // the point; the conventions as a whole have those some light can have.
  const Conventions& c = s.conventions;
  EXPECT_FALSE(deviation_applies(Deviation::kAttenuationMissing, c, LightKind::Spot));
  EXPECT_FALSE(deviation_applies(Deviation::kAttenuationOnAmbient, c, LightKind::Spot));
  EXPECT_TRUE(deviation_applies(Deviation::kAttenuationTermsSwapped, c, LightKind::Point));
  EXPECT_FALSE(deviation_applies(Deviation::kAttenuationOnAmbient, c, LightKind::Point));
  EXPECT_TRUE(deviation_applies(Deviation::kAmbientNotAttenuated, c, LightKind::Point));
  EXPECT_FALSE(deviation_applies(Deviation::kAttenuationMissing, c, LightKind::Directional));
  EXPECT_TRUE(deviation_applies(Deviation::kAttenuationTermsSwapped, c));
  EXPECT_FALSE(deviation_applies(Deviation::kAttenuationSquared, c));
  Conventions none;
  none.set_attenuation(AttenuationLaw::kNone);
  for (auto d : {Deviation::kAttenuationMissing, Deviation::kAttenuationLinear,
                 Deviation::kAttenuationSquared, Deviation::kAttenuationTermsSwapped,
                 Deviation::kAttenuationOnAmbient, Deviation::kAmbientNotAttenuated})
    EXPECT_FALSE(deviation_applies(d, none)) << deviation_id(d);
}

TEST(Shade, OutsideTheConeOnlyAmbientRemains) {
  Scene s = channel_scene();
  s.spot_lights[0].dir = dvec3(1, 0, 0);  // pointing sideways: the sample is 90° off axis
  const Shading sh = shade(s, Surface{dvec3(0), dvec3(0, 0, 1)});
  EXPECT_FALSE(sh.lights[2].cone.in_cone);
  expect_vec_eq(dvec3(0, 0, 0.25), sh.lights[2].total());
}

TEST(Shade, LightOffContributesNothing) {
  Scene s = channel_scene();
  s.point_lights[0].on = false;
  const Shading sh = shade(s, Surface{dvec3(0), dvec3(0, 0, 1)});
  EXPECT_FALSE(sh.lights[1].contributes);
  expect_vec_eq(dvec3(0), sh.lights[1].total());
  expect_vec_eq(dvec3(0.875, 0, 0.75), sh.total);
  const Shading ignored =
      shade(s, Surface{dvec3(0), dvec3(0, 0, 1)}, Variant::of(Deviation::kLightOnIgnored));
  expect_vec_eq(dvec3(0.875, 0.5, 0.75), ignored.total);
}

TEST(Shade, TotalIsTheSumOfTheLightsOnRandomScenes) {
  SceneGen gen(11);
  for (int i = 0; i < 200; ++i) {
    const Scene s = gen.scene(true);
    const Shading sh = shade(s, gen.surface());
    dvec3 sum(0);
    for (const LightTerms& t : sh.lights) sum += t.total();
    EXPECT_LT(max_abs_diff(sum, sh.total), 1e-12);
    // Each term evaluated alone on the breakdown's vectors gives the breakdown's value.
    const LightTerms& d = sh.lights[0];
    if (d.contributes) {
      const DirLight& dl = s.dir_lights[0];
      expect_vec_near(diffuse_term(s.material.diffuse, dl.diffuse, sh.n, d.l), d.diffuse);
      expect_vec_near(
          specular_term(s.material.specular, dl.specular, s.material.shininess, sh.n, d.l, sh.v),
          d.specular, 1e-12);
    }
  }
}

}  // namespace
}  // namespace fiatlux::model
