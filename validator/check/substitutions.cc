#include "check/internal/substitutions.h"
#include "check/internal/fitted.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace fiatlux::check {
namespace {

using model::Deviation;
using model::Variant;

SubstitutionRule rule(const char* id, const char* term, Variant v, const char* sentence,
                      const char* hint,
                      SubstitutionRule::Kind kind = SubstitutionRule::Kind::Variant) {
  return SubstitutionRule{id, term, v, sentence, hint, kind};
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
    bounded.max_failed =
        limit - static_cast<size_t>(fit.failed);  // what the rest of the samples may still fail
    merge(fit, evaluate(*o, h, bounded));
    if (static_cast<size_t>(fit.failed) > limit) return std::nullopt;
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
           "the ambient term is {ambient_code}"),
      rule("diffuse_toward_eye", "diffuse", Variant::of(D::kDiffuseTowardEye),
           "your diffuse term follows the direction to the eye, not the direction to the light: "
           "max(0, n.v) where the model has max(0, n.l)",
           "the diffuse cosine is dot(n, l), l pointing from the surface to the light"),
      rule("diffuse_missing", "diffuse", Variant::of(D::kDiffuseMissing),
           "your output has no diffuse term: it stays the same however the light meets the "
           "surface",
           "add {material.diffuse} * {light.diffuse} * max(0.0, dot(n, l))"),
      rule("specular_uses_kd", "specular", Variant::of(D::kSpecularUsesKd),
           "your specular term follows the material's diffuse colour (k_d), not its specular k_s",
           "the specular term is {material.specular} * {light.specular} * pow(max(0.0, "
           "{spec_cos}), {material.shininess})"),
      rule("specular_uses_light_diffuse", "specular", Variant::of(D::kSpecularUsesLightDiffuse),
           "your specular term follows the light's diffuse colour, not its specular colour",
           "the specular term is {material.specular} * {light.specular} * pow(...)"),
      rule("specular_times_ndotl", "specular", Variant::of(D::kSpecularTimesNdotl),
           "your specular term is multiplied by max(0, n.l) as well: the highlight dims where the "
           "light meets the surface at a slant",
           "the specular term has no n.l factor: k_s * L_s * pow(max(0.0, {spec_cos}), "
           "{material.shininess})"),
      rule("specular_missing", "specular", Variant::of(D::kSpecularMissing),
           "your output has no specular term: no highlight anywhere",
           "add {material.specular} * {light.specular} * pow(max(0.0, {spec_cos}), "
           "{material.shininess})"),
      rule("lit_missing", "spot", Variant::of({D::kDiffuseMissing, D::kSpecularMissing}),
           "the light adds only its ambient term: its diffuse and specular never reach the output",
           "add the light's diffuse + specular{spot_attenuated} to the result"),
      rule("cone_inverted", "spot", Variant::of(D::kConeInverted),
           "your spot cone is inverted: lit outside the cutoff and dark inside it",
           "a point is in the cone when {cone_code}"),
      rule("cone_full_angle", "spot", Variant::of(D::kConeFullAngle),
           "your cone is half as wide as the model's: the cutoff is used as the full opening "
           "angle, where it is the half-angle from the axis",
           "compare the angle from the axis with the cutoff itself: {cone_code}"),
      rule("first_elements", "elements", Variant{},
           "only the first {k} of the {n} lights in your array contribute (elements 0 to {k-1}): "
           "your loop stops before the count",
           "loop up to the count: for (int i = 0; i < {count}; ++i)",
           SubstitutionRule::Kind::FirstElements),
      rule("output_scaled", "sum", Variant{},
           "your whole output is the model's times {k}: a factor the model does not have (a "
           "uniform the spec does not set, or a constant in the shader)",
           "remove the extra factor from the output (a uniform the host never sets reads its "
           "initialiser, or 0)",
           SubstitutionRule::Kind::OutputScale),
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

// One way a rule is tried: its hypothesis, the key its verdicts are kept by, its sentence.
struct Form {
  Hypothesis h;
  std::string key, sentence;
};

std::string replaced(std::string text, const std::string& name, const std::string& value) {
  for (size_t at = text.find(name); at != std::string::npos;
       at = text.find(name, at + value.size()))
    text.replace(at, name.size(), value);
  return text;
}

// The largest array of one kind of light in the term's scenes.
int array_size(const std::vector<const Observation*>& mine) {
  size_t n = 0;
  for (const auto* o : mine) {
    const model::Scene& sc = o->probe ? o->probe->scene : o->mesh->scene;
    n = std::max({n, sc.dir_lights.size(), sc.point_lights.size(), sc.spot_lights.size()});
  }
  return static_cast<int>(n);
}

// The factor between the output and the model where the model fails: the median of got / expected
// (each summed over its channels) over the point samples of `residuals`, as float32 holds it.
// nullopt when too few samples say it, or it is 1.
std::optional<double> fitted_scale(const std::vector<const Observation*>& mine,
                                   const SampleSubsets& residuals, const EvalSettings& settings) {
  std::vector<double> ratios;
  for (const auto* o : mine) {
    auto it = residuals.find(o);
    if (it == residuals.end()) continue;
    for (size_t i : it->second) {
      // The sample's expected and measured colour: its one-sample evaluation's worst.
      const Fit one = evaluate_samples(*o, Hypothesis{}, settings, {i});
      if (!one.worst) continue;
      const glm::dvec3 p = one.worst->expected, got = one.worst->got;
      const double e = p.x + p.y + p.z, g = got.x + got.y + got.z;
      if (!std::isfinite(g) || !(e > 1e-6)) continue;
      ratios.push_back(g / e);
    }
  }
  if (ratios.size() < 4) return std::nullopt;
  std::sort(ratios.begin(), ratios.end());
  const double k = static_cast<float>(ratios[ratios.size() / 2]);
  if (!std::isfinite(k) || std::abs(k - 1.0) < 1e-3 || k <= 0.0) return std::nullopt;
  return k;
}

// The hypotheses a rule stands for on this term.
std::vector<Form> forms_of(const SubstitutionRule& r, const std::vector<const Observation*>& mine,
                           const SampleSubsets& residuals, const EvalSettings& settings) {
  std::vector<Form> out;
  switch (r.kind) {
    case SubstitutionRule::Kind::Variant:
      for (Scope sc : {Scope::AllLights, Scope::Directional, Scope::Point, Scope::Spot}) {
        Form f;
        f.h.variant = r.variant;
        f.h.scope = sc;
        f.key = r.id + "@" + std::to_string(static_cast<int>(sc));
        f.sentence = r.sentence;
        if (sc != Scope::AllLights)
          f.sentence += std::string(" (in the ") + scope_name(sc) + " light only)";
        out.push_back(std::move(f));
      }
      break;
    case SubstitutionRule::Kind::FirstElements: {
      const int n = array_size(mine);
      for (int k = 2; k < n; ++k) {  // 1 is the catalogued first_element_only
        Form f;
        f.h.elements_used = k;
        f.key = r.id + "@" + std::to_string(k);
        f.sentence = replaced(replaced(replaced(r.sentence, "{k-1}", std::to_string(k - 1)), "{k}",
                                       std::to_string(k)),
                              "{n}", std::to_string(n));
        out.push_back(std::move(f));
      }
      break;
    }
    case SubstitutionRule::Kind::OutputScale:
      if (auto k = fitted_scale(mine, residuals, settings)) {
        Form f;
        f.h.output_scale = *k;
        f.key = r.id + "@" + diagnosis_number(*k, 9);
        f.sentence = replaced(r.sentence, "{k}", diagnosis_number(*k, 3));
        out.push_back(std::move(f));
      }
      break;
  }
  return out;
}

// A rule of another term must fit as much of its own term's probes (kept by its form's key).
bool fits_at_home(const SubstitutionRule& r, const Form& form, const ObservationsByTerm& by_term,
                  const EvalSettings& settings, RuleVerdicts& verdicts) {
  auto home = by_term.find(r.term);
  if (home == by_term.end()) return true;
  auto known = verdicts.find(form.key + "#home");
  if (known == verdicts.end()) {
    const std::optional<Fit> at_home =
        fit_of(home->second, form.h, settings, share_limit(samples_of(home->second)));
    known =
        verdicts.emplace(form.key + "#home", at_home && share_of(*at_home) >= kLikelyShare).first;
  }
  return known->second;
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
    for (const Form& form : forms_of(*r, mine, residuals, settings)) {
      if (budget-- <= 0) return best;
      const Hypothesis& h = form.h;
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
      if (r->term != term && !fits_at_home(*r, form, by_term, settings, verdicts)) continue;
      auto known = verdicts.find(form.key + "#refuted");
      if (known == verdicts.end())
        known = verdicts.emplace(form.key + "#refuted", refuted(h, passing, settings)).first;
      if (known->second) continue;
      Likely l;
      l.rule = r->id;
      l.sentence = form.sentence;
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
