#include "model/internal/float_range.h"

#include <cmath>
#include <limits>
#include <initializer_list>

namespace fiatlux::model {
namespace {

constexpr double kFloatMin = 0x1p-126;  // the smallest normal float32
constexpr double kFloatMax = 3.4028234663852886e38;

// A term's factors, at most 7 (four factors and the attenuation's three divisors): a fixed array,
// since this runs for every sample of every hypothesis a diagnosis tries.
struct Factors {
  double v[8];
  int n = 0;
  Factors(std::initializer_list<double> values) {
    for (double x : values) v[n++] = x;
  }
  void push(double x) { v[n++] = x; }
  bool empty() const { return n == 0; }
};

// The smallest and largest product of a non-empty subset of |values| (zeros left out: they make
// the term exactly 0, which no flush changes).
struct Extremes {
  double lo = 1.0, hi = 1.0;
  bool any = false;
};
Extremes subset_extremes(const Factors& values) {
  Extremes e;
  double below = 1.0, above = 1.0, min1 = std::numeric_limits<double>::infinity(), max1 = 0.0;
  bool has_below = false, has_above = false;
  for (int i = 0; i < values.n; ++i) {
    const double a = std::abs(values.v[i]);
    if (!(a > 0.0) || !std::isfinite(a)) continue;
    e.any = true;
    if (a < 1.0) {
      below *= a;
      has_below = true;
    }
    if (a > 1.0) {
      above *= a;
      has_above = true;
    }
    min1 = std::min(min1, a);
    max1 = std::max(max1, a);
  }
  e.lo = has_below ? below : min1;
  e.hi = has_above ? above : max1;
  return e;
}

struct Verdict {
  bool flush = false, overflow = false;
};

// Whether every factor (non-zero, finite; zeros and non-finite ones are left out below too) lies
// within [1e-5, 1e5]: then no product of at most 7 of them, nor of their inverses, leaves
// [1e-35, 1e35], well inside float32's normal range, and there is nothing to judge. Most samples
// of most terms are so.
bool plainly_in_range(const Factors& values) {
  for (int i = 0; i < values.n; ++i) {
    const double a = std::abs(values.v[i]);
    if (!(a > 0.0) || !std::isfinite(a)) continue;
    if (a < 1e-5 || a > 1e5) return false;
  }
  return true;
}

// One term: its factors, with the attenuation either as a factor (`att`) or as divisors.
Verdict judge(const Factors& factors, double att, const Factors& divisors) {
  Verdict v;
  if (plainly_in_range(factors) && plainly_in_range(divisors) &&
      (att == 1.0 || plainly_in_range({att})))
    return v;
  Factors as_factor = factors;
  if (att != 1.0) as_factor.push(att);
  const Extremes a = subset_extremes(as_factor);
  if (a.any) {
    v.flush |= a.lo < kFloatMin;
    v.overflow |= a.hi > kFloatMax;
  }
  if (!divisors.empty()) {
    Factors with_inverses = factors;
    for (int i = 0; i < divisors.n; ++i) {
      const double d = divisors.v[i];
      with_inverses.push(d != 0.0 ? 1.0 / d : 0.0);
    }
    const Extremes b = subset_extremes(with_inverses);
    const Extremes den = subset_extremes(divisors);
    if (b.any) {
      v.flush |= b.lo < kFloatMin;
      v.overflow |= b.hi > kFloatMax;
    }
    if (den.any) {
      v.flush |= den.hi > kFloatMax;     // x / inf = 0
      v.overflow |= den.lo < kFloatMin;  // x / 0 = inf
    }
  }
  return v;
}

}  // namespace

FloatRangeEffect float_range(const Scene& scene, const LightTerms& t, double f, double g,
                             double spot_factor, bool lit) {
  FloatRangeEffect out;
  const Material& m = scene.material;
  glm::dvec3 l_a(0.0), l_d(0.0), l_s(0.0);
  double c = 0.0;
  if (t.kind == LightKind::Directional) {
    const DirLight& light = scene.dir_lights[t.index];
    l_a = light.ambient, l_d = light.diffuse, l_s = light.specular;
  } else if (t.kind == LightKind::Point) {
    const PointLight& light = scene.point_lights[t.index];
    l_a = light.ambient, l_d = light.diffuse, l_s = light.specular, c = light.attenuation;
  } else {
    const SpotLight& light = scene.spot_lights[t.index];
    l_a = light.ambient, l_d = light.diffuse, l_s = light.specular, c = light.attenuation;
  }
  // The divisor c·d·d of the attenuation, in the parts a shader multiplies.
  Factors divisors{};
  if (t.kind != LightKind::Directional && t.attenuation != 1.0)
    divisors = {c, t.distance, t.distance};
  const double sf = spot_factor;
  for (int i = 0; i < 3; ++i) {
    const Verdict va = judge({m.ambient[i], l_a[i]}, t.ambient_attenuation, {});
    const Verdict vd =
        lit ? judge({m.diffuse[i], l_d[i], f, sf}, t.attenuation, divisors) : Verdict{};
    const Verdict vs =
        lit ? judge({m.specular[i], l_s[i], g, sf}, t.attenuation, divisors) : Verdict{};
    if (va.flush) out.flush_ambient[i] = std::abs(t.ambient[i]);
    if (vd.flush) out.flush_diffuse[i] = std::abs(t.diffuse[i]);
    if (vs.flush) out.flush_specular[i] = std::abs(t.specular[i]);
    // Even a term that is 0 (n·l ≤ 0, a zero colour) may be inf · 0 = NaN in the shader.
    out.overflow |= va.overflow || vd.overflow || vs.overflow;
  }
  return out;
}

}  // namespace fiatlux::model
