#include "model/tolerance.h"

#include "model/internal/float_range.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

namespace fiatlux::model {
namespace {

using D = Deviation;

constexpr double kU = 0x1p-24;           // half an ULP of 1 in float32
constexpr double kLog2Window = 0x1p-21;  // log2's absolute error inside [0.5, 2]
constexpr double kFloatRange = 1e38;     // float32 overflows at 3.4e38
constexpr double kInf = std::numeric_limits<double>::infinity();

// Error of the float difference a − b of two world positions (see the header's "Inputs").
// The positions may be held in any frame a correct solution uses (world, view, eye-relative), so
// their rounding is that of the largest magnitude among them (cfg.position_scale).
double difference_error(const glm::dvec3& a, const glm::dvec3& b, const ToleranceConfig& cfg) {
  const double held = std::max(glm::length(a) + glm::length(b), 2.0 * cfg.position_scale);
  return cfg.position_ulps * kU * held + kU * glm::length(a - b);
}

// The largest magnitude of the sample, eye and light positions, in world space and relative to
// the eye: the scale of every frame a correct evaluation order may round in.
double position_scale(const Scene& scene, const glm::dvec3& p) {
  double s = std::max({glm::length(p), glm::length(scene.eye), glm::length(p - scene.eye)});
  auto add = [&](const glm::dvec3& q) {
    s = std::max({s, glm::length(q), glm::length(q - scene.eye)});
  };
  for (const auto& l : scene.point_lights) add(l.pos);
  for (const auto& l : scene.spot_lights) add(l.pos);
  return s;
}

// Error of normalize(a − b): the perpendicular part of the difference's error over its length.
// Infinite (degenerate) when a = b.
double direction_error(const glm::dvec3& a, const glm::dvec3& b, const ToleranceConfig& cfg) {
  const double m = glm::length(a - b);
  if (!(m > 0.0)) return kInf;
  return difference_error(a, b, cfg) / m + cfg.normalize_ulps * kU;
}

// Error of normalize(dir) for a direction given as a float uniform.
double uniform_direction_error(const ToleranceConfig& cfg) {
  return (1.0 + cfg.normalize_ulps) * kU;
}

// Relative error of the attenuation law at distance d whose vector is E off. 1/(c·d^p): p·E/d
// plus (7 + p)u for the roundings (header). 1/(k_c + a·d + b·d^q): the denominator moves by
// (|a| + q·|b|·d^(q−1))·E, plus 3u of its magnitude for the products and sums, then 3u for the
// coefficients' rounding and the division.
double law_relative_error(const LightLaw& law, const Attenuation& k, double e, double d,
                          const Variant& variant) {
  if (law.attenuation == AttenuationLaw::kNone) return 0.0;  // the factor is exactly 1
  if (!(d > 0.0)) return kInf;
  if (law.attenuation == AttenuationLaw::kQuadratic) {
    double a = k.k_l, b = k.k_q;
    if (variant.has(D::kAttenuationTermsSwapped)) std::swap(a, b);
    const double q = variant.has(D::kAttenuationLinear) ? 1.0 : 2.0;
    const double den = k.k_c + a * d + b * std::pow(d, q);
    if (!(std::abs(den) > 0.0)) return kInf;
    const double mag = std::abs(k.k_c) + std::abs(a * d) + std::abs(b * std::pow(d, q));
    return ((std::abs(a) + q * std::abs(b) * std::pow(d, q - 1.0)) * e + 3.0 * kU * mag) /
               std::abs(den) +
           6.0 * kU;
  }
  const bool squared = law.attenuation == AttenuationLaw::kInverseCD2
                           ? !variant.has(D::kAttenuationLinear)
                           : variant.has(D::kAttenuationSquared);
  return squared ? 2.0 * e / d + 9.0 * kU : e / d + 8.0 * kU;
}

// How far acos moves when its argument moves by up to dc: the interval image, finite near ±1
// where the derivative is not.
double acos_interval(double c, double dc) {
  const double a0 = std::acos(std::clamp(c, -1.0, 1.0));
  const double lo = std::acos(std::clamp(c - dc, -1.0, 1.0));
  const double hi = std::acos(std::clamp(c + dc, -1.0, 1.0));
  return std::max(std::abs(lo - a0), std::abs(hi - a0));
}

struct PowError {
  double abs = 0.0;
  bool undefined = false;  // the base may be negative, or zero with y ≤ 0, within its error
};

// Error of the float pow(x, y) whose base is dx off; `clamped` when the shader applied
// max(0, ·) to the base (so it cannot go negative). See the header's pow paragraph.
PowError pow_error(double x, double dx, double y, bool clamped) {
  PowError e;
  if (std::isnan(x) || std::isnan(dx) || std::isnan(y)) {
    e.undefined = true;
    return e;
  }
  double lo = x - dx;
  const double hi = x + dx;
  if (lo < 0.0) {
    if (!clamped) {
      e.undefined = true;
      return e;
    }
    lo = 0.0;
  }
  if (y <= 0.0 && lo <= 0.0) {
    e.undefined = true;
    return e;
  }
  const double g = glsl_pow(x, y);
  const double g_lo = glsl_pow(lo, y);
  const double g_hi = glsl_pow(hi, y);
  const double from_base = std::max(std::abs(g_hi - g), std::abs(g - g_lo));
  double own = 0.0;
  if (x > 0.0) {
    const double lg = std::log2(x);
    const double t = y * lg;
    const double err_log = (x >= 0.5 && x <= 2.0) ? kLog2Window : 3.0 * kU * std::abs(lg);
    double rel = (3.0 + 2.0 * std::abs(t)) * kU +
                 std::numbers::ln2 * (std::abs(y) * err_log + 2.0 * kU * std::abs(t));
    rel = std::min(rel, 1.0);  // a bigger relative bound says nothing about a positive result
    own = rel * std::max(g_lo, g_hi);
  }
  e.abs = from_base + own;
  return e;
}

bool any_above(const glm::dvec3& value, const glm::dvec3& bound) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(value[i]) || value[i] > bound[i]) return true;
  }
  return false;
}

bool any_beyond_float(const glm::dvec3& value) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(value[i]) > kFloatRange) return true;
  }
  return false;
}

}  // namespace

std::string Tolerance::reasons() const {
  std::string out;
  auto add = [&out](bool flag, const char* name) {
    if (!flag) return;
    if (!out.empty()) out += '+';
    out += name;
  };
  add(cone_edge, "cone_edge");
  add(specular_gate_edge, "specular_gate_edge");
  add(glsl_undefined, "glsl_undefined");
  add(degenerate, "degenerate");
  add(out_of_range, "out_of_range");
  return out;
}

namespace {

// What every light's bounds share: the scene, the configuration, where the shader holds
// positions and the errors of n and v.
struct Frame {
  const Scene& scene;
  const Variant& variant;
  const ToleranceConfig& cfg;
  const Conventions& conv;
  glm::dvec3 origin;    // lit in view space, positions are relative to the eye
  glm::dvec3 p_shader;  // the sample as the shader holds it
  double dv;            // error of v
  double dn;            // error of n
};

// One light's inputs to its terms' bounds, filled step by step.
struct LightErrors {
  // The light's colours and geometry.
  glm::dvec3 l_a = glm::dvec3(0.0), l_d = glm::dvec3(0.0), l_s = glm::dvec3(0.0);
  const SpotLight* spot = nullptr;
  double dl = 0.0;       // error of l
  double rel_law = 0.0;  // relative error of the attenuation law
  double dnl = 0.0;      // error of n·l
  double dx = 0.0;       // error of the specular base
  // Attenuation factors and their absolute errors.
  double att = 0.0, datt = 0.0, aatt = 0.0, daatt = 0.0;
  // The spot factor inside the cone and its error; whether the sample is near a hard edge.
  double sf_in = 1.0, dsf_in = 0.0;
  bool near_edge = false;
};

// What the lights add up to: the final bound's error, Σ|term| and the discontinuities.
struct Sums {
  glm::dvec3 delta_total = glm::dvec3(0.0);
  glm::dvec3 magnitude = glm::dvec3(0.0);  // Σ|term|, for the rounding of the sum
  double term_count = 0.0;
  std::vector<glm::dvec3> jumps;  // discontinuities within reach; judged against the final bound
};

// The light's colours, the error of l and, for a positional light, that of its law.
LightErrors light_inputs(const Frame& f, const LightTerms& t) {
  const Scene& scene = f.scene;
  const ToleranceConfig& cfg = f.cfg;
  const Conventions& conv = f.conv;
  LightErrors e;
  e.dl = uniform_direction_error(cfg);
  const LightLaw& law = conv.law(t.kind);
  auto from_position = [&](const glm::dvec3& pos, const Attenuation& k) {
    e.dl = direction_error(pos - f.origin, f.p_shader, cfg);
    const bool defined = law.attenuation == AttenuationLaw::kQuadratic ||
                         law.attenuation == AttenuationLaw::kNone || k.c > 0.0;
    e.rel_law = law_relative_error(law, k, difference_error(pos - f.origin, f.p_shader, cfg),
                                   t.distance, f.variant) +
                (defined ? 0.0 : kInf);
  };
  if (t.kind == LightKind::Directional) {
    const DirLight& light = scene.dir_lights[t.index];
    e.l_a = light.ambient;
    e.l_d = light.diffuse;
    e.l_s = light.specular;
  } else if (t.kind == LightKind::Point) {
    const PointLight& light = scene.point_lights[t.index];
    e.l_a = light.ambient;
    e.l_d = light.diffuse;
    e.l_s = light.specular;
    from_position(light.pos, {light.attenuation, light.constant, light.linear, light.quadratic});
  } else {
    const SpotLight* spot = e.spot = &scene.spot_lights[t.index];
    e.l_a = spot->ambient;
    e.l_d = spot->diffuse;
    e.l_s = spot->specular;
    from_position(spot->pos, {spot->attenuation, spot->constant, spot->linear, spot->quadratic});
  }
  return e;
}

// Error of the specular base: n·h through the half vector, else r·v.
double specular_base_error(const Frame& f, const LightTerms& t, const glm::dvec3& v, double dl,
                           Tolerance& out) {
  const ToleranceConfig& cfg = f.cfg;
  if (uses_half_vector(f.conv, f.variant)) {
    const double m_lv = glm::length(t.l + v);
    const double dh = m_lv > 0.0 ? (dl + f.dv + 2.0 * kU) / m_lv + cfg.normalize_ulps * kU : kInf;
    if (!(dh <= cfg.degenerate_direction)) out.degenerate = true;
    return f.dn + dh + 4.0 * kU;
  }
  return (3.0 * dl + 4.0 * f.dn + 16.0 * kU) + f.dv + 4.0 * kU;
}

// Attenuation factors and their absolute errors.
void attenuation_errors(const Frame& f, const LightTerms& t, LightErrors& e) {
  const Variant& variant = f.variant;
  e.att = t.attenuation;
  e.datt = (t.kind == LightKind::Directional || variant.has(D::kAttenuationMissing))
               ? 0.0
               : e.att * e.rel_law;
  e.aatt = t.ambient_attenuation;
  const bool ambient_attenuated = f.conv.law(t.kind).ambient_attenuated
                                      ? !variant.has(D::kAmbientNotAttenuated)
                                      : variant.has(D::kAttenuationOnAmbient);
  e.daatt = (t.kind != LightKind::Directional && ambient_attenuated) ? e.aatt * e.rel_law : 0.0;
}

// The smooth cone's factor. The ramp (cos − cos γ)/(cos φ − cos γ) is continuous; clamp is
// 1-Lipschitz. cos φ and cos γ arrive as float uniforms or come from the shader's cos(), which
// has no guarantee: acos_floor stands for it, as for the hard cone.
void smooth_spot_factor(const Frame& f, const SpotCone& cone, double dcos, LightErrors& e,
                        Tolerance& out) {
  const ToleranceConfig& cfg = f.cfg;
  const SpotLight* spot = e.spot;
  const double ci = std::cos(spot->cutoff), co = std::cos(spot->outer_cutoff);
  const double dci = kU * std::abs(ci) + std::sin(spot->cutoff) * cfg.acos_floor;
  const double dco = kU * std::abs(co) + std::sin(spot->outer_cutoff) * cfg.acos_floor;
  const double width = std::abs(ci - co);
  const double ramp = (cone.cos_angle - co) / (ci - co);
  const double dramp =
      width > 0.0 ? (dcos + dco + std::abs(ramp) * (dci + dco)) / width + 4.0 * kU * std::abs(ramp)
                  : kInf;
  e.sf_in = cone.intensity;
  e.dsf_in = dramp;
  if (spot->has_exponent && !f.variant.has(D::kSpotExponentMissing)) {
    const double pw = glsl_pow(std::max(0.0, cone.cos_angle), spot->exponent);
    const PowError pe = pow_error(std::max(0.0, cone.cos_angle), dcos, spot->exponent, true);
    e.dsf_in = std::abs(cone.intensity) * pe.abs + std::abs(pw) * dramp;
    e.sf_in = cone.intensity * pw;
    if (pe.undefined && cone.in_cone) out.glsl_undefined = true;
  }
}

// The spot factor, in and at the edge of the cone.
void spot_factor(const Frame& f, const LightTerms& t, LightErrors& e, Tolerance& out) {
  const SpotLight* spot = e.spot;
  if (!spot) return;
  const ToleranceConfig& cfg = f.cfg;
  const Variant& variant = f.variant;
  const double safety = cfg.safety_factor;
  const double dcos = uniform_direction_error(cfg) + e.dl + 4.0 * kU;
  const SpotCone& cone = t.cone;
  if (cone.smooth) {
    smooth_spot_factor(f, cone, dcos, e, out);
  } else if (variant.has(D::kCutoffCosine)) {
    const double margin = safety * (dcos + kU * std::abs(cone.threshold));
    e.near_edge = std::abs(cone.cos_angle - cone.threshold) <= margin;
  } else {
    const double dangle = acos_interval(cone.cos_angle, dcos);
    const double margin = safety * (dangle + 2.0 * kU * std::abs(cone.threshold)) + cfg.acos_floor;
    e.near_edge = std::abs(cone.angle - cone.threshold) <= margin;
    // acos of a float that rounds past ±1 is undefined (NaN on llvmpipe): a shader that does
    // not clamp its argument may take either branch of the cone test there.
    // (A cosine clearly beyond ±1, from an axis not normalised, is predicted as clamped.)
    if (std::abs(1.0 - std::abs(cone.cos_angle)) <= safety * dcos) out.glsl_undefined = true;
  }
  if (!cone.smooth && spot->has_exponent && !variant.has(D::kSpotExponentMissing)) {
    e.sf_in = glsl_pow(std::max(0.0, cone.cos_angle), spot->exponent);
    const PowError pe = pow_error(std::max(0.0, cone.cos_angle), dcos, spot->exponent, true);
    e.dsf_in = pe.abs;
    if (pe.undefined && cone.in_cone) out.glsl_undefined = true;
  }
}

// The light's three term bounds into tb, its share of the sums, and what appears or vanishes
// when the cone or the n·l gate flips.
void term_bounds(const Frame& f, const LightTerms& t, const LightErrors& e, TermBounds& tb,
                 Sums& sums, Tolerance& out) {
  const Variant& variant = f.variant;
  const ToleranceConfig& cfg = f.cfg;
  const double safety = cfg.safety_factor;
  const Material& m = f.scene.material;
  const SpotLight* spot = e.spot;
  const double sf_in = e.sf_in, dsf_in = e.dsf_in, aatt = e.aatt, daatt = e.daatt;
  const bool in_cone = t.cone.in_cone;

  // Per-term values as the shader computes them, before the cone gate.
  const glm::dvec3 c_a = m.ambient * e.l_a, c_d = m.diffuse * e.l_d, c_s = m.specular * e.l_s;
  const double fd = variant.has(D::kDiffuseUnclamped) ? t.n_dot_l : std::max(0.0, t.n_dot_l);
  const bool spec_clamped = !variant.has(D::kSpecularUnclamped);
  const double base = spec_clamped ? std::max(0.0, t.spec_cos) : t.spec_cos;
  const bool gated_off = variant.has(D::kSpecularGatedByNdotl) && !(t.n_dot_l > 0.0);
  const double g = glsl_pow(base, m.shininess);
  const PowError ge = pow_error(base, e.dx, m.shininess, spec_clamped);
  if (ge.undefined && in_cone && !gated_off) out.glsl_undefined = true;

  const double scale = e.att * sf_in;
  const double dscale = e.att * dsf_in + sf_in * e.datt;
  glm::dvec3 d_amb(0.0), d_diff(0.0), d_spec(0.0);
  if (!variant.has(D::kAmbientMissing)) {
    d_amb = glm::abs(t.ambient) * (4.0 * kU) + glm::abs(c_a) * daatt;
    if (spot && f.conv.ambient_in_cone)
      d_amb = in_cone ? glm::abs(t.ambient) * (5.0 * kU) +
                            glm::abs(c_a) * (std::abs(sf_in) * daatt + std::abs(aatt) * dsf_in)
                      : glm::dvec3(0.0);
  }
  if (in_cone) {
    d_diff = glm::abs(c_d) * (std::abs(scale) * e.dnl + std::abs(fd) * dscale) +
             glm::abs(t.diffuse) * (6.0 * kU);
    if (!gated_off) {
      d_spec = glm::abs(c_s) * (std::abs(scale) * ge.abs + std::abs(g) * dscale) +
               glm::abs(t.specular) * (6.0 * kU);
    }
  }
  // Float32's range (float_range.h): a flush may zero a term; a partial product may overflow.
  const FloatRangeEffect fr = float_range(f.scene, t, fd, gated_off ? 0.0 : g, sf_in, in_cone);
  d_amb += fr.flush_ambient, d_diff += fr.flush_diffuse, d_spec += fr.flush_specular;
  if (fr.overflow) out.out_of_range = true;
  tb.ambient = safety * d_amb + cfg.absolute_floor;
  tb.diffuse = safety * d_diff + cfg.absolute_floor;
  tb.specular = safety * d_spec + cfg.absolute_floor;
  sums.delta_total += d_amb + d_diff + d_spec;
  sums.magnitude += glm::abs(t.ambient) + glm::abs(t.diffuse) + glm::abs(t.specular);
  sums.term_count += 3.0;
  if (any_beyond_float(t.ambient) || any_beyond_float(t.diffuse) || any_beyond_float(t.specular)) {
    out.out_of_range = true;
  }

  // Discontinuities: what appears or vanishes when the test flips.
  const glm::dvec3 spec_ungated = c_s * g * scale;
  if (spot && e.near_edge) {
    glm::dvec3 jump = glm::abs(c_d * fd * scale + (gated_off ? glm::dvec3(0.0) : spec_ungated));
    if (f.conv.ambient_in_cone) jump += glm::abs(c_a * aatt * sf_in);
    sums.jumps.push_back(jump);
  }
  if (variant.has(D::kSpecularGatedByNdotl) && in_cone && std::abs(t.n_dot_l) <= safety * e.dnl &&
      any_above(glm::abs(spec_ungated), tb.specular)) {
    out.specular_gate_edge = true;
  }
}

}  // namespace

Tolerance tolerance(const Scene& scene, const Surface& surface, const Shading& shading,
                    const Variant& variant, const ToleranceConfig& given) {
  Tolerance out;
  ToleranceConfig cfg = given;
  if (cfg.position_scale <= 0.0) cfg.position_scale = position_scale(scene, surface.p);
  const Conventions& conv = scene.conventions;
  out.lights.resize(shading.lights.size());
  const Material& m = scene.material;
  const double dn = cfg.normal_ulps * kU;
  // Positions as the shader holds them: lit in view space, every position is relative to the eye,
  // so a light and a surface point far from the camera cancel digits there (rotation keeps norms).
  const glm::dvec3 origin = conv.view_space ? scene.eye : glm::dvec3(0.0);
  const glm::dvec3 p_shader = surface.p - origin;
  const double dv = direction_error(scene.eye - origin, p_shader, cfg);
  if (!(dv <= cfg.degenerate_direction)) out.degenerate = true;
  const Frame f{scene, variant, cfg, conv, origin, p_shader, dv, dn};

  Sums sums;
  for (std::size_t li = 0; li < shading.lights.size(); ++li) {
    const LightTerms& t = shading.lights[li];
    if (!t.contributes) continue;  // all three terms are exactly 0
    LightErrors e = light_inputs(f, t);
    if (!(e.dl <= cfg.degenerate_direction)) out.degenerate = true;
    if (t.attenuation > kFloatRange || t.ambient_attenuation > kFloatRange) out.out_of_range = true;
    e.dnl = dn + e.dl + 4.0 * kU;
    e.dx = specular_base_error(f, t, shading.v, e.dl, out);
    attenuation_errors(f, t, e);
    spot_factor(f, t, e, out);
    term_bounds(f, t, e, out.lights[li], sums, out);
  }

  if (conv.global_ambient && !variant.has(D::kAmbientMissing)) {
    const glm::dvec3 a = glm::abs(m.ambient * scene.global_ambient);
    sums.delta_total += a * (3.0 * kU);
    sums.magnitude += a;
    sums.term_count += 1.0;
  }
  sums.delta_total += kU * sums.term_count * sums.magnitude;
  out.bound = cfg.safety_factor * sums.delta_total + cfg.absolute_floor;
  for (const glm::dvec3& jump : sums.jumps) {
    if (any_above(jump, out.bound)) out.cone_edge = true;
  }
  for (int i = 0; i < 3; ++i) {
    const double v = shading.total[i];
    if (std::isnan(v) && !out.degenerate) out.glsl_undefined = true;
    if (std::isinf(v) || std::abs(v) > kFloatRange) out.out_of_range = true;
  }
  out.undecidable = out.cone_edge || out.specular_gate_edge || out.glsl_undefined ||
                    out.degenerate || out.out_of_range;
  return out;
}

Tolerance tolerance(const Scene& scene, const Surface& surface, const Variant& variant,
                    const ToleranceConfig& config) {
  return tolerance(scene, surface, shade(scene, surface, variant), variant, config);
}

namespace {

// max_i error_i / bound_i, with 0/0 = 0 and x/0 = inf; NaN counts as inf.
double worst_ratio(const glm::dvec3& error, const glm::dvec3& bound) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    double r = error[i] == 0.0 ? 0.0 : error[i] / bound[i];
    if (std::isnan(r) || r < 0.0) r = kInf;
    worst = std::max(worst, r);
  }
  return worst;
}

}  // namespace

Comparison compare(const glm::dvec3& expected, const glm::dvec3& got, const glm::dvec3& bound,
                   bool clamp_allowed) {
  Comparison c;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(got[i])) c.got_non_finite = true;
    if (!std::isfinite(expected[i])) c.expected_non_finite = true;
  }
  c.error = glm::abs(got - expected);
  if (c.got_non_finite || c.expected_non_finite) {
    c.ratio = kInf;
    return c;
  }
  c.ratio = worst_ratio(c.error, bound);
  c.pass = c.ratio <= 1.0;
  if (c.pass || !clamp_allowed) return c;

  const glm::dvec3 clamped_error = glm::abs(got - glm::clamp(expected, 0.0, 1.0));
  const double clamped_ratio = worst_ratio(clamped_error, bound);
  if (clamped_ratio < c.ratio) {
    c.error = clamped_error;
    c.ratio = clamped_ratio;
    c.pass = clamped_ratio <= 1.0;
    c.clamped = c.pass;
  }
  return c;
}

}  // namespace fiatlux::model
