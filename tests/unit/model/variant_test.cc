// Variant ids, and that every flag changes the model exactly where it should.
#include "model/variant.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "model/reference.h"
#include "test_scenes.h"

namespace fiatlux::model {
namespace {

using glm::dvec3;
using testing::any_nan;
using testing::max_abs_diff;
using testing::SceneGen;

TEST(DeviationIds, AreExactlyModelMdsFormulaIdsPlusTheAcceptedVariant) {
  // docs/MODEL.md "Known mistakes", less the three that change the inputs rather than the formula.
  const std::set<std::string> want = {
      "diffuse_unclamped", "specular_unclamped", "reflect_wrong_sign", "view_vector_reversed",
      "blinn_phong", "light_dir_sign", "attenuation_missing", "attenuation_linear",
      "attenuation_on_ambient", "cutoff_cosine", "cutoff_degrees", "spot_exponent_missing",
      "spot_dir_sign", "light_on_ignored", "ambient_missing", "specular_gated_by_ndotl",
      // docs/CONVENTIONS.md: the mistakes that only exist under another convention.
      "phong_instead_of_blinn", "ambient_not_attenuated", "attenuation_squared",
      "attenuation_terms_swapped", "cutoff_not_converted", "cutoff_cosine_as_angle",
      "spot_edge_hard", "spot_intensity_unclamped",
      // A direction uniform used without normalize() (probes set non-unit lengths).
      "dir_not_normalized", "spot_dir_not_normalized",
      // The substitution rules (check/substitutions.cc): one input or factor swapped.
      "ambient_uses_kd", "specular_uses_kd", "specular_uses_light_diffuse", "diffuse_toward_eye",
      "specular_times_ndotl", "diffuse_missing", "specular_missing", "cone_inverted",
      "cone_full_angle"};
  std::set<std::string> got;
  for (Deviation d : all_deviations()) {
    const std::string id = deviation_id(d);
    EXPECT_TRUE(got.insert(id).second) << "duplicate id " << id;
    EXPECT_EQ(deviation_from_id(id), d);
    EXPECT_STRNE(deviation_summary(d), "");
  }
  EXPECT_EQ(got, want);
  for (const char* input_mistake :
       {"normal_matrix_missing", "no_normalize_normal", "gouraud", "", "Blinn_Phong"}) {
    EXPECT_FALSE(deviation_from_id(input_mistake).has_value()) << input_mistake;
  }
  EXPECT_STREQ(deviation_id(Deviation::kCount), "");
  EXPECT_FALSE(Variant().set(Deviation::kCount).has(Deviation::kCount));
  EXPECT_TRUE(Variant().set(Deviation::kCount).exact());
}

TEST(DeviationIds, OnlyTheTextbookGateIsAccepted) {
  for (Deviation d : all_deviations()) {
    EXPECT_EQ(deviation_is_accepted(d), d == Deviation::kSpecularGatedByNdotl) << deviation_id(d);
  }
  EXPECT_TRUE(Variant().acceptable());
  EXPECT_TRUE(Variant::of(Deviation::kSpecularGatedByNdotl).acceptable());
  EXPECT_FALSE(
      Variant::of({Deviation::kSpecularGatedByNdotl, Deviation::kBlinnPhong}).acceptable());
}

TEST(VariantText, RoundTrips) {
  EXPECT_EQ(Variant().to_string(), "exact");
  EXPECT_TRUE(Variant().exact());
  const Variant v = Variant::of({Deviation::kLightDirSign, Deviation::kBlinnPhong});
  EXPECT_EQ(v.to_string(), "blinn_phong+light_dir_sign");  // declaration order, not insertion
  EXPECT_EQ(Variant::parse("light_dir_sign+blinn_phong"), v);
  EXPECT_EQ(Variant::parse("exact"), Variant());
  EXPECT_FALSE(Variant::parse("").has_value());
  EXPECT_FALSE(Variant::parse("blinn_phong+").has_value());
  EXPECT_FALSE(Variant::parse("gouraud").has_value());
  for (Deviation d : all_deviations()) {
    EXPECT_EQ(Variant::parse(Variant::of(d).to_string()), Variant::of(d));
  }
  EXPECT_EQ(v.deviations(),
            (std::vector<Deviation>{Deviation::kBlinnPhong, Deviation::kLightDirSign}));
}

// --- Every flag matters where it should and nowhere else -----------------------------------------

struct Sample {
  Scene scene;
  Surface surface{dvec3(0), dvec3(0, 0, 1)};
};

const dvec3 kWhite(1.0);

// Lights at the origin sample with n = +z; the eye straight above unless moved.
Sample with_dir(const dvec3& dir, bool ambient = true) {
  Sample s;
  s.scene.material = Material{kWhite, kWhite, kWhite, 4.0};
  s.scene.eye = dvec3(0, 0, 5);
  s.scene.dir_lights.push_back(DirLight{.dir = dir,
                                        .ambient = ambient ? dvec3(0.1) : dvec3(0),
                                        .diffuse = dvec3(0.5),
                                        .specular = dvec3(0.5)});
  return s;
}

Sample with_point(const dvec3& pos, double c) {
  Sample s;
  s.scene.material = Material{kWhite, kWhite, kWhite, 4.0};
  s.scene.eye = dvec3(1, 0, 5);
  s.scene.point_lights.push_back(PointLight{.pos = pos,
                                            .ambient = dvec3(0.1),
                                            .diffuse = dvec3(0.5),
                                            .specular = dvec3(0.5),
                                            .attenuation = c});
  return s;
}

// A spot at (0, 0, 2) aimed down −z; the sample sits at `angle` off its axis.
Sample with_spot(double angle, double cutoff, double exponent, bool lit = true) {
  Sample s;
  s.scene.material = Material{kWhite, kWhite, kWhite, 4.0};
  s.scene.eye = dvec3(0, 0, 5);
  s.scene.spot_lights.push_back(SpotLight{.pos = dvec3(0, 0, 2),
                                          .dir = dvec3(0, 0, -1),
                                          .cutoff = cutoff,
                                          .exponent = exponent,
                                          .ambient = dvec3(0.1),
                                          .diffuse = lit ? dvec3(0.5) : dvec3(0),
                                          .specular = lit ? dvec3(0.5) : dvec3(0),
                                          .attenuation = 0.25});
  s.surface.p = dvec3(2.0 * std::tan(angle), 0, 0);
  return s;
}

struct FlagCase {
  Deviation deviation;
  Sample sensitive;    // the variant's colour differs from the exact one (or is NaN)
  Sample insensitive;  // the variant's colour is bit-for-bit the exact one
};

std::vector<FlagCase> flag_cases() {
  using D = Deviation;
  std::vector<FlagCase> cases;
  // Light from below the surface.
  cases.push_back(
      {D::kDiffuseUnclamped, with_dir(dvec3(0, 0.6, 0.8)), with_dir(dvec3(0, 0.6, -0.8))});
  {
    // r·v < 0 → NaN; r·v > 0 is untouched.
    Sample grazing = with_dir(dvec3(-0.8, 0, -0.6));
    grazing.scene.eye = dvec3(5, 0, 0.1);  // r = (−0.8, 0, 0.6), v ≈ +x
    cases.push_back({D::kSpecularUnclamped, grazing, with_dir(dvec3(-0.6, 0, -0.8))});
  }
  {
    // Both flip the sign of r·v; only the specular term sees it.
    Sample no_specular = with_dir(dvec3(-0.6, 0, -0.8));
    no_specular.scene.material.specular = dvec3(0);
    cases.push_back({D::kReflectWrongSign, with_dir(dvec3(-0.6, 0, -0.8)), no_specular});
    cases.push_back({D::kViewVectorReversed, with_dir(dvec3(-0.6, 0, -0.8)), no_specular});
  }
  // l = v = n makes r = h = n: Blinn-Phong and Phong agree there and only there.
  cases.push_back({D::kBlinnPhong, with_dir(dvec3(-0.6, 0, -0.8)), with_dir(dvec3(0, 0, -1))});
  cases.push_back(
      {D::kLightDirSign, with_dir(dvec3(-0.6, 0, -0.8)), with_point(dvec3(0, 0, 2), 0.5)});
  // d = 2: c = 0.5 → 1/2; c = 0.25 → 1 (no attenuation to miss). d = 1: d² = d.
  cases.push_back(
      {D::kAttenuationMissing, with_point(dvec3(0, 0, 2), 0.5), with_point(dvec3(0, 0, 2), 0.25)});
  cases.push_back(
      {D::kAttenuationLinear, with_point(dvec3(0, 0, 2), 0.5), with_point(dvec3(0, 0, 1), 0.5)});
  cases.push_back({D::kAttenuationOnAmbient, with_point(dvec3(0, 0, 2), 0.5),
                   with_point(dvec3(0, 0, 2), 0.25)});
  // cutoff 0.5 rad: at 0.8 rad the cosine 0.70 passes "≥ 0.5"; at 1.2 rad (cos 0.36) both are out.
  cases.push_back({D::kCutoffCosine, with_spot(0.8, 0.5, 2.0), with_spot(1.2, 0.5, 2.0)});
  // cutoff 0.5 "degrees" = 0.0087 rad: 0.3 rad is out; on the axis both are in.
  cases.push_back({D::kCutoffDegrees, with_spot(0.3, 0.5, 2.0), with_spot(0.0, 0.5, 2.0)});
  // On the axis the factor is 1 anyway.
  cases.push_back({D::kSpotExponentMissing, with_spot(0.3, 0.5, 4.0), with_spot(0.0, 0.5, 4.0)});
  // ŝ·l puts the sample 180° off axis; a spot with only ambient doesn't care about the cone.
  cases.push_back({D::kSpotDirSign, with_spot(0.0, 0.5, 2.0), with_spot(0.0, 0.5, 2.0, false)});
  // A direction of length 2 doubles n·l without normalize(); a unit one changes nothing.
  cases.push_back(
      {D::kDirNotNormalized, with_dir(dvec3(-1.2, 0, -1.6)), with_dir(dvec3(-0.6, 0, -0.8))});
  {
    // The spot's axis at length 2.5: ŝ·(−l) scaled, its exponent sees it; unit length: no change.
    Sample longer = with_spot(0.2, 0.5, 2.0);
    longer.scene.spot_lights[0].dir = dvec3(0, 0, -2.5);
    cases.push_back({D::kSpotDirNotNormalized, longer, with_spot(0.2, 0.5, 2.0)});
  }
  {
    Sample off = with_dir(dvec3(-0.6, 0, -0.8));
    off.scene.dir_lights[0].on = false;
    cases.push_back({D::kLightOnIgnored, off, with_dir(dvec3(-0.6, 0, -0.8))});
  }
  cases.push_back(
      {D::kAmbientMissing, with_dir(dvec3(-0.6, 0, -0.8)), with_dir(dvec3(-0.6, 0, -0.8), false)});
  {
    // Light 37° below the horizon, eye at its mirror position: r·v = 1 but n·l < 0.
    Sample below = with_dir(dvec3(-0.6, 0, 0.8));
    below.scene.eye = dvec3(-3, 0, -4);
    cases.push_back({D::kSpecularGatedByNdotl, below, with_dir(dvec3(-0.6, 0, -0.8))});
  }
  // --- The substitution rules: each swaps one input, so materials and lights need colours that
  // differ where it swaps, and agree (or vanish) in the insensitive sample ---
  {
    Sample tinted = with_dir(dvec3(-0.6, 0, -0.8));
    tinted.scene.material.diffuse = dvec3(0.3, 0.6, 0.9);
    cases.push_back({D::kAmbientUsesKd, tinted, with_dir(dvec3(-0.6, 0, -0.8))});
    cases.push_back({D::kSpecularUsesKd, tinted, with_dir(dvec3(-0.6, 0, -0.8))});
    Sample spec_colour = with_dir(dvec3(-0.6, 0, -0.8));
    spec_colour.scene.dir_lights[0].specular = dvec3(0.2);
    cases.push_back({D::kSpecularUsesLightDiffuse, spec_colour, with_dir(dvec3(-0.6, 0, -0.8))});
    // The eye straight above the normal and the light from the side: n·v = 1, n·l = 0.8; with
    // the light straight above too, n·v = n·l.
    cases.push_back(
        {D::kDiffuseTowardEye, with_dir(dvec3(-0.6, 0, -0.8)), with_dir(dvec3(0, 0, -1))});
    // n·l = 0.8 scales the specular; with the light straight above, n·l = 1.
    cases.push_back(
        {D::kSpecularTimesNdotl, with_dir(dvec3(-0.6, 0, -0.8)), with_dir(dvec3(0, 0, -1))});
    Sample no_diffuse = with_dir(dvec3(-0.6, 0, -0.8));
    no_diffuse.scene.material.diffuse = dvec3(0);
    cases.push_back({D::kDiffuseMissing, with_dir(dvec3(-0.6, 0, -0.8)), no_diffuse});
    Sample no_specular = with_dir(dvec3(-0.6, 0, -0.8));
    no_specular.scene.material.specular = dvec3(0);
    cases.push_back({D::kSpecularMissing, with_dir(dvec3(-0.6, 0, -0.8)), no_specular});
  }
  // cutoff 0.5 rad: on the axis the inverted cone is dark; a spot with only ambient does not care.
  cases.push_back({D::kConeInverted, with_spot(0.0, 0.5, 2.0), with_spot(0.0, 0.5, 2.0, false)});
  // 0.4 rad is inside 0.5 but outside 0.25; on the axis both are in.
  cases.push_back({D::kConeFullAngle, with_spot(0.4, 0.5, 2.0), with_spot(0.0, 0.5, 2.0)});
  // --- Deviations of the other conventions (each sample carries the convention it needs) ---
  auto conv = [](Sample s, auto&& change) {
    change(s.scene.conventions);
    return s;
  };
  auto blinn = [](Conventions& c) { c.specular = SpecularModel::kBlinnPhong; };
  cases.push_back({D::kPhongInsteadOfBlinn, conv(with_dir(dvec3(-0.6, 0, -0.8)), blinn),
                   conv(with_dir(dvec3(0, 0, -1)), blinn)});
  auto amb_att = [](Conventions& c) { c.set_ambient_attenuated(true); };
  cases.push_back({D::kAmbientNotAttenuated, conv(with_point(dvec3(0, 0, 2), 0.5), amb_att),
                   conv(with_point(dvec3(0, 0, 2), 0.25), amb_att)});
  auto inv_cd = [](Conventions& c) { c.set_attenuation(AttenuationLaw::kInverseCD); };
  cases.push_back({D::kAttenuationSquared, conv(with_point(dvec3(0, 0, 2), 0.5), inv_cd),
                   conv(with_point(dvec3(0, 0, 1), 0.5), inv_cd)});
  {
    // d = 2: k_l·d + k_q·d² changes when swapped; d = 1: it is symmetric.
    auto quad = [](Sample s) {
      s.scene.conventions.set_attenuation(AttenuationLaw::kQuadratic);
      s.scene.point_lights[0].constant = 0.5;
      s.scene.point_lights[0].linear = 0.2;
      s.scene.point_lights[0].quadratic = 0.4;
      return s;
    };
    cases.push_back({D::kAttenuationTermsSwapped, quad(with_point(dvec3(0, 0, 2), 1.0)),
                     quad(with_point(dvec3(0, 0, 1), 1.0))});
  }
  // 0.5 rad read as 28.6 "radians" takes everything in; on the axis both are in.
  auto degrees = [](Conventions& c) { c.cutoff_units = CutoffUnits::kDegrees; };
  cases.push_back({D::kCutoffNotConverted, conv(with_spot(0.8, 0.5, 2.0), degrees),
                   conv(with_spot(0.0, 0.5, 2.0), degrees)});
  // cos(0.5) = 0.878 taken as an angle: 0.7 rad is in; at 1.2 rad both are out.
  auto cosine = [](Conventions& c) { c.cutoff_units = CutoffUnits::kCosine; };
  cases.push_back({D::kCutoffCosineAsAngle, conv(with_spot(0.7, 0.5, 2.0), cosine),
                   conv(with_spot(1.2, 0.5, 2.0), cosine)});
  {
    // Inner 0.3, outer 0.5: at 0.4 rad the ramp is about half; on the axis it is 1 (clamped).
    auto smooth = [](Sample s) {
      s.scene.conventions.smooth_cone = true;
      s.scene.spot_lights[0].outer_cutoff = 0.5;
      return s;
    };
    cases.push_back(
        {D::kSpotEdgeHard, smooth(with_spot(0.4, 0.3, 2.0)), smooth(with_spot(0.0, 0.3, 2.0))});
    cases.push_back({D::kSpotIntensityUnclamped, smooth(with_spot(0.0, 0.3, 2.0)),
                     smooth(with_spot(0.4, 0.3, 2.0))});
  }
  return cases;
}

TEST(VariantEffects, EveryFlagHasACase) {
  std::set<Deviation> covered;
  for (const FlagCase& c : flag_cases()) covered.insert(c.deviation);
  EXPECT_EQ(covered.size(), kDeviationCount);
}

TEST(VariantEffects, EachFlagChangesTheColourWhereItShould) {
  for (const FlagCase& c : flag_cases()) {
    SCOPED_TRACE(deviation_id(c.deviation));
    const Variant v = Variant::of(c.deviation);
    const dvec3 exact = shade(c.sensitive.scene, c.sensitive.surface).total;
    const dvec3 got = shade(c.sensitive.scene, c.sensitive.surface, v).total;
    ASSERT_FALSE(any_nan(exact));
    EXPECT_TRUE(any_nan(got) || max_abs_diff(exact, got) > 1e-3) << got.x << " vs " << exact.x;
  }
}

TEST(VariantEffects, EachFlagLeavesTheColourAloneWhereItShouldNot) {
  for (const FlagCase& c : flag_cases()) {
    SCOPED_TRACE(deviation_id(c.deviation));
    const Variant v = Variant::of(c.deviation);
    const dvec3 exact = shade(c.insensitive.scene, c.insensitive.surface).total;
    const dvec3 got = shade(c.insensitive.scene, c.insensitive.surface, v).total;
    ASSERT_FALSE(any_nan(exact));
    EXPECT_EQ(exact, got);
    EXPECT_GT(exact.x + exact.y + exact.z, 0.0);  // not trivially black
  }
}

TEST(VariantEffects, SpecularUnclampedIsNanExactlyWhereRDotVIsNegative) {
  SceneGen gen(3);
  const Variant v = Variant::of(Deviation::kSpecularUnclamped);
  for (int i = 0; i < 300; ++i) {
    const Scene s = gen.scene();
    const Shading sh = shade(s, gen.surface(), v);
    for (const LightTerms& t : sh.lights) {
      if (!t.cone.in_cone) continue;
      EXPECT_EQ(any_nan(t.specular), t.spec_cos < 0.0);
    }
  }
}

// reflect(l, n) = −r and p − e = −(e − p) both negate r·v, bit for bit; together they cancel.
TEST(VariantEffects, ReflectWrongSignAndViewReversedAreIndistinguishable) {
  using D = Deviation;
  SceneGen gen(2024);
  // Other flags may ride along, except Blinn-Phong, which uses neither r nor v's sign the same way.
  const std::vector<D> riders = {D::kDiffuseUnclamped, D::kAttenuationLinear, D::kCutoffCosine,
                                 D::kSpecularGatedByNdotl, D::kLightOnIgnored};
  int differs_from_exact = 0;
  for (int i = 0; i < 2000; ++i) {
    const Scene s = gen.scene(true);
    const Surface surf = gen.surface();
    Variant base;
    for (D r : riders) base.set(r, gen.coin());
    const Variant wrong_reflect = Variant(base).set(D::kReflectWrongSign);
    const Variant reversed_view = Variant(base).set(D::kViewVectorReversed);
    const Variant both = Variant(base).set(D::kReflectWrongSign).set(D::kViewVectorReversed);
    const Shading a = shade(s, surf, wrong_reflect);
    const Shading b = shade(s, surf, reversed_view);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t k = 0; k < a.lights.size(); ++k) {
      EXPECT_EQ(a.lights[k].spec_cos, b.lights[k].spec_cos);
      EXPECT_EQ(a.lights[k].specular, b.lights[k].specular);
    }
    EXPECT_EQ(a.total, b.total);
    EXPECT_EQ(shade(s, surf, both).total, shade(s, surf, base).total);
    if (max_abs_diff(a.total, shade(s, surf, base).total) > 1e-6) ++differs_from_exact;
  }
  EXPECT_GT(differs_from_exact, 500);  // the equivalence is not vacuous
}

}  // namespace
}  // namespace fiatlux::model
