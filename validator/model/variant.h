// A Variant is the reference model with some known mistakes (or accepted alternatives) switched on,
// one flag per change to the lighting formula. The diagnosis evaluates the model under candidate
// variants and names the one that explains a failing shader; a default-constructed Variant is the
// exact model of docs/MODEL.md.
//
// The ids are the stable ids of docs/MODEL.md's "Known mistakes" table and must never change: reports,
// goldens and specs refer to them.
//
// Mistakes that change the *inputs* of the formula rather than the formula itself are not flags
// here: the caller evaluates the same functions on different inputs.
//   normal_matrix_missing  the normal is transformed by the model matrix instead of its inverse
//                          transpose: evaluate with n = normalize(M·n_obj).
//   no_normalize_normal    the normal is not renormalised: pass the unnormalised n in Surface
//                          (shade() uses the normal as given and never renormalises it).
//   gouraud                lighting per vertex, interpolated: evaluate at the vertices and blend.
// The accepted variants "r built by hand as 2(n·l)n − l" and "the cone test done on cosines" are
// mathematically identical to the exact model and need no flag either.
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fiatlux::model {

// Each enumerator documents exactly what the variant computes, in the form a student writes it.
// l is the unit vector towards the light, v = normalize(e − p), r = reflect(−l, n), ŝ the unit
// spot axis, d the light's distance, c its attenuation constant.
enum class Deviation : std::uint8_t {
  // diffuse = k_d·L_d·(n·l): no max(0, ·), so light from behind subtracts.
  kDiffuseUnclamped,
  // specular = k_s·L_s·pow(r·v, α): no max(0, ·). GLSL's pow is undefined for a negative base and
  // llvmpipe returns NaN at run time (docs/PLATFORM.md), so the model gives NaN where r·v < 0.
  kSpecularUnclamped,
  // r = reflect(l, n) = l − 2(n·l)n, i.e. −r. Over r·v this is indistinguishable from
  // kViewVectorReversed (both negate r·v); the diagnosis must report them as one ambiguity.
  kReflectWrongSign,
  // v = normalize(p − e), i.e. −v. Affects r·v (and h under kBlinnPhong).
  kViewVectorReversed,
  // specular = k_s·L_s·max(0, n·h)^α with h = normalize(l + v) and the same α (students rarely
  // rescale the exponent).
  kBlinnPhong,
  // Directional lights only: l = +normalize(dir) instead of −normalize(dir).
  kLightDirSign,
  // Point and spot lights: no attenuation, the diffuse and specular factor is 1.
  kAttenuationMissing,
  // Point and spot lights: 1/(c·d) instead of 1/(c·d²) (under the quadratic law:
  // 1/(k_c + k_l·d + k_q·d), the distance not squared).
  kAttenuationLinear,
  // Point and spot lights: the ambient term is multiplied by the attenuation law too (1/(c·d²), or
  // 1/(c·d) together with kAttenuationLinear; kAttenuationMissing does not remove it).
  kAttenuationOnAmbient,
  // The cutoff angle compared directly with the cosine: in the cone when ŝ·(−l) ≥ cutoff, i.e.
  // `if (dot(s, -l) > cutoff)` where `cos(cutoff)` was meant. The spot factor is unchanged.
  kCutoffCosine,
  // The cutoff (already radians) converted again by radians(): in the cone when
  // acos(ŝ·(−l)) ≤ cutoff·π/180. With kCutoffCosine the converted value is compared with the
  // cosine.
  kCutoffDegrees,
  // No spot factor: (ŝ·(−l))^spot_exp is replaced by 1 inside the cone.
  kSpotExponentMissing,
  // ŝ·l instead of ŝ·(−l), in both the cone test (acos(ŝ·l) ≤ cutoff) and the factor (ŝ·l)^e.
  kSpotDirSign,
  // Every light contributes, whatever its `on` flag.
  kLightOnIgnored,
  // No ambient term for any light. (For one light only, mix the per-light breakdowns of two
  // shade() results.)
  kAmbientMissing,
  // Accepted variant (a note, not a failure): specular only where n·l > 0, the textbook form.
  kSpecularGatedByNdotl,

  // The deviations below belong to the other conventions a spec may choose (scene.h's
  // Conventions); each applies only under the convention named.
  // Blinn-Phong spec: specular = k_s·L_s·max(0, r·v)^α, where the spec asks for n·h.
  kPhongInsteadOfBlinn,
  // Spec with the ambient attenuated: the ambient term is not.
  kAmbientNotAttenuated,
  // 1/(c·d) spec: 1/(c·d²) instead.
  kAttenuationSquared,
  // 1/(k_c + k_l·d + k_q·d²) spec: k_l and k_q swapped, 1/(k_c + k_q·d + k_l·d²).
  kAttenuationTermsSwapped,
  // Cutoff given in degrees: compared with the angle in radians without radians(): in the cone
  // when acos(ŝ·(−l)) ≤ cutoff_degrees.
  kCutoffNotConverted,
  // Cutoff given as a cosine: compared with the angle: in the cone when acos(ŝ·(−l)) ≤ cos(cutoff).
  kCutoffCosineAsAngle,
  // Smooth cone: the outer cutoff ignored, a hard edge at the inner cutoff (factor 1 inside).
  kSpotEdgeHard,
  // Smooth cone: (ŝ·(−l) − cos outer)/(cos inner − cos outer) without clamp(·, 0, 1): above 1
  // inside the inner cone, negative (light subtracted) outside the outer one.
  kSpotIntensityUnclamped,

  // Under every convention again (appended so the ids' order above stays as it was):
  // Directional lights: l = −dir without normalize(): a host's non-unit dir scales n·l by |dir|
  // (and r·v by |dir|, so the specular by |dir|^α).
  kDirNotNormalized,
  // Spot lights: the axis ŝ = dir without normalize(): ŝ·(−l) is scaled by |dir| in both the cone
  // test and the (ŝ·(−l))^e factor.
  kSpotDirNotNormalized,

  // Substitution rules (check/substitutions.cc, docs/MODEL.md): the model with one of a term's
  // inputs or factors replaced by another quantity a student may have written instead. The
  // diagnosis offers them, marked "likely", only where no catalogued mistake explains a term.
  // ambient = k_d·L_a: the material's diffuse colour where its ambient was meant.
  kAmbientUsesKd,
  // specular = k_d·L_s·(r·v)^α: the material's diffuse colour where its specular was meant.
  kSpecularUsesKd,
  // specular = k_s·L_d·(r·v)^α: the light's diffuse colour where its specular was meant.
  kSpecularUsesLightDiffuse,
  // diffuse = k_d·L_d·max(0, n·v): the direction to the eye where the light's was meant.
  kDiffuseTowardEye,
  // specular = k_s·L_s·max(0, r·v)^α·max(0, n·l): an extra n·l factor.
  kSpecularTimesNdotl,
  // No diffuse term (k_d·L_d·max(0, n·l) never added).
  kDiffuseMissing,
  // No specular term.
  kSpecularMissing,
  // Hard cone in radians: lit outside the cutoff and dark inside (acos(ŝ·(−l)) > cutoff).
  kConeInverted,
  // Hard cone in radians: the cutoff taken as the cone's full angle, in the cone when
  // acos(ŝ·(−l)) ≤ cutoff/2.
  kConeFullAngle,
  kCount
};

inline constexpr std::size_t kDeviationCount = static_cast<std::size_t>(Deviation::kCount);

// Every deviation, in declaration order, for loops.
const std::array<Deviation, kDeviationCount>& all_deviations();

// The stable id, e.g. "reflect_wrong_sign"; "" for kCount.
const char* deviation_id(Deviation d);

// One line describing the deviation, docs/MODEL.md's wording where it has one.
const char* deviation_summary(Deviation d);

// The deviation with that id, if any (exact, case-sensitive match).
std::optional<Deviation> deviation_from_id(std::string_view id);

// True for the accepted variants (reported as notes, never as failures).
bool deviation_is_accepted(Deviation d);

class Variant {
 public:
  Variant() = default;  // the exact model
  static Variant of(Deviation d) { return Variant().set(d); }
  static Variant of(std::initializer_list<Deviation> ds);

  // kCount is not a deviation: set() ignores it and has() says false, rather than throwing.
  Variant& set(Deviation d, bool value = true) {
    if (d < Deviation::kCount) bits_.set(static_cast<std::size_t>(d), value);
    return *this;
  }
  bool has(Deviation d) const {
    return d < Deviation::kCount && bits_[static_cast<std::size_t>(d)];
  }
  bool exact() const { return bits_.none(); }
  // True when every flag set is an accepted variant (the exact model included).
  bool acceptable() const;
  std::vector<Deviation> deviations() const;

  // "exact", or the ids joined with '+' in declaration order, e.g. "blinn_phong+light_dir_sign".
  std::string to_string() const;
  // The inverse of to_string(); nullopt for an unknown id or an empty string.
  static std::optional<Variant> parse(std::string_view text);

  friend bool operator==(const Variant&, const Variant&) = default;

 private:
  std::bitset<kDeviationCount> bits_;
};

}  // namespace fiatlux::model
