// Scenes fitted to colours the spec's interface binds together or hard-codes, and to its
// constants (catalogue.h, fit_interface): a correct shader sees exactly the scene the reference
// computes, and each term keeps the products k·L its probe chose wherever the interface allows.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "probes/catalogue.h"

namespace fiatlux::probes {
namespace {

using Triple = std::array<glm::dvec3, 3>;  // ambient, diffuse, specular

// The triple as the rule can give it: each group of members sharing one uniform takes, per
// component, the largest quantity / factor among them (so no product grows), times each factor;
// the constants their values.
Triple apply(const ColourRule& r, Triple t) {
  for (int g = 0; g < 3; ++g) {
    glm::dvec3 c(0.0);
    bool any = false;
    for (int m = 0; m < 3; ++m)
      if (!r.fixed[m] && r.group[m] == g) {
        c = glm::max(c, t[m] / r.factor[m]);
        any = true;
      }
    if (!any) continue;
    for (int m = 0; m < 3; ++m)
      if (!r.fixed[m] && r.group[m] == g) t[m] = r.factor[m] * c;
  }
  for (int m = 0; m < 3; ++m)
    if (r.fixed[m]) t[m] = r.value[m];
  return t;
}

// p / k per component, `keep` where k is 0.
glm::dvec3 divide(const glm::dvec3& p, const glm::dvec3& k, const glm::dvec3& keep) {
  glm::dvec3 out = keep;
  for (int c = 0; c < 3; ++c)
    if (k[c] > 0.0) out[c] = p[c] / k[c];
  return out;
}

struct Lit {
  int kind = 0;
  bool on = true;
  Triple colours;
};

struct Fitted {
  Triple k;
  std::vector<Triple> lights;
  glm::dvec3 global{0.0};
};

// How far a fitted scene's products are from the wanted ones.
double error(const Fitted& f, const Triple& k, const std::vector<Lit>& lit, const glm::dvec3& g) {
  double e = 0.0;
  auto diff = [](const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = glm::abs(a - b);
    return d.x + d.y + d.z;
  };
  for (size_t j = 0; j < lit.size(); ++j)
    for (int m = 0; m < 3; ++m)
      if (lit[j].on) e += diff(f.k[m] * f.lights[j][m], k[m] * lit[j].colours[m]);
  return e + diff(f.k[0] * f.global, k[0] * g);
}

// The material's rule first, the lights taking the products back; or the lights' rules first,
// the material taking them back.
Fitted fit(const Available& a, const Triple& k, const std::vector<Lit>& lit, const glm::dvec3& g,
           bool material_first) {
  Fitted f;
  f.k = material_first ? apply(a.material_colours, k) : k;
  for (const auto& l : lit) {
    Triple t = l.colours;
    if (material_first)
      for (int m = 0; m < 3; ++m) t[m] = divide(k[m] * l.colours[m], f.k[m], l.colours[m]);
    f.lights.push_back(apply(a.light_colours[l.kind], t));
  }
  if (!material_first) {
    for (int m = 0; m < 3; ++m)
      for (int c = 0; c < 3; ++c)
        for (size_t j = 0; j < lit.size(); ++j)
          if (lit[j].on && f.lights[j][m][c] > 0.0) {
            f.k[m][c] = k[m][c] * lit[j].colours[m][c] / f.lights[j][m][c];
            break;
          }
    f.k = apply(a.material_colours, f.k);
  }
  f.global = divide(k[0] * g, f.k[0], g);
  return f;
}

template <typename Light>
void gather(std::vector<Light>& lights, int kind, std::vector<Lit>& out) {
  for (const auto& l : lights) out.push_back({kind, l.on, {l.ambient, l.diffuse, l.specular}});
}
template <typename Light>
void scatter(std::vector<Light>& lights, const std::vector<Triple>& fitted, size_t& j) {
  for (auto& l : lights) {
    l.ambient = fitted[j][0];
    l.diffuse = fitted[j][1];
    l.specular = fitted[j][2];
    ++j;
  }
}

template <typename Light>
void constants(const LightConstants& c, std::vector<Light>& lights) {
  for (auto& l : lights) {
    if (c.attenuation) l.attenuation = *c.attenuation;
    if (c.constant) l.constant = *c.constant;
    if (c.linear) l.linear = *c.linear;
    if (c.quadratic) l.quadratic = *c.quadratic;
    if constexpr (requires { l.exponent; })
      if (c.exponent) l.exponent = *c.exponent;
  }
}

// Whether some light's specular can reach sample `x` (Phong: r·v above 0, with a margin).
bool specular_reaches(const model::Scene& s, const Sample& x) {
  const glm::dvec3 v = glm::normalize(s.eye - x.p);
  auto reaches = [&](const glm::dvec3& l, const glm::dvec3& ks_ls) {
    if (glm::length(ks_ls) == 0.0) return false;
    const glm::dvec3 r = 2.0 * glm::dot(x.n, l) * x.n - l;
    return glm::dot(r, v) > -1e-3;
  };
  const auto& k = s.material.specular;
  for (const auto& l : s.dir_lights)
    if (l.on && reaches(-glm::normalize(l.dir), k * l.specular)) return true;
  for (const auto& l : s.point_lights)
    if (l.on && reaches(glm::normalize(l.pos - x.p), k * l.specular)) return true;
  for (const auto& l : s.spot_lights)
    if (l.on && reaches(glm::normalize(l.pos - x.p), k * l.specular)) return true;
  return false;
}

}  // namespace

bool interface_binds_colours(const Available& a) {
  bool free = a.material_colours.free();
  for (const auto& r : a.light_colours) free = free && r.free();
  return !free;
}

void isolate_by_geometry(const Available& a, Probe& p) {
  if (p.term != Term::Diffuse || !interface_binds_colours(a) ||
      a.conventions.specular != model::SpecularModel::kPhong)
    return;
  std::vector<Sample> kept;
  for (const auto& x : p.samples)
    if (!specular_reaches(p.scene, x)) kept.push_back(x);
  // Too few left to judge the term (or no specular at all): the probe stays as it is.
  if (kept.size() == p.samples.size() || kept.size() < p.samples.size() / 8) return;
  p.samples = std::move(kept);
}

void fit_interface(const Available& a, model::Scene& s) {
  if (a.shininess) s.material.shininess = *a.shininess;
  if (a.whole_shininess) s.material.shininess = std::max(1.0, std::round(s.material.shininess));
  if (a.whole_exponent)
    for (auto& l : s.spot_lights) l.exponent = std::max(0.0, std::round(l.exponent));
  if (a.max_shininess) s.material.shininess = std::min(s.material.shininess, *a.max_shininess);
  if (a.max_exponent)
    for (auto& l : s.spot_lights) l.exponent = std::min(l.exponent, *a.max_exponent);
  constants(a.light_constants[1], s.point_lights);
  constants(a.light_constants[2], s.spot_lights);
  if (!interface_binds_colours(a)) return;
  const Triple k = {s.material.ambient, s.material.diffuse, s.material.specular};
  std::vector<Lit> lit;
  gather(s.dir_lights, 0, lit);
  gather(s.point_lights, 1, lit);
  gather(s.spot_lights, 2, lit);
  const Fitted m = fit(a, k, lit, s.global_ambient, true);
  const Fitted l = fit(a, k, lit, s.global_ambient, false);
  const Fitted& best =
      error(l, k, lit, s.global_ambient) < error(m, k, lit, s.global_ambient) ? l : m;
  s.material.ambient = best.k[0];
  s.material.diffuse = best.k[1];
  s.material.specular = best.k[2];
  s.global_ambient = best.global;
  size_t j = 0;
  scatter(s.dir_lights, best.lights, j);
  scatter(s.point_lights, best.lights, j);
  scatter(s.spot_lights, best.lights, j);
}

}  // namespace fiatlux::probes
