#include "check/substitutions.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace fiatlux::check {
namespace {

using model::Deviation;
using model::Variant;

SubstitutionRule rule(const char* id, const char* term, Variant v, const char* sentence,
                      const char* hint) {
  return SubstitutionRule{id, term, v, sentence, hint};
}

size_t samples_of(const std::vector<const Observation*>& obs) {
  size_t total = 0;
  for (const auto* o : obs) total += o->samples();
  return total;
}

// At most how many of `total` samples may fail for a share of at least kLikelyShare: more than
// that, and the share of the decided samples (no more than all) is below it.
size_t share_limit(size_t total) {
  return static_cast<size_t>((1.0 - kLikelyShare) * static_cast<double>(total));
}

// `h` on every sample of `obs`, or nullopt as soon as more than `limit` fail: a rule that cannot
// reach its share costs only its first failures.
std::optional<Fit> fit_of(const std::vector<const Observation*>& obs, const Hypothesis& h,
                          const EvalSettings& settings, size_t limit) {
  EvalSettings bounded = settings;
  Fit fit;
  for (const auto* o : obs) {
    bounded.max_failed = limit - fit.failed;  // what the rest of the samples may still fail
    merge(fit, evaluate(*o, h, bounded));
    if (fit.failed > limit) return std::nullopt;
  }
  return fit;
}

// A probe of a passing term on which the rule predicts other than the model refutes it: the
// shader matched the model there.
bool refuted(const Hypothesis& h, const std::vector<const Observation*>& passing,
             const EvalSettings& settings) {
  EvalSettings quick = settings;
  quick.stop_at_first_failure = true;
  for (const auto* o : passing) {
    const Fit f = evaluate(*o, h, quick);
    if (f.decidable > 0 && f.failed > 0) return true;
  }
  return false;
}

std::string percent(double share) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * share);
  return buf;
}

}  // namespace

const std::vector<SubstitutionRule>& substitution_rules() {
  using D = Deviation;
  static const std::vector<SubstitutionRule> rules = {
      rule("ambient_uses_kd", "ambient", Variant::of(D::kAmbientUsesKd),
           "your ambient term follows the material's diffuse colour (k_d), not its ambient k_a",
           "the ambient term is material.ambient * light.ambient"),
      rule("diffuse_toward_eye", "diffuse", Variant::of(D::kDiffuseTowardEye),
           "your diffuse term follows the direction to the eye, not the direction to the light: "
           "max(0, n.v) where the model has max(0, n.l)",
           "the diffuse cosine is dot(n, l), l pointing from the surface to the light"),
      rule("diffuse_missing", "diffuse", Variant::of(D::kDiffuseMissing),
           "your output has no diffuse term: it stays the same however the light meets the "
           "surface",
           "add material.diffuse * light.diffuse * max(0.0, dot(n, l))"),
      rule("specular_uses_kd", "specular", Variant::of(D::kSpecularUsesKd),
           "your specular term follows the material's diffuse colour (k_d), not its specular k_s",
           "the specular term is material.specular * light.specular * pow(max(0.0, dot(r, v)), "
           "shininess)"),
      rule("specular_uses_light_diffuse", "specular", Variant::of(D::kSpecularUsesLightDiffuse),
           "your specular term follows the light's diffuse colour, not its specular colour",
           "the specular term is material.specular * light.specular * pow(...)"),
      rule("specular_times_ndotl", "specular", Variant::of(D::kSpecularTimesNdotl),
           "your specular term is multiplied by max(0, n.l) as well: the highlight dims where the "
           "light meets the surface at a slant",
           "the specular term has no n.l factor: k_s * L_s * pow(max(0.0, dot(r, v)), shininess)"),
      rule("specular_missing", "specular", Variant::of(D::kSpecularMissing),
           "your output has no specular term: no highlight anywhere",
           "add material.specular * light.specular * pow(max(0.0, dot(r, v)), shininess)"),
      rule("lit_missing", "spot", Variant::of({D::kDiffuseMissing, D::kSpecularMissing}),
           "the light adds only its ambient term: its diffuse and specular never reach the output",
           "add the light's diffuse + specular, attenuated, to the result"),
      rule("cone_inverted", "spot", Variant::of(D::kConeInverted),
           "your spot cone is inverted: lit outside the cutoff and dark inside it",
           "a point is in the cone when acos(dot(s, -l)) <= cutoff"),
      rule("cone_full_angle", "spot", Variant::of(D::kConeFullAngle),
           "your cone is half as wide as the model's: the cutoff is used as the full opening "
           "angle, where it is the half-angle from the axis",
           "compare the angle from the axis with the cutoff itself: acos(dot(s, -l)) <= cutoff"),
  };
  return rules;
}

namespace {

double share_of(const Fit& f) {
  return f.decidable == 0 ? 0.0 : 1.0 - static_cast<double>(f.failed) / f.decidable;
}

// Whether `h` fixes most of the samples where the model fails (cheap: a few dozen samples).
bool fixes_most(const std::vector<const Observation*>& mine, const Hypothesis& h,
                const SampleSubsets& residuals, const EvalSettings& settings) {
  Fit f;
  for (const auto* o : mine)
    if (auto it = residuals.find(o); it != residuals.end() && !it->second.empty())
      merge(f, evaluate_samples(*o, h, settings, it->second));
  return f.decidable == 0 || 2 * f.failed <= f.decidable;
}

bool rule_applies(const SubstitutionRule& r, const model::Conventions& conventions) {
  for (auto d : r.variant.deviations())
    if (!model::deviation_applies(d, conventions)) return false;
  return true;
}

}  // namespace

std::optional<Likely> likely_substitution(const std::string& term,
                                          const std::vector<const Observation*>& mine,
                                          const std::vector<const Observation*>& passing,
                                          const ObservationsByTerm& by_term,
                                          const SampleSubsets& residuals,
                                          const EvalSettings& settings, int budget,
                                          RuleVerdicts& verdicts) {
  if (mine.empty()) return std::nullopt;
  const auto& conventions = mine.front()->probe ? mine.front()->probe->scene.conventions
                                                : mine.front()->mesh->scene.conventions;
  // The term's own rules first: on a tie they win.
  std::vector<const SubstitutionRule*> order;
  for (const auto& r : substitution_rules())
    if (r.term == term) order.push_back(&r);
  for (const auto& r : substitution_rules())
    if (r.term != term) order.push_back(&r);
  std::optional<Likely> best;
  Fit best_fit;
  const size_t total = samples_of(mine);
  for (const SubstitutionRule* r : order) {
    if (!rule_applies(*r, conventions)) continue;
    for (Scope sc : {Scope::AllLights, Scope::Directional, Scope::Point, Scope::Spot}) {
      if (budget-- <= 0) return best;
      Hypothesis h;
      h.variant = r->variant;
      h.scope = sc;
      if (!fixes_most(mine, h, residuals, settings)) continue;
      // A rule must fit a greater share than the best so far: failed / decided below best's.
      // With failed · best.decided ≥ best.failed · total it cannot (decided ≤ total).
      size_t limit = share_limit(total);
      if (best) {
        if (best_fit.failed == 0) continue;  // nothing fits more than every sample
        const size_t f = best_fit.failed, d = best_fit.decidable;
        limit = std::min(limit, (f * total - 1) / d);
      }
      const std::optional<Fit> fit = fit_of(mine, h, settings, limit);
      if (!fit) continue;
      const Fit& f = *fit;
      const double share = share_of(f);
      if (share < kLikelyShare || (best && share <= best->share)) continue;
      const std::string key = r->id + "@" + std::to_string(static_cast<int>(sc));
      if (r->term != term) {
        auto home = by_term.find(r->term);
        if (home != by_term.end()) {
          auto known = verdicts.find(key + "#home");
          if (known == verdicts.end()) {
            const std::optional<Fit> at_home =
                fit_of(home->second, h, settings, share_limit(samples_of(home->second)));
            known = verdicts.emplace(key + "#home", at_home && share_of(*at_home) >= kLikelyShare)
                        .first;
          }
          if (!known->second) continue;
        }
      }
      auto known = verdicts.find(key + "#refuted");
      if (known == verdicts.end())
        known = verdicts.emplace(key + "#refuted", refuted(h, passing, settings)).first;
      if (known->second) continue;
      Likely l;
      l.rule = r->id;
      l.sentence = r->sentence;
      if (sc != Scope::AllLights)
        l.sentence += std::string(" (in the ") + scope_name(sc) + " light only)";
      l.share = share;
      l.samples = f.decidable;
      best = l;
      best_fit = f;
    }
  }
  if (best)
    best->sentence += " (rule " + best->rule + ": fits " + percent(best->share) +
                      " of the term's " + std::to_string(best->samples) + " samples)";
  return best;
}

const std::string& substitution_hint(const std::string& id) {
  static const std::string none;
  for (const auto& r : substitution_rules())
    if (r.id == id) return r.hint;
  return none;
}

}  // namespace fiatlux::check
