// How far a correct float32 shader may land from the double reference, per sample and per colour
// component, and when a sample cannot decide anything at all.
//
// THE RULE (one place; docs link here)
// ------------------------------------
// Not one epsilon: a first-order worst-case bound on the float32 evaluation of the same formula,
// built from the GLSL 4.60 precision table (docs/MODEL.md "Precision") and the llvmpipe
// measurements (docs/PLATFORM.md), then multiplied by a safety factor and floored:
//
//     bound_i = safety_factor · δ_i + absolute_floor        (i = r, g, b)
//
// u = 2^−24 (half an ULP of 1 in float32). All δ below are absolute, first order, before safety.
//
// Inputs. Uniforms and attributes arrive rounded to float32 (relative u each). A world position
// also passes through mat4 products in the vertex shader, so the difference of two positions a, b
// (light − p, e − p) is off by E(a, b) = position_ulps·u·(|a| + |b|) + u·|a − b|; a unit vector
// made from it by normalize() is off by E/|a − b| + normalize_ulps·u (normalize: inversesqrt 2 ULP,
// the dot and products a few more). Directions given as uniforms (dirLight.dir, the spot axis) are
// off by (1 + normalize_ulps)·u. The shader's normal is off by normal_ulps·u (normal matrix and
// renormalisation). This assumes translations are not much larger than the world positions they
// produce, and lighting in world space; lighting in view space adds one more mat4 product, which
// the default position_ulps covers for moderate view translations.
//
// Dot products of unit vectors a, b: δ(a·b) = δa + δb + 4u (three correctly rounded products and
// two sums, Σ|a_i b_i| ≤ 1). Hence δ(n·l) = δn + δl + 4u, δ(ŝ·(−l)) = δŝ + δl + 4u.
// reflect(−l, n) = −l − 2(n·(−l))n: δr = 3δl + 4δn + 16u. Half vector: δh = (δl + δv + 2u)/|l + v|
// + normalize_ulps·u. Specular base: δ(r·v) = δr + δv + 4u, δ(n·h) = δn + δh + 4u.
//
// pow(x, y) (the specular term with y = α, the spot factor with y = spot_exp) has two parts.
// (1) Its base's error δx propagates, linearly α·x^(α−1)·δx; it is evaluated as the interval
//     max(|(x+δx)^y − x^y|, |x^y − max(0, x−δx)^y|) instead, which is the same to first order but
//     stays finite (at most δx^y) where x → 0 with y < 1 and the derivative is infinite.
// (2) pow itself inherits from exp2(t), t = y·log2 x: exp2 is (3 + 2|t|) ULP, log2 is 3 ULP
//     outside [0.5, 2] and absolute 2^−21 inside, y's rounding and the product add 2u·|t|, so
//     relative error = (3 + 2|t|)·u + ln2·(|y|·err(log2 x) + 2u·|t|), capped at 1.
//     Near the highlight x ≈ 1, err(log2) = 2^−21 and the error is ≈ 5.8e−7·α relative; measured
//     on llvmpipe: 8e−7 at α = 1, 6.4e−6 at 64, 1.0e−4 at 1000, 1.0e−3 at 10000 (≈ 1e−7·α).
//     The specular bound therefore grows with α and with α·|log2(r·v)|.
//
// Attenuation 1/(c·d²): d from length(light − p), relative E/d + 3u; squaring doubles it; c's
// rounding, the product and the division (2.5 ULP) add 6u: relative 2E/d + 9u (1/(c·d): E/d + 8u).
//
// Terms: a colour constant k·L is relative 3u off; each term is k·L times scalars f·att·spot with
// absolute errors propagated as a product (δ(ab) = |a|δb + |b|δa), plus 3u relative for the
// remaining products. max(0, ·) is 1-Lipschitz, so a clamp adds nothing. The total's bound is the
// sum of the terms' bounds plus u·(number of terms)·Σ|term| for the additions.
//
// Floors. absolute_floor (default 1e−6) absorbs denormal flushing (docs/PLATFORM.md: denormals flush to
// zero) and exact-zero terms. Where a flush or an overflow can change a term by more than that (a
// denormal factor beside a huge one, a partial product past FLT_MAX), model/internal/float_range.h widens
// the term's bound to its own size or marks the sample out_of_range (docs/TOLERANCE.md). acos has
// no guaranteed precision (GLSL table); llvmpipe is up to 1.6e−4 rad off near ±1, so acos_floor
// defaults to 2e−4 rad.
//
// How tight. Checked (when this rule was written) against llvmpipe through OSMesa with a plain
// world-space Phong shader: 40 random scenes × 4096 samples, a third aimed at a highlight, α up to
// 3000: no sample out of bound, worst |error|/bound 0.045, median 0.007; the worst relative error
// seen was 2.9e−5 for α ≤ 100 and 7.6e−4 for α ≤ 3000. A correctly rounded float32 evaluation
// (tolerance_test.cc) reaches 0.03 of the bound. So the safety factor of 4 is a real margin for
// drivers worse than llvmpipe, not a fudge needed to pass it.
//
// UNDECIDABLE samples. A sample is undecidable (the caller must skip it, never count it for or
// against a shader) when the bound cannot hold because the function jumps or is undefined there:
//  - cone_edge: the spot test flips within its uncertainty, and the in-cone diffuse + specular
//    (the jump) exceeds the bound. Angle-domain tests (exact model, cutoff_degrees):
//    |acos(ŝ·(−l)) − threshold| ≤ safety·(δangle + 2u·threshold) + acos_floor, δangle the interval
//    image of δ(ŝ·(−l)) under acos. A shader that compares cosines against cos(cutoff) instead is
//    covered by the same margin: cos has no guarantee either and acos_floor stands for both.
//    cutoff_cosine (no trig): |ŝ·(−l) − cutoff| ≤ safety·(δcos + u·cutoff).
//  - specular_gate_edge: under specular_gated_by_ndotl, |n·l| ≤ safety·δ(n·l) with the ungated
//    specular above the bound.
//  - glsl_undefined: pow of a base that is (or may be, within its δ) negative, or zero with
//    exponent ≤ 0 (GLSL leaves these undefined; the model gives NaN), or a NaN anywhere in the
//    expected value; or the hard cone's cosine within its δ of ±1, where acos of an unclamped
//    float argument may be undefined.
//  - degenerate: a direction whose error bound exceeds degenerate_direction (light or eye at the
//    surface point, l ≈ −v for the half vector).
//  - out_of_range: an expected magnitude beyond 1e38, where float32 overflows (3.4e38).
// The kinks where n·l = 0 or r·v = 0 are continuous: max(0, ·) is 1-Lipschitz, so they are fine
// and are not flagged.
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "model/reference.h"
#include "model/scene.h"
#include "model/variant.h"

namespace fiatlux::model {

struct ToleranceConfig {
  double safety_factor = 4.0;    // multiplies every analytic δ (not the floors)
  double absolute_floor = 1e-6;  // added to each component's bound
  double acos_floor = 2e-4;      // radians, added to the cone test's angle margin
  double position_ulps = 8.0;    // world position error, in u·|position|
  // The largest position magnitude a correct evaluation order may hold (tolerance() sets it from
  // the sample, the eye and the lights, in world and eye-relative frames): a shader may translate
  // to the eye first (view space, eye-relative lighting) and round there. 0: the operands alone.
  double position_scale = 0.0;
  double normal_ulps = 8.0;            // absolute error of the shader's unit normal, in u
  double normalize_ulps = 4.0;         // error normalize() adds to a direction, in u
  double degenerate_direction = 0.25;  // a unit vector this uncertain is meaningless
};

// Bounds on one light's terms (after safety and floor), parallel to Shading::lights.
struct TermBounds {
  glm::dvec3 ambient{0.0};
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
};

struct Tolerance {
  glm::dvec3 bound{0.0};  // on the total colour, per component
  std::vector<TermBounds> lights;
  bool undecidable = false;  // any of the reasons below
  bool cone_edge = false;
  bool specular_gate_edge = false;
  bool glsl_undefined = false;
  bool degenerate = false;
  bool out_of_range = false;

  // The reasons set, joined with '+' ("cone_edge+degenerate"); "" when decidable.
  std::string reasons() const;
};

// The bound for `shading`, which must be shade(scene, surface, variant).
Tolerance tolerance(const Scene& scene, const Surface& surface, const Shading& shading,
                    const Variant& variant = {}, const ToleranceConfig& config = {});
// Shades first.
Tolerance tolerance(const Scene& scene, const Surface& surface, const Variant& variant = {},
                    const ToleranceConfig& config = {});

struct Comparison {
  bool pass = false;
  bool clamped = false;              // passed against clamp(expected, 0, 1), not expected itself
  bool got_non_finite = false;       // NaN or ±inf in got: always a failure
  bool expected_non_finite = false;  // the model predicts NaN/inf: never a pass either
  glm::dvec3 error{0.0};             // |got − reference| for the closer of the two references
  double ratio = 0.0;                // max_i error_i / bound_i for that reference; ≤ 1 passes
};

// Passes when |got − expected| ≤ bound in every component; with clamp_allowed, also when every
// component of got is within bound of clamp(expected, 0, 1) (the shader clamped its final colour;
// the reference may exceed 1). The clamp is all-or-nothing over the vector, as a shader's clamp is.
// A variant that predicts NaN (specular_unclamped) is matched by the caller seeing NaN in both;
// compare() itself never passes a non-finite value.
Comparison compare(const glm::dvec3& expected, const glm::dvec3& got, const glm::dvec3& bound,
                   bool clamp_allowed);

}  // namespace fiatlux::model
