// The double-precision reference of the Phong light model (docs/MODEL.md; the CSE 167 lighting
// slides), one pure function per term so that a caller can evaluate any single term on vectors of
// its choosing, and shade(), which evaluates all of them for one surface sample and keeps the
// per-light, per-term breakdown the diagnosis needs.
//
//   colour = Σ_lights on [ k_a·L_a + att·spot·( k_d·L_d·max(0, n·l) + k_s·L_s·max(0, r·v)^α ) ]
//
// with the slides' conventions; shade() follows the scene's Conventions (scene.h) for the
// attenuation law, the base specular model, a smooth cone, an attenuated or cone-cut ambient and a
// global ambient light.
//   l = −normalize(dir) (directional) or normalize(pos − p); v = normalize(e − p);
//   r = reflect(−l, n) = −l − 2(n·(−l))n = 2(n·l)n − l;
//   att = 1/(c·d²) for point and spot lights, 1 for directional ones;
//   spot = (ŝ·(−l))^spot_exp inside the cone acos(ŝ·(−l)) ≤ cutoff, and 0 outside it.
//
// Every function takes a Variant (default: the exact model) and applies only the deviations that
// concern it. The functions are total: degenerate input (a light at the surface point, a zero
// vector, c = 0) gives the NaN or infinity the same arithmetic gives in the shader; tolerance.h
// marks such samples undecidable. Nothing here clamps the colour to [0, 1].
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "model/scene.h"
#include "model/variant.h"

namespace fiatlux::model {

// --- Scalar building blocks ---------------------------------------------------------------------

// GLSL's pow(x, y) where it is defined, NaN where the GLSL spec leaves it undefined: x < 0, or
// x = 0 with y ≤ 0. NaN for x < 0 is also what llvmpipe computes at run time (docs/PLATFORM.md: runtime
// pow(−2, 2) = NaN); for pow(0, 0) llvmpipe gives 0 and constant folding 1, so no value is right.
double glsl_pow(double x, double y);

// --- Geometry -----------------------------------------------------------------------------------

// Directional light vector: l = −normalize(dir) (docs/MODEL.md: dir is the direction the light
// travels); +normalize(dir) under kLightDirSign.
glm::dvec3 dir_light_vector(const glm::dvec3& dir, const Variant& variant = {});

// Point and spot light vector: l = normalize(pos − p), from the surface towards the light.
glm::dvec3 point_light_vector(const glm::dvec3& light_pos, const glm::dvec3& p);

// d = |pos − p|, the distance used by the attenuation.
double light_distance(const glm::dvec3& light_pos, const glm::dvec3& p);

// View vector v = normalize(e − p) (slides: "v, the direction to the viewer");
// normalize(p − e) under kViewVectorReversed.
glm::dvec3 view_vector(const glm::dvec3& eye, const glm::dvec3& p, const Variant& variant = {});

// Reflection r = reflect(−l, n) = −l − 2(n·(−l))n, the mirror direction of the incoming light
// (GLSL reflect(I, N) = I − 2(N·I)N with I pointing at the surface); reflect(l, n) = −r under
// kReflectWrongSign. n must be unit length for r to be.
glm::dvec3 reflection(const glm::dvec3& l, const glm::dvec3& n, const Variant& variant = {});

// Blinn-Phong half vector h = normalize(l + v).
glm::dvec3 half_vector(const glm::dvec3& l, const glm::dvec3& v);

// The cosine the specular term raises to α, before any clamp: r·v, or n·h under kBlinnPhong.
// kReflectWrongSign and kViewVectorReversed apply through reflection() and the caller's v.
double specular_cosine(const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                       const Variant& variant = {});
// The same under the spec's conventions: n·h when uses_half_vector(conv, variant).
double specular_cosine(const Conventions& conv, const glm::dvec3& n, const glm::dvec3& l,
                       const glm::dvec3& v, const Variant& variant = {});

// --- Terms --------------------------------------------------------------------------------------

// Ambient term k_a·L_a (slides: "ambient"); 0 under kAmbientMissing. Not attenuated and not cut
// by the spot cone (docs/MODEL.md) unless the variant says so; shade() applies that.
glm::dvec3 ambient_term(const glm::dvec3& k_a, const glm::dvec3& l_a, const Variant& variant = {});

// Lambertian diffuse term k_d·L_d·max(0, n·l); k_d·L_d·(n·l) under kDiffuseUnclamped.
glm::dvec3 diffuse_term(const glm::dvec3& k_d, const glm::dvec3& l_d, double n_dot_l,
                        const Variant& variant = {});
glm::dvec3 diffuse_term(const glm::dvec3& k_d, const glm::dvec3& l_d, const glm::dvec3& n,
                        const glm::dvec3& l, const Variant& variant = {});

// Phong specular term k_s·L_s·max(0, cos)^α with cos = specular_cosine(); pow(cos, α) under
// kSpecularUnclamped (NaN where cos < 0, see glsl_pow); 0 where n·l ≤ 0 under
// kSpecularGatedByNdotl (the textbook form).
glm::dvec3 specular_term(const glm::dvec3& k_s, const glm::dvec3& l_s, double spec_cos,
                         double alpha, double n_dot_l, const Variant& variant = {});
glm::dvec3 specular_term(const glm::dvec3& k_s, const glm::dvec3& l_s, double alpha,
                         const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                         const Variant& variant = {});

// The attenuation law 1/(c·d²) (docs/MODEL.md: attenuation is c in 1/(c·d²)); 1/(c·d) under
// kAttenuationLinear. Ignores kAttenuationMissing: see the two factors below.
double attenuation_law(double c, double d, const Variant& variant = {});
// The factor on a point or spot light's diffuse and specular terms: the law, or 1 under
// kAttenuationMissing.
double attenuation_factor(double c, double d, const Variant& variant = {});
// The factor on a point or spot light's ambient term: 1, or the law under kAttenuationOnAmbient.
double ambient_attenuation_factor(double c, double d, const Variant& variant = {});

// A light's attenuation coefficients: c for the 1/(c·d²) and 1/(c·d) laws, k_c, k_l, k_q for the
// quadratic one.
struct Attenuation {
  double c = 1.0;
  double k_c = 1.0, k_l = 0.0, k_q = 0.0;
};
// The law of one light (scene.h's LightLaw, from the spec's conventions or the light's own):
//   kInverseCD2  1/(c·d²); 1/(c·d) under kAttenuationLinear
//   kInverseCD   1/(c·d);  1/(c·d²) under kAttenuationSquared
//   kQuadratic   1/(k_c + k_l·d + k_q·d²); k_q·d under kAttenuationLinear; k_l, k_q swapped
//                under kAttenuationTermsSwapped
//   kNone        1, whatever the variant: the light has no attenuation to get wrong
double attenuation_law(const LightLaw& law, const Attenuation& k, double d,
                       const Variant& variant = {});
double attenuation_factor(const LightLaw& law, const Attenuation& k, double d,
                          const Variant& variant = {});
// On the ambient term: the law when the light attenuates its ambient (LightLaw::
// ambient_attenuated) unless kAmbientNotAttenuated; otherwise 1 unless kAttenuationOnAmbient.
double ambient_attenuation_factor(const LightLaw& law, const Attenuation& k, double d,
                                  const Variant& variant = {});

// Whether the specular cosine is n·h: the spec's model (Conventions::specular), swapped by
// kBlinnPhong under Phong and by kPhongInsteadOfBlinn under Blinn-Phong.
bool uses_half_vector(const Conventions& conv, const Variant& variant);

// Whether a deviation can occur under these conventions (e.g. kAttenuationTermsSwapped needs the
// quadratic law); the catalogue of mistakes offers only those that can. A deviation of the
// attenuation can occur when some positional light's law has it (the point's or the spot's); the
// second form asks of one kind of light only (none of them for a directional light).
bool deviation_applies(Deviation d, const Conventions& conv);
bool deviation_applies(Deviation d, const Conventions& conv, LightKind kind);

// The spot cone for light vector l. Exact model: cos_angle = ŝ·(−l) with ŝ = normalize(axis),
// angle = acos(cos_angle) (cos_angle clamped to [−1, 1] first, to absorb double rounding), in the
// cone when angle ≤ cutoff, factor (ŝ·(−l))^spot_exp (glsl_pow) inside, 0 outside. Variants:
// kSpotDirSign uses ŝ·l throughout; kCutoffDegrees uses threshold = cutoff·π/180;
// kCutoffCosine tests cos_angle ≥ threshold; kSpotExponentMissing makes the factor 1 inside.
struct SpotCone {
  double cos_angle = 1.0;  // ŝ·(−l), or ŝ·l under kSpotDirSign
  double angle = 0.0;      // acos(cos_angle), radians
  double threshold = 0.0;  // what the test compares against: cutoff, or cutoff·π/180
  bool in_cone = true;
  bool smooth = false;     // the smooth cone's ramp decides (no jump at its edge)
  double intensity = 1.0;  // the smooth cone's ramp value (1 for a hard cone)
  double factor = 1.0;     // the spot factor multiplying diffuse and specular; 0 outside
};
SpotCone spot_cone(const glm::dvec3& axis, const glm::dvec3& l, double cutoff, double exponent,
                   const Variant& variant = {});
// The cone under the spec's conventions, for one spot light. Hard cone: as above, with the
// threshold cutoff·180/π under kCutoffNotConverted and cos(cutoff) under kCutoffCosineAsAngle.
// Smooth cone (Conventions::smooth_cone): intensity = clamp((ŝ·(−l) − cos γ)/(cos φ − cos γ), 0, 1)
// with φ = cutoff (inner) and γ = outer_cutoff, in the cone where the intensity is above 0;
// kSpotEdgeHard: a hard edge at φ; kSpotIntensityUnclamped: no clamp, so every sample is "in" and
// the factor may be negative or above 1. The factor is the intensity times (ŝ·(−l))^spot_exp when
// the light has an exponent.
SpotCone spot_cone(const Conventions& conv, const SpotLight& light, const glm::dvec3& l,
                   const Variant& variant = {});

// --- One sample ---------------------------------------------------------------------------------

// LightKind (directional, point, spot): model/kinds.h.

// One light's share of a sample, with every scalar factor that went into it.
struct LightTerms {
  LightKind kind = LightKind::Directional;
  std::size_t index = 0;             // within the scene's vector of that kind
  bool on = true;                    // the light's flag
  bool contributes = true;           // on, or kLightOnIgnored; false: all three terms are 0
  glm::dvec3 l{0.0};                 // unit vector towards the light, as the variant computes it
  glm::dvec3 spec_dir{0.0};          // r, or h under kBlinnPhong
  double n_dot_l = 0.0;              // raw, before any clamp
  double spec_cos = 0.0;             // raw r·v (or n·h), before any clamp
  double distance = 0.0;             // d; 0 for a directional light
  double attenuation = 1.0;          // factor on diffuse and specular
  double ambient_attenuation = 1.0;  // factor on ambient
  SpotCone cone;                     // spot lights only; the default (in cone, factor 1) otherwise
  glm::dvec3 ambient{0.0};
  glm::dvec3 diffuse{0.0};   // includes attenuation and the spot factor
  glm::dvec3 specular{0.0};  // includes attenuation and the spot factor

  glm::dvec3 total() const { return ambient + diffuse + specular; }
};

struct Shading {
  glm::dvec3 n{0.0};  // the surface normal used
  glm::dvec3 v{0.0};  // the view vector, as the variant computes it
  // Directional lights first, then point lights, then spot lights, each in scene order.
  std::vector<LightTerms> lights;
  glm::dvec3 ambient{0.0};   // Σ of the lights' ambient terms
  glm::dvec3 diffuse{0.0};   // Σ of the lights' diffuse terms
  glm::dvec3 specular{0.0};  // Σ of the lights' specular terms
  glm::dvec3 total{0.0};     // the colour: ambient + diffuse + specular, unclamped
};

// Evaluates the model (under `variant`) at one surface sample.
Shading shade(const Scene& scene, const Surface& surface, const Variant& variant = {});

}  // namespace fiatlux::model
