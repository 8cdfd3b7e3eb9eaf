#include "check/internal/fitted.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "check/internal/diagnose.h"
#include "check/internal/mistakes.h"
#include "check/internal/wording.h"

namespace fiatlux::check {
namespace {

// Whether the quantity is worth fitting for the mistakes named: when one of them says it fits it
// (MistakeEntry::fitted), or when none is named (the fitted value is the best clue left).
bool relevant_to(const std::vector<std::string>& ids, Fitted quantity) {
  if (ids.empty()) return true;
  for (const auto& id : ids)
    if (const MistakeEntry* e = find_mistake(id); e && e->fitted == quantity) return true;
  return false;
}

}  // namespace

std::string diagnosis_number(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

void add_fitted(probes::Term term, const spec::Spec& spec,
                const std::vector<const Observation*>& mine_all, Diagnosis& d) {
  // The cone edge is fitted on one probe, so that one cutoff is in question.
  std::vector<const Observation*> mine;
  for (const auto* o : mine_all)
    if (term != probes::Term::Spot || o->id() == mine_all.front()->id()) mine.push_back(o);
  if (term == probes::Term::Specular && relevant_to(d.mistakes, Fitted::Shininess)) {
    // The shininess the measured highlight fits, per probe: "your highlight fits shininess 16".
    // One value across probes that set different shininesses is a constant in the shader.
    std::vector<std::pair<double, double>> fits;  // wanted, fitted
    for (const auto* o : mine) {
      auto a = fitted_shininess(*o);
      if (!a) continue;
      const double want = o->probe->scene.material.shininess;
      d.fitted["shininess_" + diagnosis_number(want)] = *a;
      fits.emplace_back(want, *a);
    }
    // The median fit, and the probes that agree with it within 5 %: two thirds of them, set to
    // different shininesses, make a constant.
    std::vector<double> got;
    for (const auto& f : fits) got.push_back(f.second);
    std::sort(got.begin(), got.end());
    const double median = got.empty() ? 0.0 : got[got.size() / 2];
    std::set<double> agreeing_wants;
    size_t agreeing = 0;
    for (const auto& [want, a] : fits)
      if (std::abs(a - median) <= 0.05 * median) {
        ++agreeing;
        agreeing_wants.insert(want);
      }
    const spec::Field* constant = spec.material.member("shininess");
    if (constant && constant->is_constant() && constant->fit && !fits.empty()) {
      // The spec's shininess is a constant the shaders hard-code: the fit is the student's.
      d.fitted["shininess_constant"] = median;
      d.explanation += "; your shininess is the constant " + diagnosis_number(median) +
                       ", the spec's is " + diagnosis_number((*constant->constant)[0]);
    } else if (agreeing_wants.size() >= 2 && 3 * agreeing >= 2 * fits.size()) {
      d.fitted["shininess_constant"] = median;
      d.explanation += "; your highlight keeps shininess " + diagnosis_number(median) +
                       " whatever the material's shininess is set to (a constant in the shader?)";
    } else {
      for (const auto& [want, a] : fits)
        if (std::abs(a - want) > 0.05 * want)
          d.explanation += "; at shininess " + diagnosis_number(want) +
                           " your highlight fits shininess " + diagnosis_number(a);
    }
  }
  if (term == probes::Term::Attenuation && relevant_to(d.mistakes, Fitted::AttenuationExponent)) {
    if (auto k = fitted_attenuation_exponent(mine)) {
      d.fitted["attenuation_exponent"] = *k;
      d.explanation +=
          falloff_sentence(*k, fitted_attenuation_exponent(mine, true).value_or(0.0), spec);
    }
  }
  if (term == probes::Term::Spot && !mine.empty() && relevant_to(d.mistakes, Fitted::ConeEdge)) {
    if (auto edge = fitted_cone_edge(mine)) {
      d.fitted["cone_edge_rad"] = *edge;
      const auto& spots = mine.front()->probe->scene.spot_lights;
      if (!spots.empty())
        d.explanation +=
            cone_edge_sentence(*edge, spots.front().cutoff, spots.front().outer_cutoff, spec);
    }
  }
}

std::optional<double> fitted_attenuation_exponent(const std::vector<const Observation*>& obs,
                                                  bool of_model) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto* o : obs) {
    if (!o->probe || o->probe->scene.point_lights.empty()) continue;
    const auto& probe = *o->probe;
    const auto& light = probe.scene.point_lights.front();
    for (size_t i = 0; i < probe.samples.size() && i < o->result.color.size(); ++i) {
      if (!o->result.landed[i]) continue;
      const auto& s = probe.samples[i];
      model::Surface surf{s.p, s.n};
      const auto exact = model::shade(probe.scene, surf);
      const auto flat = model::shade(probe.scene, surf,
                                     model::Variant::of(model::Deviation::kAttenuationMissing));
      const glm::dvec3 got = of_model ? exact.ambient + exact.diffuse + exact.specular
                                      : glm::dvec3(o->result.color[i]);
      const double lit = (flat.diffuse.x + flat.diffuse.y + flat.diffuse.z) +
                         (flat.specular.x + flat.specular.y + flat.specular.z);
      const double signal =
          (got.x + got.y + got.z) - (exact.ambient.x + exact.ambient.y + exact.ambient.z);
      if (!(lit > 1e-3) || !(signal > 1e-7) || !std::isfinite(signal)) continue;
      const double d = glm::length(light.pos - s.p);
      // signal = lit / (c·d^k)  →  log(signal·c/lit) = −k·log d
      const double x = std::log(d), y = std::log(signal * light.attenuation / lit);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++n;
    }
  }
  if (n < 8) return std::nullopt;
  const double denom = n * sxx - sx * sx;
  if (std::abs(denom) < 1e-12) return std::nullopt;
  return (n * sxy - sx * sy) / denom;
}

std::optional<double> fitted_shininess(const Observation& o) {
  if (!o.probe || o.probe->scene.dir_lights.size() != 1 || !o.probe->scene.point_lights.empty() ||
      !o.probe->scene.spot_lights.empty())
    return std::nullopt;
  const auto& probe = *o.probe;
  const auto& light = probe.scene.dir_lights.front();
  const glm::dvec3 ks_ls = probe.scene.material.specular * light.specular;
  const double c = ks_ls.x + ks_ls.y + ks_ls.z;
  if (!(c > 0)) return std::nullopt;
  std::vector<double> alphas;
  for (size_t i = 0; i < probe.samples.size() && i < o.result.color.size(); ++i) {
    if (!o.result.landed[i]) continue;
    const auto& s = probe.samples[i];
    const auto exact = model::shade(probe.scene, model::Surface{s.p, s.n});
    if (exact.lights.empty()) continue;
    const double x = exact.lights.front().spec_cos;
    const glm::dvec3 got(o.result.color[i]);
    const glm::dvec3 rest = exact.ambient + exact.diffuse;
    const double spec = (got.x + got.y + got.z - rest.x - rest.y - rest.z) / c;
    if (!(x > 0.05 && x < 0.9995) || !(spec > 1e-9 && spec < 1.0)) continue;
    alphas.push_back(std::log(spec) / std::log(x));
  }
  if (alphas.size() < 8) return std::nullopt;
  std::nth_element(alphas.begin(), alphas.begin() + static_cast<long>(alphas.size() / 2),
                   alphas.end());
  return alphas[alphas.size() / 2];
}

std::optional<double> fitted_cone_edge(const std::vector<const Observation*>& obs) {
  double widest_lit = -1, narrowest_dark = 10;
  for (const auto* o : obs) {
    if (!o->probe || o->probe->scene.spot_lights.empty()) continue;
    const auto& probe = *o->probe;
    const auto& spot = probe.scene.spot_lights.front();
    for (size_t i = 0; i < probe.samples.size() && i < o->result.color.size(); ++i) {
      if (!o->result.landed[i]) continue;
      const auto& s = probe.samples[i];
      const auto exact = model::shade(probe.scene, model::Surface{s.p, s.n});
      const glm::dvec3 got(o->result.color[i]);
      const double extra =
          (got.x + got.y + got.z) - (exact.ambient.x + exact.ambient.y + exact.ambient.z);
      const double angle = std::acos(std::clamp(
          glm::dot(glm::normalize(spot.dir), glm::normalize(s.p - spot.pos)), -1.0, 1.0));
      if (!std::isfinite(extra)) continue;
      if (extra > 1e-4) widest_lit = std::max(widest_lit, angle);
      else narrowest_dark = std::min(narrowest_dark, angle);
    }
    (void)spot;
  }
  if (widest_lit < 0 || narrowest_dark > 9) return std::nullopt;
  return 0.5 * (widest_lit + std::min(narrowest_dark, widest_lit + 0.05));
}

}  // namespace fiatlux::check
