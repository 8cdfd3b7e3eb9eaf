#include "model/reference.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <optional>

namespace fiatlux::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using D = Deviation;

// A colour term gated off is exactly 0, never 0·(something): 0·NaN or 0·inf would leak a NaN
// that the shader's `if` never computes.
glm::dvec3 gated(bool pass, const glm::dvec3& value) { return pass ? value : glm::dvec3(0.0); }

// The geometry and terms every kind of light shares, given its light vector and attenuation.
void shade_common(const Conventions& conv, const Material& m, const glm::dvec3& n,
                  const glm::dvec3& v, const glm::dvec3& l_a, const glm::dvec3& l_d,
                  const glm::dvec3& l_s, const Variant& variant, LightTerms& t) {
  t.contributes = t.on || variant.has(D::kLightOnIgnored);
  t.n_dot_l = glm::dot(n, t.l);
  const bool half = uses_half_vector(conv, variant);
  t.spec_dir = half ? half_vector(t.l, v) : reflection(t.l, n, variant);
  t.spec_cos = glm::dot(half ? n : v, t.spec_dir);
  if (!t.contributes) return;  // the terms stay 0
  // The substitution rules swap one input of a term for another (variant.h).
  const glm::dvec3& k_amb = variant.has(D::kAmbientUsesKd) ? m.diffuse : m.ambient;
  const glm::dvec3& k_spec = variant.has(D::kSpecularUsesKd) ? m.diffuse : m.specular;
  const glm::dvec3& l_spec = variant.has(D::kSpecularUsesLightDiffuse) ? l_d : l_s;
  const double diffuse_cos = variant.has(D::kDiffuseTowardEye) ? glm::dot(n, v) : t.n_dot_l;
  t.ambient = ambient_term(k_amb, l_a, variant) * t.ambient_attenuation;
  if (conv.ambient_in_cone) t.ambient = gated(t.cone.in_cone, t.ambient * t.cone.factor);
  // The cone gates diffuse and specular as the shader's `if` does; the factor is 1 for
  // non-spot lights.
  const double scale = t.attenuation * t.cone.factor;
  if (!variant.has(D::kDiffuseMissing))
    t.diffuse = gated(t.cone.in_cone, diffuse_term(m.diffuse, l_d, diffuse_cos, variant) * scale);
  if (variant.has(D::kSpecularMissing)) return;
  const double extra = variant.has(D::kSpecularTimesNdotl) ? std::max(0.0, t.n_dot_l) : 1.0;
  t.specular = gated(
      t.cone.in_cone,
      specular_term(k_spec, l_spec, t.spec_cos, m.shininess, t.n_dot_l, variant) * scale * extra);
}

}  // namespace

double glsl_pow(double x, double y) {
  if (std::isnan(x) || std::isnan(y)) return kNaN;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return y > 0.0 ? 0.0 : kNaN;
  return std::pow(x, y);
}

glm::dvec3 dir_light_vector(const glm::dvec3& dir, const Variant& variant) {
  const glm::dvec3 d = variant.has(D::kDirNotNormalized) ? dir : glm::normalize(dir);
  return variant.has(D::kLightDirSign) ? d : -d;
}

glm::dvec3 point_light_vector(const glm::dvec3& light_pos, const glm::dvec3& p) {
  return glm::normalize(light_pos - p);
}

double light_distance(const glm::dvec3& light_pos, const glm::dvec3& p) {
  return glm::length(light_pos - p);
}

glm::dvec3 view_vector(const glm::dvec3& eye, const glm::dvec3& p, const Variant& variant) {
  return variant.has(D::kViewVectorReversed) ? glm::normalize(p - eye) : glm::normalize(eye - p);
}

glm::dvec3 reflection(const glm::dvec3& l, const glm::dvec3& n, const Variant& variant) {
  // GLSL reflect(I, N) = I − 2·dot(N, I)·N, written out so the double result does not depend on
  // how GLM implements it.
  const glm::dvec3 incident = variant.has(D::kReflectWrongSign) ? l : -l;
  return incident - 2.0 * glm::dot(n, incident) * n;
}

glm::dvec3 half_vector(const glm::dvec3& l, const glm::dvec3& v) { return glm::normalize(l + v); }

double specular_cosine(const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                       const Variant& variant) {
  return specular_cosine(Conventions{}, n, l, v, variant);
}

double specular_cosine(const Conventions& conv, const glm::dvec3& n, const glm::dvec3& l,
                       const glm::dvec3& v, const Variant& variant) {
  if (uses_half_vector(conv, variant)) return glm::dot(n, half_vector(l, v));
  return glm::dot(reflection(l, n, variant), v);
}

bool uses_half_vector(const Conventions& conv, const Variant& variant) {
  return conv.specular == SpecularModel::kBlinnPhong ? !variant.has(D::kPhongInsteadOfBlinn)
                                                     : variant.has(D::kBlinnPhong);
}

namespace {

// The deviations of the attenuation under one light's law; nullopt for every other deviation.
std::optional<bool> law_deviation_applies(Deviation d, const LightLaw& law) {
  const bool attenuated = law.attenuation != AttenuationLaw::kNone;
  switch (d) {
    case D::kAttenuationMissing: return attenuated;
    case D::kAttenuationLinear: return attenuated && law.attenuation != AttenuationLaw::kInverseCD;
    case D::kAttenuationSquared: return law.attenuation == AttenuationLaw::kInverseCD;
    case D::kAttenuationTermsSwapped: return law.attenuation == AttenuationLaw::kQuadratic;
    case D::kAttenuationOnAmbient: return attenuated && !law.ambient_attenuated;
    case D::kAmbientNotAttenuated: return attenuated && law.ambient_attenuated;
    default: return std::nullopt;
  }
}

}  // namespace

bool deviation_applies(Deviation d, const Conventions& conv, LightKind kind) {
  if (auto a = law_deviation_applies(d, conv.law(kind)))
    return kind != LightKind::Directional && *a;
  return deviation_applies(d, conv);
}

bool deviation_applies(Deviation d, const Conventions& conv) {
  if (law_deviation_applies(d, conv.point))
    return *law_deviation_applies(d, conv.point) || *law_deviation_applies(d, conv.spot);
  const bool hard = !conv.smooth_cone;
  switch (d) {
    case D::kBlinnPhong: return conv.specular == SpecularModel::kPhong;
    case D::kPhongInsteadOfBlinn: return conv.specular == SpecularModel::kBlinnPhong;
    case D::kReflectWrongSign: return conv.specular == SpecularModel::kPhong;
    case D::kCutoffCosine:
    case D::kCutoffDegrees:
    case D::kConeInverted:
    case D::kConeFullAngle: return hard && conv.cutoff_units == CutoffUnits::kRadians;
    case D::kCutoffNotConverted: return hard && conv.cutoff_units == CutoffUnits::kDegrees;
    case D::kCutoffCosineAsAngle: return hard && conv.cutoff_units == CutoffUnits::kCosine;
    case D::kSpotEdgeHard:
    case D::kSpotIntensityUnclamped: return conv.smooth_cone;
    default: return d < D::kCount;
  }
}

glm::dvec3 ambient_term(const glm::dvec3& k_a, const glm::dvec3& l_a, const Variant& variant) {
  if (variant.has(D::kAmbientMissing)) return glm::dvec3(0.0);
  return k_a * l_a;
}

glm::dvec3 diffuse_term(const glm::dvec3& k_d, const glm::dvec3& l_d, double n_dot_l,
                        const Variant& variant) {
  const double f = variant.has(D::kDiffuseUnclamped) ? n_dot_l : std::max(0.0, n_dot_l);
  return k_d * l_d * f;
}

glm::dvec3 diffuse_term(const glm::dvec3& k_d, const glm::dvec3& l_d, const glm::dvec3& n,
                        const glm::dvec3& l, const Variant& variant) {
  return diffuse_term(k_d, l_d, glm::dot(n, l), variant);
}

glm::dvec3 specular_term(const glm::dvec3& k_s, const glm::dvec3& l_s, double spec_cos,
                         double alpha, double n_dot_l, const Variant& variant) {
  if (variant.has(D::kSpecularGatedByNdotl) && !(n_dot_l > 0.0)) return glm::dvec3(0.0);
  const double base = variant.has(D::kSpecularUnclamped) ? spec_cos : std::max(0.0, spec_cos);
  return k_s * l_s * glsl_pow(base, alpha);
}

glm::dvec3 specular_term(const glm::dvec3& k_s, const glm::dvec3& l_s, double alpha,
                         const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                         const Variant& variant) {
  return specular_term(k_s, l_s, specular_cosine(n, l, v, variant), alpha, glm::dot(n, l), variant);
}

double attenuation_law(double c, double d, const Variant& variant) {
  return variant.has(D::kAttenuationLinear) ? 1.0 / (c * d) : 1.0 / (c * d * d);
}

double attenuation_factor(double c, double d, const Variant& variant) {
  return variant.has(D::kAttenuationMissing) ? 1.0 : attenuation_law(c, d, variant);
}

double ambient_attenuation_factor(double c, double d, const Variant& variant) {
  return variant.has(D::kAttenuationOnAmbient) ? attenuation_law(c, d, variant) : 1.0;
}

double attenuation_law(const LightLaw& law, const Attenuation& k, double d,
                       const Variant& variant) {
  switch (law.attenuation) {
    case AttenuationLaw::kInverseCD2:
      return variant.has(D::kAttenuationLinear) ? 1.0 / (k.c * d) : 1.0 / (k.c * d * d);
    case AttenuationLaw::kInverseCD:
      return variant.has(D::kAttenuationSquared) ? 1.0 / (k.c * d * d) : 1.0 / (k.c * d);
    case AttenuationLaw::kQuadratic: {
      double lin = k.k_l, quad = k.k_q;
      if (variant.has(D::kAttenuationTermsSwapped)) std::swap(lin, quad);
      const double d2 = variant.has(D::kAttenuationLinear) ? d : d * d;
      return 1.0 / (k.k_c + lin * d + quad * d2);
    }
    case AttenuationLaw::kNone: return 1.0;
  }
  return 1.0;
}

double attenuation_factor(const LightLaw& law, const Attenuation& k, double d,
                          const Variant& variant) {
  return variant.has(D::kAttenuationMissing) ? 1.0 : attenuation_law(law, k, d, variant);
}

double ambient_attenuation_factor(const LightLaw& law, const Attenuation& k, double d,
                                  const Variant& variant) {
  const bool attenuated = law.ambient_attenuated ? !variant.has(D::kAmbientNotAttenuated)
                                                 : variant.has(D::kAttenuationOnAmbient);
  return attenuated ? attenuation_law(law, k, d, variant) : 1.0;
}

SpotCone spot_cone(const Conventions& conv, const SpotLight& light, const glm::dvec3& l,
                   const Variant& variant) {
  if (!conv.smooth_cone) {
    double cutoff = light.cutoff;
    if (variant.has(D::kCutoffNotConverted)) cutoff = light.cutoff * 180.0 / std::numbers::pi;
    if (variant.has(D::kCutoffCosineAsAngle)) cutoff = std::cos(light.cutoff);
    SpotCone cone =
        spot_cone(light.dir, l, cutoff, light.has_exponent ? light.exponent : 0.0, variant);
    if (!light.has_exponent && cone.in_cone) cone.factor = 1.0;
    return cone;
  }
  SpotCone cone;
  cone.smooth = true;
  const glm::dvec3 s =
      variant.has(D::kSpotDirNotNormalized) ? light.dir : glm::normalize(light.dir);
  cone.cos_angle = glm::dot(s, variant.has(D::kSpotDirSign) ? l : -l);
  cone.angle = std::acos(std::clamp(cone.cos_angle, -1.0, 1.0));
  const double cos_inner = std::cos(light.cutoff), cos_outer = std::cos(light.outer_cutoff);
  if (variant.has(D::kSpotEdgeHard)) {
    cone.smooth = false;
    cone.threshold = light.cutoff;
    cone.in_cone = cone.angle <= cone.threshold;
    cone.intensity = cone.in_cone ? 1.0 : 0.0;
  } else {
    cone.threshold = light.outer_cutoff;
    const double ramp = (cone.cos_angle - cos_outer) / (cos_inner - cos_outer);
    cone.intensity = variant.has(D::kSpotIntensityUnclamped) ? ramp : std::clamp(ramp, 0.0, 1.0);
    cone.in_cone = variant.has(D::kSpotIntensityUnclamped) || ramp > 0.0;
  }
  if (!cone.in_cone) {
    cone.factor = 0.0;
    return cone;
  }
  cone.factor = cone.intensity;
  if (light.has_exponent && !variant.has(D::kSpotExponentMissing))
    cone.factor *= glsl_pow(std::max(0.0, cone.cos_angle), light.exponent);
  return cone;
}

SpotCone spot_cone(const glm::dvec3& axis, const glm::dvec3& l, double cutoff, double exponent,
                   const Variant& variant) {
  SpotCone cone;
  const glm::dvec3 s = variant.has(D::kSpotDirNotNormalized) ? axis : glm::normalize(axis);
  cone.cos_angle = glm::dot(s, variant.has(D::kSpotDirSign) ? l : -l);
  cone.angle = std::acos(std::clamp(cone.cos_angle, -1.0, 1.0));
  cone.threshold = variant.has(D::kCutoffDegrees) ? cutoff * std::numbers::pi / 180.0 : cutoff;
  if (variant.has(D::kConeFullAngle)) cone.threshold /= 2.0;
  cone.in_cone = variant.has(D::kCutoffCosine) ? cone.cos_angle >= cone.threshold
                                               : cone.angle <= cone.threshold;
  if (variant.has(D::kConeInverted)) cone.in_cone = !cone.in_cone;
  if (!cone.in_cone) {
    cone.factor = 0.0;
  } else {
    // max(0, ·) as shaders write it: the same inside a cone narrower than π/2, and a cone test
    // that lets samples behind the light in (a mistake) then predicts 0, not NaN.
    cone.factor = variant.has(D::kSpotExponentMissing)
                      ? 1.0
                      : glsl_pow(std::max(0.0, cone.cos_angle), exponent);
  }
  return cone;
}

Shading shade(const Scene& scene, const Surface& surface, const Variant& variant) {
  Shading out;
  const Conventions& conv = scene.conventions;
  out.n = surface.n;
  out.v = view_vector(scene.eye, surface.p, variant);
  const Material& m = scene.material;
  out.lights.reserve(scene.dir_lights.size() + scene.point_lights.size() +
                     scene.spot_lights.size());

  for (std::size_t i = 0; i < scene.dir_lights.size(); ++i) {
    const DirLight& light = scene.dir_lights[i];
    LightTerms t;
    t.kind = LightKind::Directional;
    t.index = i;
    t.on = light.on;
    t.l = dir_light_vector(light.dir, variant);
    shade_common(conv, m, out.n, out.v, light.ambient, light.diffuse, light.specular, variant, t);
    out.lights.push_back(t);
  }
  for (std::size_t i = 0; i < scene.point_lights.size(); ++i) {
    const PointLight& light = scene.point_lights[i];
    LightTerms t;
    t.kind = LightKind::Point;
    t.index = i;
    t.on = light.on;
    t.l = point_light_vector(light.pos, surface.p);
    t.distance = light_distance(light.pos, surface.p);
    const Attenuation k{light.attenuation, light.constant, light.linear, light.quadratic};
    t.attenuation = attenuation_factor(conv.point, k, t.distance, variant);
    t.ambient_attenuation = ambient_attenuation_factor(conv.point, k, t.distance, variant);
    shade_common(conv, m, out.n, out.v, light.ambient, light.diffuse, light.specular, variant, t);
    out.lights.push_back(t);
  }
  for (std::size_t i = 0; i < scene.spot_lights.size(); ++i) {
    const SpotLight& light = scene.spot_lights[i];
    LightTerms t;
    t.kind = LightKind::Spot;
    t.index = i;
    t.on = light.on;
    t.l = point_light_vector(light.pos, surface.p);
    t.distance = light_distance(light.pos, surface.p);
    const Attenuation k{light.attenuation, light.constant, light.linear, light.quadratic};
    t.attenuation = attenuation_factor(conv.spot, k, t.distance, variant);
    t.ambient_attenuation = ambient_attenuation_factor(conv.spot, k, t.distance, variant);
    t.cone = spot_cone(conv, light, t.l, variant);
    shade_common(conv, m, out.n, out.v, light.ambient, light.diffuse, light.specular, variant, t);
    out.lights.push_back(t);
  }

  if (conv.global_ambient)
    out.ambient = ambient_term(variant.has(D::kAmbientUsesKd) ? m.diffuse : m.ambient,
                               scene.global_ambient, variant);
  for (const LightTerms& t : out.lights) {
    out.ambient += t.ambient;
    out.diffuse += t.diffuse;
    out.specular += t.specular;
  }
  out.total = out.ambient + out.diffuse + out.specular;
  return out;
}

}  // namespace fiatlux::model
