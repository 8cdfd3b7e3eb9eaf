#include "model/half.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace fiatlux::model {
namespace {

// Every value is a double holding a binary16 number; each operation rounds its result.
double h(double x) { return to_half(x); }
glm::dvec3 h(const glm::dvec3& v) { return {h(v.x), h(v.y), h(v.z)}; }
glm::dvec3 add(const glm::dvec3& a, const glm::dvec3& b) { return h(a + b); }
glm::dvec3 sub(const glm::dvec3& a, const glm::dvec3& b) { return h(a - b); }
glm::dvec3 mul(const glm::dvec3& a, const glm::dvec3& b) { return h(a * b); }
glm::dvec3 scale(const glm::dvec3& a, double s) { return h(a * s); }
double dot(const glm::dvec3& a, const glm::dvec3& b) {
  return h(h(h(a.x * b.x) + h(a.y * b.y)) + h(a.z * b.z));
}
double length(const glm::dvec3& a) { return h(std::sqrt(dot(a, a))); }
glm::dvec3 normalize(const glm::dvec3& a) { return scale(a, h(1.0 / length(a))); }
double hpow(double x, double y) { return x < 0.0 ? NAN : h(std::pow(x, y)); }

// k_d L_d max(0, n·l) + k_s L_s max(0, r·v)^α (or n·h), at half precision.
glm::dvec3 diffuse_specular(const Scene& s, const glm::dvec3& n, const glm::dvec3& l,
                            const glm::dvec3& v, const glm::dvec3& ld, const glm::dvec3& ls) {
  const Material& m = s.material;
  const double ndotl = std::max(0.0, dot(n, l));
  double cosine = 0.0;
  if (s.conventions.specular == SpecularModel::kBlinnPhong) {
    cosine = dot(n, normalize(add(l, v)));
  } else {
    const glm::dvec3 r = sub(-l, scale(n, h(2.0 * dot(n, -l))));  // reflect(−l, n)
    cosine = dot(r, v);
  }
  const double spec = hpow(std::max(0.0, cosine), h(m.shininess));
  return add(scale(mul(h(m.diffuse), h(ld)), ndotl), scale(mul(h(m.specular), h(ls)), spec));
}

double attenuation(const LightLaw& law, double coefficient, double k_c, double k_l, double k_q,
                   double d) {
  switch (law.attenuation) {
    case AttenuationLaw::kInverseCD: return h(1.0 / h(h(coefficient) * d));
    case AttenuationLaw::kQuadratic:
      return h(1.0 / h(h(h(k_c) + h(h(k_l) * d)) + h(h(k_q) * h(d * d))));
    case AttenuationLaw::kNone: return 1.0;
    case AttenuationLaw::kInverseCD2: break;
  }
  return h(1.0 / h(h(h(coefficient) * d) * d));
}

// l = (pos − p)/d and the attenuation at d = length(pos − p), for a point or a spot light.
template <typename Light>
std::pair<glm::dvec3, double> toward(const LightLaw& law, const Light& light, const glm::dvec3& p) {
  const glm::dvec3 to = sub(h(light.pos), p);
  const double d = length(to);
  return {scale(to, h(1.0 / d)),
          attenuation(law, light.attenuation, light.constant, light.linear, light.quadratic, d)};
}

}  // namespace

double to_half(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  const double a = std::fabs(x);
  if (a >= 65520.0) return std::copysign(INFINITY, x);  // beyond the largest half, rounded
  int e = 0;
  std::frexp(a, &e);  // a = f·2^e, f in [0.5, 1)
  // 11 significant bits for normal halves (e ≥ −13); subnormals keep a fixed step of 2^−24.
  const int exponent = std::max(e, -13);
  const double step = std::ldexp(1.0, exponent - 11);
  return std::copysign(std::nearbyint(a / step) * step, x);
}

glm::dvec3 shade_half(const Scene& scene, const Surface& surface) {
  const Conventions& c = scene.conventions;
  const glm::dvec3 p = h(surface.p);
  const glm::dvec3 n = normalize(h(surface.n));
  const glm::dvec3 v = normalize(sub(h(scene.eye), p));
  const glm::dvec3 ka = h(scene.material.ambient);
  glm::dvec3 total(0.0);
  if (c.global_ambient) total = mul(ka, h(scene.global_ambient));
  for (const DirLight& d : scene.dir_lights) {
    if (!d.on) continue;
    if (!c.global_ambient) total = add(total, mul(ka, h(d.ambient)));
    const glm::dvec3 l = -normalize(h(d.dir));
    total = add(total, diffuse_specular(scene, n, l, v, d.diffuse, d.specular));
  }
  for (const PointLight& pl : scene.point_lights) {
    if (!pl.on) continue;
    const auto [l, att] = toward(c.point, pl, p);
    const glm::dvec3 ambient = mul(ka, h(pl.ambient));
    if (!c.global_ambient)
      total = add(total, c.point.ambient_attenuated ? scale(ambient, att) : ambient);
    total = add(total, scale(diffuse_specular(scene, n, l, v, pl.diffuse, pl.specular), att));
  }
  for (const SpotLight& sl : scene.spot_lights) {
    if (!sl.on) continue;
    const auto [l, att] = toward(c.spot, sl, p);
    const double cosine = dot(normalize(h(sl.dir)), -l);
    // In or out by the exact cosine: the note is about the arithmetic, not the cone's edge.
    const double exact_cos = glm::dot(glm::normalize(sl.dir), -glm::normalize(sl.pos - surface.p));
    double factor = 0.0;
    if (c.smooth_cone) {
      const double inner = std::cos(sl.cutoff), outer = std::cos(sl.outer_cutoff);
      factor = h(std::clamp(h(h(cosine - h(outer)) / h(h(inner) - h(outer))), 0.0, 1.0));
    } else if (std::acos(std::clamp(exact_cos, -1.0, 1.0)) <= sl.cutoff) {
      factor = sl.has_exponent ? hpow(std::max(cosine, 0.0), h(sl.exponent)) : 1.0;
    }
    glm::dvec3 ambient = mul(ka, h(sl.ambient));
    if (c.spot.ambient_attenuated) ambient = scale(ambient, att);
    if (c.ambient_in_cone) ambient = scale(ambient, factor);
    if (!c.global_ambient) total = add(total, ambient);
    total = add(total,
                scale(diffuse_specular(scene, n, l, v, sl.diffuse, sl.specular), h(factor * att)));
  }
  return total;
}

}  // namespace fiatlux::model
