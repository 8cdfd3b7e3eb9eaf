#include "model/reference.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

namespace fiatlux::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using D = Deviation;

// A colour term gated off is exactly 0, never 0·(something): 0·NaN or 0·inf would leak a NaN
// that the shader's `if` never computes.
glm::dvec3 gated(bool pass, const glm::dvec3& value) { return pass ? value : glm::dvec3(0.0); }

// The geometry and terms every kind of light shares, given its light vector and attenuation.
void shade_common(const Material& m, const glm::dvec3& n, const glm::dvec3& v,
                  const glm::dvec3& l_a, const glm::dvec3& l_d, const glm::dvec3& l_s,
                  const Variant& variant, LightTerms& t) {
  t.contributes = t.on || variant.has(D::kLightOnIgnored);
  t.n_dot_l = glm::dot(n, t.l);
  t.spec_dir = variant.has(D::kBlinnPhong) ? half_vector(t.l, v) : reflection(t.l, n, variant);
  t.spec_cos = glm::dot(variant.has(D::kBlinnPhong) ? n : v, t.spec_dir);
  if (!t.contributes) return;  // the terms stay 0
  t.ambient = ambient_term(m.ambient, l_a, variant) * t.ambient_attenuation;
  // The cone gates diffuse and specular as the shader's `if` does; the factor is 1 for
  // non-spot lights.
  const double scale = t.attenuation * t.cone.factor;
  t.diffuse = gated(t.cone.in_cone, diffuse_term(m.diffuse, l_d, t.n_dot_l, variant) * scale);
  t.specular =
      gated(t.cone.in_cone,
            specular_term(m.specular, l_s, t.spec_cos, m.shininess, t.n_dot_l, variant) * scale);
}

}  // namespace

double glsl_pow(double x, double y) {
  if (std::isnan(x) || std::isnan(y)) return kNaN;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return y > 0.0 ? 0.0 : kNaN;
  return std::pow(x, y);
}

glm::dvec3 dir_light_vector(const glm::dvec3& dir, const Variant& variant) {
  const glm::dvec3 d = glm::normalize(dir);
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
  if (variant.has(D::kBlinnPhong)) return glm::dot(n, half_vector(l, v));
  return glm::dot(reflection(l, n, variant), v);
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

SpotCone spot_cone(const glm::dvec3& axis, const glm::dvec3& l, double cutoff, double exponent,
                   const Variant& variant) {
  SpotCone cone;
  const glm::dvec3 s = glm::normalize(axis);
  cone.cos_angle = glm::dot(s, variant.has(D::kSpotDirSign) ? l : -l);
  cone.angle = std::acos(std::clamp(cone.cos_angle, -1.0, 1.0));
  cone.threshold = variant.has(D::kCutoffDegrees) ? cutoff * std::numbers::pi / 180.0 : cutoff;
  cone.in_cone = variant.has(D::kCutoffCosine) ? cone.cos_angle >= cone.threshold
                                               : cone.angle <= cone.threshold;
  if (!cone.in_cone) {
    cone.factor = 0.0;
  } else {
    cone.factor = variant.has(D::kSpotExponentMissing) ? 1.0 : glsl_pow(cone.cos_angle, exponent);
  }
  return cone;
}

Shading shade(const Scene& scene, const Surface& surface, const Variant& variant) {
  Shading out;
  out.n = surface.n;
  out.v = view_vector(scene.eye, surface.p, variant);
  const Material& m = scene.material;
  out.lights.reserve(scene.dir_lights.size() + scene.point_lights.size() +
                     scene.spot_lights.size());

  for (std::size_t i = 0; i < scene.dir_lights.size(); ++i) {
    const DirLight& light = scene.dir_lights[i];
    LightTerms t;
    t.kind = LightKind::kDirectional;
    t.index = i;
    t.on = light.on;
    t.l = dir_light_vector(light.dir, variant);
    shade_common(m, out.n, out.v, light.ambient, light.diffuse, light.specular, variant, t);
    out.lights.push_back(t);
  }
  for (std::size_t i = 0; i < scene.point_lights.size(); ++i) {
    const PointLight& light = scene.point_lights[i];
    LightTerms t;
    t.kind = LightKind::kPoint;
    t.index = i;
    t.on = light.on;
    t.l = point_light_vector(light.pos, surface.p);
    t.distance = light_distance(light.pos, surface.p);
    t.attenuation = attenuation_factor(light.attenuation, t.distance, variant);
    t.ambient_attenuation = ambient_attenuation_factor(light.attenuation, t.distance, variant);
    shade_common(m, out.n, out.v, light.ambient, light.diffuse, light.specular, variant, t);
    out.lights.push_back(t);
  }
  for (std::size_t i = 0; i < scene.spot_lights.size(); ++i) {
    const SpotLight& light = scene.spot_lights[i];
    LightTerms t;
    t.kind = LightKind::kSpot;
    t.index = i;
    t.on = light.on;
    t.l = point_light_vector(light.pos, surface.p);
    t.distance = light_distance(light.pos, surface.p);
    t.attenuation = attenuation_factor(light.attenuation, t.distance, variant);
    t.ambient_attenuation = ambient_attenuation_factor(light.attenuation, t.distance, variant);
    t.cone = spot_cone(light.dir, t.l, light.cutoff, light.exponent, variant);
    shade_common(m, out.n, out.v, light.ambient, light.diffuse, light.specular, variant, t);
    out.lights.push_back(t);
  }

  for (const LightTerms& t : out.lights) {
    out.ambient += t.ambient;
    out.diffuse += t.diffuse;
    out.specular += t.specular;
  }
  out.total = out.ambient + out.diffuse + out.specular;
  return out;
}

}  // namespace fiatlux::model
