#include "check/diagnose.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/strings.h"
#include "model/reference.h"

namespace fiatlux::check {
namespace {

Fit fit_all(const std::vector<const Observation*>& obs, const Hypothesis& h,
            const EvalSettings& settings) {
  Fit total;
  for (const auto* o : obs) merge(total, evaluate(*o->probe, o->result, h, settings));
  return total;
}

Hypothesis combine(const Hypothesis& a, const Hypothesis& b) {
  Hypothesis h = a;
  for (auto d : b.variant.deviations()) h.variant.set(d);
  if (h.input == InputDeviation::None) h.input = b.input;
  return h;
}

// How far a failed fit is from fitting, for "closest": the share of samples it gets wrong, then
// its worst ratio.
bool closer(const Fit& a, const Fit& b) {
  const double fa = a.decidable ? static_cast<double>(a.failed) / a.decidable : 1.0;
  const double fb = b.decidable ? static_cast<double>(b.failed) / b.decidable : 1.0;
  if (fa != fb) return fa < fb;
  return a.max_ratio < b.max_ratio;
}

std::string fmt(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

void add_fitted(probes::Term term, const spec::Spec& spec,
                const std::vector<const Observation*>& mine, Diagnosis& d) {
  if (term == probes::Term::Attenuation) {
    if (auto k = fitted_attenuation_exponent(mine)) {
      d.fitted["attenuation_exponent"] = *k;
      d.explanation += "; your light falls off as d^" + fmt(*k) + ", the model says d^-2";
    }
  }
  if (term == probes::Term::Spot && !mine.empty()) {
    if (auto edge = fitted_cone_edge(mine)) {
      d.fitted["cone_edge_rad"] = *edge;
      const auto& spots = mine.front()->probe->scene.spot_lights;
      if (!spots.empty()) {
        const double cutoff = spots.front().cutoff;
        std::string why;
        if (std::abs(*edge - std::acos(cutoff)) < 0.05) why = " = acos(" + fmt(cutoff) + ")?";
        if (std::abs(*edge - cutoff * M_PI / 180.0) < 0.02) why = " = the cutoff read as degrees?";
        d.explanation += "; your cone ends at about " + fmt(*edge) + " rad, the probe's cutoff is " +
                         fmt(cutoff) + " rad" + why;
      }
    }
  }
  (void)spec;
}

}  // namespace

std::optional<double> fitted_attenuation_exponent(const std::vector<const Observation*>& obs) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto* o : obs) {
    const auto& probe = *o->probe;
    if (probe.scene.point_lights.empty()) continue;
    const auto& light = probe.scene.point_lights.front();
    for (size_t i = 0; i < probe.samples.size() && i < o->result.color.size(); ++i) {
      if (!o->result.landed[i]) continue;
      const auto& s = probe.samples[i];
      model::Surface surf{s.p, s.n};
      const auto exact = model::shade(probe.scene, surf);
      const auto flat = model::shade(probe.scene, surf,
                                     model::Variant::of(model::Deviation::kAttenuationMissing));
      const glm::dvec3 got(o->result.color[i]);
      const double lit = (flat.diffuse.x + flat.diffuse.y + flat.diffuse.z) +
                         (flat.specular.x + flat.specular.y + flat.specular.z);
      const double signal = (got.x + got.y + got.z) -
                            (exact.ambient.x + exact.ambient.y + exact.ambient.z);
      if (!(lit > 1e-3) || !(signal > 1e-7) || !std::isfinite(signal)) continue;
      const double d = glm::length(light.pos - s.p);
      // signal = lit / (c·d^k)  →  log(signal·c/lit) = −k·log d
      const double x = std::log(d), y = std::log(signal * light.attenuation / lit);
      sx += x; sy += y; sxx += x * x; sxy += x * y;
      ++n;
    }
  }
  if (n < 8) return std::nullopt;
  const double denom = n * sxx - sx * sx;
  if (std::abs(denom) < 1e-12) return std::nullopt;
  return (n * sxy - sx * sy) / denom;
}

std::optional<double> fitted_cone_edge(const std::vector<const Observation*>& obs) {
  double widest_lit = -1, narrowest_dark = 10;
  for (const auto* o : obs) {
    const auto& probe = *o->probe;
    if (probe.scene.spot_lights.empty()) continue;
    const auto& spot = probe.scene.spot_lights.front();
    for (size_t i = 0; i < probe.samples.size() && i < o->result.color.size(); ++i) {
      if (!o->result.landed[i]) continue;
      const auto& s = probe.samples[i];
      const auto exact = model::shade(probe.scene, model::Surface{s.p, s.n});
      const glm::dvec3 got(o->result.color[i]);
      const double extra = (got.x + got.y + got.z) -
                           (exact.ambient.x + exact.ambient.y + exact.ambient.z);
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

void diagnose_terms(const spec::Spec& spec, const std::vector<Observation>& obs,
                    const EvalSettings& settings, std::vector<TermResult>& terms) {
  const auto& catalogue = mistake_catalogue();
  for (auto& term : terms) {
    if (term.status != TermStatus::Fail || term.id == "position") continue;
    std::vector<const Observation*> mine;
    probes::Term kind = probes::Term::Sum;
    for (const auto& o : obs)
      if (probes::term_id(o.probe->term) == term.id) {
        mine.push_back(&o);
        kind = o.probe->term;
      }
    if (mine.empty()) continue;

    Diagnosis d;
    std::vector<const MistakeEntry*> singles;
    std::vector<Fit> fits;
    const MistakeEntry* closest = nullptr;
    Fit closest_fit;
    for (const auto& e : catalogue) {
      if (e.accepted || e.needs_mesh) continue;
      Fit f = fit_all(mine, e.hypothesis, settings);
      if (f.fits()) {
        singles.push_back(&e);
        fits.push_back(f);
      } else if (!closest || closer(f, closest_fit)) {
        closest = &e;
        closest_fit = f;
      }
    }
    if (!singles.empty()) {
      double residual = 0;
      for (size_t i = 0; i < singles.size(); ++i) {
        d.mistakes.push_back(singles[i]->id);
        residual = std::max(residual, fits[i].max_ratio);
      }
      d.residual = residual;
      d.explanation = singles[0]->explanation;
      d.hint = singles[0]->hint;
      if (singles.size() > 1) {
        d.explanation += " (equivalent here:";
        for (size_t i = 1; i < singles.size(); ++i) d.explanation += " " + singles[i]->id;
        d.explanation += ")";
      }
      d.explanation += ", to within " + fmt(residual, 2) + " of the tolerance at every sample";
    } else {
      // Two mistakes at once (an accepted variant may be one of them).
      for (size_t i = 0; i < catalogue.size() && d.mistakes.empty(); ++i) {
        if (catalogue[i].needs_mesh) continue;
        for (size_t j = i + 1; j < catalogue.size(); ++j) {
          const auto &a = catalogue[i], &b = catalogue[j];
          if (b.needs_mesh || (a.accepted && b.accepted)) continue;
          if (a.hypothesis.input != InputDeviation::None && b.hypothesis.input != InputDeviation::None)
            continue;
          Fit f = fit_all(mine, combine(a.hypothesis, b.hypothesis), settings);
          if (!f.fits()) continue;
          for (const auto* e : {&a, &b})
            if (!e->accepted) d.mistakes.push_back(e->id);
          d.residual = f.max_ratio;
          d.explanation = a.explanation + "; and " + b.explanation;
          d.hint = a.hint + (a.hint.empty() || b.hint.empty() ? "" : "; ") + b.hint;
          break;
        }
      }
      if (d.mistakes.empty()) {
        d.explanation = "the output matches no known mistake";
        if (closest) {
          d.closest = closest->id;
          d.residual = closest_fit.max_ratio;
          d.explanation += "; the closest is " + closest->id + " (" +
                           std::to_string(closest_fit.failed) + " of " +
                           std::to_string(closest_fit.decidable) + " samples off)";
        }
        d.hint = "compare this term's code with the formula in the assignment";
      }
    }
    add_fitted(kind, spec, mine, d);
    term.diagnosis = std::move(d);
  }
}

}  // namespace fiatlux::check
