#include "check/internal/diagnose.h"
#include "check/internal/fitted.h"
#include "check/internal/substitutions.h"
#include "check/internal/wording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "common/strings.h"
#include "model/reference.h"

namespace fiatlux::check {
namespace {

// At most this many hypotheses are evaluated for one term (singles, one-light scopes, pairs):
// the search is bounded by work, never by time, so the same output gets the same diagnosis on
// any machine at any load. The catalogue's ~30 entries need about 30 + 90 + 435 for a term.
constexpr int kHypothesisBudget = 1200;
// And at most this many substitution rules (with their one-light forms) for a term that nothing
// in the catalogue explains (substitutions.h).
constexpr int kLikelyBudget = 64;

// Per observation of a failing term, the samples where the exact model fails (failing_samples):
// a hypothesis is tried there first, where it is most likely to be wrong too.
using Residuals = std::map<const Observation*, std::vector<size_t>>;

// `h` on the samples of `obs` where the model fails (Residuals), stopping at the first failure.
Fit residual_fit(const std::vector<const Observation*>& obs, const Hypothesis& h,
                 const EvalSettings& settings, const Residuals& residuals) {
  EvalSettings quick = settings;
  quick.stop_at_first_failure = true;
  Fit all;
  for (const auto* o : obs)
    if (auto it = residuals.find(o); it != residuals.end() && !it->second.empty()) {
      merge(all, evaluate_samples(*o, h, quick, it->second));
      if (all.failed > 0) break;
    }
  return all;
}

// All of `obs` for a hypothesis that is expected not to fit: stops at the first failing sample
// (most of the catalogue is rejected within a few samples; with `residuals`, tried there first).
// A rejected hypothesis's Fit counts the samples up to its first failure.
Fit fit_or_reject(const std::vector<const Observation*>& obs, const Hypothesis& h,
                  const EvalSettings& settings, const Residuals* residuals = nullptr) {
  EvalSettings quick = settings;
  quick.stop_at_first_failure = true;
  if (residuals) {
    Fit first = residual_fit(obs, h, settings, *residuals);
    if (first.failed > 0) return first;
  }
  // Stopping at the first failure changes nothing while nothing fails: a hypothesis that gets
  // through every sample has been evaluated in full.
  Fit partial;
  for (const auto* o : obs) {
    merge(partial, evaluate(*o, h, quick));
    if (partial.failed > 0) return partial;
  }
  return partial;
}

Hypothesis combine(const Hypothesis& a, const Hypothesis& b) {
  Hypothesis h = a;
  for (auto d : b.variant.deviations()) h.variant.set(d);
  if (h.input == InputDeviation::None) h.input = b.input;
  return h;
}

// How far a failed fit is from fitting, for "closest": the share of samples it gets wrong, then
// its worst ratio.
// Rejected fits stop at their first failing sample (fit_or_reject), so the closest is the one
// that held for the most samples before failing, then the smaller worst ratio.
bool closer(const Fit& a, const Fit& b) {
  if (a.decidable != b.decidable) return a.decidable > b.decidable;
  return a.max_ratio < b.max_ratio;
}

struct Candidate {
  explicit Candidate(const MistakeEntry* e = nullptr, const MistakeEntry* pair = nullptr,
                     Scope sc = Scope::AllLights)
      : entry(e), second(pair), scope(sc) {}
  const MistakeEntry* entry;
  const MistakeEntry* second;  // a pair
  Scope scope;
  Fit fit;
};

std::string scoped(const std::string& explanation, Scope scope) {
  if (scope == Scope::AllLights) return explanation;
  return explanation + " (in the " + scope_name(scope) + " light only)";
}

Hypothesis hypothesis_of(const Candidate& c) {
  Hypothesis h = c.entry->hypothesis;
  h.scope = c.scope;
  return c.second ? combine(h, c.second->hypothesis) : h;
}

// A candidate is refuted by any probe of a passing term on which it predicts other than the
// model: the shader matched the model there, so the mistake cannot be in it. (Probes of other
// failing terms prove nothing: a second mistake may be at work there.)
// The same candidate is judged against the same passing probes for every failing term: the
// verdict is kept by its key (entries and scope).
std::string candidate_key(const Candidate& c) {
  return c.entry->id + "+" + (c.second ? c.second->id : "") + "@" +
         std::to_string(static_cast<int>(c.scope));
}
using Verdicts = std::map<std::string, bool>;

// The light kinds (bit 0 directional, 1 point, 2 spot) whose contribution a hypothesis changes.
constexpr unsigned kDir = 1, kPoint = 2, kSpot = 4, kEvery = 7;
unsigned kinds_changed(const Hypothesis& h) {
  using D = model::Deviation;
  unsigned kinds = 0;
  if (h.input != InputDeviation::None || h.elements_used > 0 || h.output_scale != 1.0)
    kinds = kEvery;
  for (D d : h.variant.deviations()) {
    switch (d) {
      case D::kLightDirSign:
      case D::kDirNotNormalized: kinds |= kDir; break;
      case D::kAttenuationMissing:
      case D::kAttenuationLinear:
      case D::kAttenuationOnAmbient:
      case D::kAmbientNotAttenuated:
      case D::kAttenuationSquared:
      case D::kAttenuationTermsSwapped: kinds |= kPoint | kSpot; break;
      case D::kCutoffCosine:
      case D::kCutoffDegrees:
      case D::kSpotExponentMissing:
      case D::kSpotDirSign:
      case D::kSpotDirNotNormalized:
      case D::kCutoffNotConverted:
      case D::kCutoffCosineAsAngle:
      case D::kSpotEdgeHard:
      case D::kSpotIntensityUnclamped:
      case D::kConeInverted:
      case D::kConeFullAngle: kinds |= kSpot; break;
      default: kinds = kEvery;
    }
  }
  switch (h.scope) {
    case Scope::AllLights: return kinds;
    case Scope::Directional: return kinds & kDir;
    case Scope::Point: return kinds & kPoint;
    case Scope::Spot: return kinds & kSpot;
  }
  return kinds;
}

// The light kinds that light an observation's scene; with `off_too`, every kind it holds.
unsigned kinds_lit(const Observation& o, bool off_too) {
  const model::Scene& scene = o.probe ? o.probe->scene : o.mesh->scene;
  unsigned kinds = 0;
  for (const auto& l : scene.dir_lights) kinds |= (l.on || off_too) ? kDir : 0;
  for (const auto& l : scene.point_lights) kinds |= (l.on || off_too) ? kPoint : 0;
  for (const auto& l : scene.spot_lights) kinds |= (l.on || off_too) ? kSpot : 0;
  return kinds;
}

bool refuted(const Candidate& c, const std::vector<const Observation*>& passing,
             const EvalSettings& settings) {
  const Hypothesis h = hypothesis_of(c);
  EvalSettings quick = settings;
  quick.stop_at_first_failure = true;
  const unsigned changed = kinds_changed(h);
  const bool off_too = h.variant.has(model::Deviation::kLightOnIgnored);
  for (const auto* o : passing) {
    // The hypothesis predicts the exact model wherever it changes no light of the scene, and the
    // exact model fits a passing term's probes: nothing to learn there.
    if ((changed & kinds_lit(*o, off_too)) == 0) continue;
    const Fit f = evaluate(*o, h, quick);
    if (f.decidable > 0 && f.failed > 0) return true;
  }
  return false;
}

// The candidates that explain `mine`: single entries, then single entries in one light kind,
// then pairs. Empty when nothing fits; `closest` is then the best near miss.
// Every observation, by the id of the term its probe scores.
using ByTerm = std::map<std::string, std::vector<const Observation*>>;

// A candidate must explain its own mistakes' terms too (MistakeEntry::term): a name given for
// the specular term because the specular probes happen to set k_d = 0 must also fit the ambient
// probes it belongs to.
// Whether the candidate fits a home term's probes does not depend on the failing term it is
// tried for: the verdict is kept by candidate and home term (in `verdicts`).
bool fits_its_home(const Candidate& c, const std::string& term, const ByTerm& by_term,
                   const EvalSettings& settings, const Residuals& residuals, Verdicts& verdicts) {
  const Hypothesis h = hypothesis_of(c);
  for (const auto* e : {c.entry, c.second}) {
    if (!e) continue;
    const std::string& home = e->term;
    if (home.empty() || home == term) continue;
    auto it = by_term.find(home);
    if (it == by_term.end()) continue;
    const std::string key = candidate_key(c) + "#home:" + home;
    auto known = verdicts.find(key);
    if (known == verdicts.end())
      known =
          verdicts.emplace(key, fit_or_reject(it->second, h, settings, &residuals).fits()).first;
    if (!known->second) return false;
  }
  return true;
}

std::vector<Candidate> explain(const std::string& term, const std::vector<const Observation*>& mine,
                               const std::vector<const Observation*>& passing,
                               const ByTerm& by_term, const EvalSettings& settings,
                               Candidate& closest, bool pairs, Verdicts& verdicts,
                               const Residuals& residuals) {
  // A candidate that fits this term's probes must also fit its own term's probes (cheap: it
  // usually fails there at once) and no probe of a passing term may refute it; both verdicts are
  // kept across terms.
  auto at_home = [&](const Candidate& c) {
    return fits_its_home(c, term, by_term, settings, residuals, verdicts);
  };
  auto unrefuted = [&](const Candidate& c) {
    const std::string key = candidate_key(c);
    if (auto it = verdicts.find(key); it != verdicts.end()) return it->second;
    return verdicts.emplace(key, !refuted(c, passing, settings)).first->second;
  };
  // Only the mistakes the spec's conventions can have (every probe carries them in its scene).
  // Pointers into the static catalogue: the candidates returned keep them.
  std::vector<const MistakeEntry*> catalogue;
  if (!mine.empty()) {
    const auto& conventions = mine.front()->probe ? mine.front()->probe->scene.conventions
                                                  : mine.front()->mesh->scene.conventions;
    for (const auto& e : mistake_catalogue())
      if (mistake_applies(e, conventions)) catalogue.push_back(&e);
  }
  // Interpolation mistakes only show, and can only be told from the exact model, on meshes.
  const bool meshes = std::any_of(mine.begin(), mine.end(), [](auto* o) { return o->mesh; });
  auto usable = [&](const MistakeEntry& e) { return !e.accepted && (meshes || !e.needs_mesh); };
  std::vector<Candidate> found;
  bool have_closest = false;
  int budget = kHypothesisBudget;
  auto near_miss = [&](const Candidate& c) {
    if (!have_closest || closer(c.fit, closest.fit)) {
      closest = c;
      have_closest = true;
    }
  };
  // The cheapest evidence first: this term's samples where the model fails, then the candidate's
  // own term's probes, then every sample of this term, then the passing terms' probes.
  auto consider = [&](Candidate c, const Hypothesis& h) {
    if (budget-- <= 0) return;
    c.fit = residual_fit(mine, h, settings, residuals);
    if (c.fit.failed > 0) return near_miss(c);
    if (!at_home(c)) return near_miss(c);
    c.fit = fit_or_reject(mine, h, settings);
    if (!c.fit.fits()) return near_miss(c);
    if (unrefuted(c)) found.push_back(c);
  };
  for (const MistakeEntry* p : catalogue)
    if (usable(*p)) consider(Candidate(p), p->hypothesis);
  if (!found.empty()) return found;
  for (const MistakeEntry* p : catalogue) {
    const MistakeEntry& e = *p;
    if (!usable(e) || e.hypothesis.input != InputDeviation::None) continue;
    for (Scope sc : {Scope::Directional, Scope::Point, Scope::Spot}) {
      Hypothesis h = e.hypothesis;
      h.scope = sc;
      consider(Candidate(&e, nullptr, sc), h);
    }
  }
  if (!found.empty() || !pairs) return found;
  for (size_t i = 0; i < catalogue.size() && found.empty() && budget > 0; ++i) {
    const auto& a = *catalogue[i];
    if (a.needs_mesh && !meshes) continue;
    for (size_t j = i + 1; j < catalogue.size(); ++j) {
      const auto& b = *catalogue[j];
      if ((b.needs_mesh && !meshes) || (a.accepted && b.accepted)) continue;
      if (a.hypothesis.input != InputDeviation::None && b.hypothesis.input != InputDeviation::None)
        continue;
      consider(Candidate(&a, &b), combine(a.hypothesis, b.hypothesis));
    }
  }
  return found;
}

// What the output does where the model fails, for a term no known mistake explains: whether it
// is brighter or darker than the model and by what factor (the median of got/expected over the
// failing samples' summed colour), and the worst sample.
std::string describe_residual(const std::vector<const Observation*>& mine,
                              const EvalSettings& settings) {
  std::vector<double> ratios;
  int nan = 0, failed = 0, decided = 0;
  for (const auto* o : mine) {
    const Fit f = evaluate(*o, Hypothesis{}, settings);
    failed += f.failed;
    decided += f.decidable;
    nan += f.nan;
    if (!o->probe) continue;
    const auto& probe = *o->probe;
    for (size_t i = 0; i < probe.samples.size() && i < o->result.color.size(); ++i) {
      if (!o->result.landed[i]) continue;
      const bool cached = o->exact && o->exact->size() == probe.samples.size();
      const Prediction p =
          cached ? (*o->exact)[i] : predict_sample(probe, i, Hypothesis{}, settings);
      if (p.undecidable) continue;
      const glm::dvec3 got(o->result.color[i]);
      const double e = p.total.x + p.total.y + p.total.z, g = got.x + got.y + got.z;
      const glm::dvec3 err = glm::abs(got - p.total);
      if (!(err.x > p.bound.x || err.y > p.bound.y || err.z > p.bound.z)) continue;
      if (std::isfinite(g) && e > 1e-6) ratios.push_back(g / e);
    }
  }
  std::string out =
      std::to_string(failed) + " of " + std::to_string(decided) + " samples differ from the model";
  if (nan > 0) out += ", " + std::to_string(nan) + " of them NaN";
  if (ratios.size() >= 4) {
    std::nth_element(ratios.begin(), ratios.begin() + static_cast<long>(ratios.size() / 2),
                     ratios.end());
    const double m = ratios[ratios.size() / 2];
    if (m > 1.02)
      out += "; there the output is brighter than the model's, by a median factor of " +
             diagnosis_number(m);
    else if (m < 0.98)
      out += "; there the output is darker than the model's, at a median " + diagnosis_number(m) +
             " of it";
    else
      out +=
          "; there the output is about as bright as the model's but differs per channel or per "
          "sample";
  }
  return out;
}

}  // namespace

namespace {

// An output no mistake can explain, said in one sentence: NaN, zero or one colour everywhere.
std::string degenerate_output(const std::vector<Observation>& obs) {
  size_t n = 0, nan = 0, zero = 0, same = 0;
  glm::dvec3 first(0.0);
  bool have_first = false;
  auto look = [&](const glm::vec4& c) {
    const glm::dvec3 v(c);
    ++n;
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      ++nan;
      return;
    }
    if (std::abs(v.x) < 1e-7 && std::abs(v.y) < 1e-7 && std::abs(v.z) < 1e-7) ++zero;
    if (!have_first) {
      first = v;
      have_first = true;
    }
    const glm::dvec3 d = glm::abs(v - first);
    if (d.x < 1e-6 && d.y < 1e-6 && d.z < 1e-6) ++same;
  };
  for (const auto& o : obs) {
    if (o.probe) {
      for (size_t i = 0; i < o.result.color.size() && i < o.result.landed.size(); ++i)
        if (o.result.landed[i]) look(o.result.color[i]);
    } else {
      for (const auto& px : o.mesh_result.pixels) look(px.got);
    }
  }
  if (n < 16) return "";
  if (nan == n)
    return "your shader writes NaN (or infinity) everywhere: a division by zero or a "
           "pow/sqrt/acos of an out-of-range value in a term every pixel computes";
  if (zero == n)
    return "your output is 0 everywhere: no light reaches it; is a uniform outside "
           "the model (a mode switch, a count, a flag) reading 0, or is the colour "
           "never written?";
  if (same == n)
    return "your output is the same colour everywhere, whatever the lights, the "
           "material and the geometry: it ignores every light (a constant or a "
           "debug colour is written)";
  return "";
}

// An output that is NaN, 0 or one colour everywhere is said at once for every failing term: no
// mistake of the catalogue is worth searching for, and the sentence says more than "unexplained".
bool said_degenerate(const std::vector<Observation>& obs, std::vector<TermResult>& terms) {
  const std::string all = degenerate_output(obs);
  if (all.empty()) return false;
  for (auto& term : terms) {
    if (term.status != TermStatus::Fail || term.id == "position") continue;
    Diagnosis d;
    d.explanation = all;
    d.hint = "look at what main() writes to the output before the lighting terms";
    term.diagnosis = std::move(d);
  }
  return true;
}

// The diagnosis of a term the kept candidates explain: every mistake they name (equivalents
// together), the first candidate's explanation and hint, and the worst residual.
void name_mistakes(const std::vector<Candidate>& kept, Diagnosis& d) {
  const auto& first = kept.front();
  for (const auto& c : kept) {
    for (const auto* e : {c.entry, c.second}) {
      if (!e || e->accepted) continue;
      if (std::find(d.mistakes.begin(), d.mistakes.end(), e->id) == d.mistakes.end())
        d.mistakes.push_back(e->id);
    }
    d.residual = std::max(d.residual, c.fit.max_ratio);
  }
  d.explanation = scoped(first.entry->explanation, first.scope);
  d.hint = first.entry->hint;
  if (first.second) {
    d.explanation += "; and " + first.second->explanation;
    if (!first.second->hint.empty()) d.hint += (d.hint.empty() ? "" : "; ") + first.second->hint;
  }
  if (d.mistakes.size() > 1 && !first.second) {
    d.explanation += " (equivalent on these probes:";
    for (size_t i = 1; i < d.mistakes.size(); ++i) d.explanation += " " + d.mistakes[i];
    d.explanation += ")";
  }
  d.explanation +=
      ", to within " + diagnosis_number(d.residual, 2) + " of the tolerance at every sample";
}

// What the diagnosis keeps for one failing term while it weighs the candidates of every term.
struct FailingTerm {
  TermResult* term = nullptr;
  probes::Term kind{};                       // the probes' term
  std::vector<const Observation*> observed;  // its probes' observations
  std::vector<Candidate> found;              // the candidates that explain it
  Candidate nearest;                         // the best near miss, when none does
};

// The evidence every term's search shares: the observations by term, the probes of the passing
// terms (the evidence against a name, refuted above) and the failing terms' failing samples.
struct Evidence {
  ByTerm by_term;
  std::vector<const Observation*> passing;
  Residuals residuals;
};

Evidence gather_evidence(const std::vector<Observation>& obs, const std::vector<TermResult>& terms,
                         const EvalSettings& settings) {
  Evidence ev;
  for (const auto& term : terms) {
    if (term.status != TermStatus::Fail) continue;
    for (const auto& o : obs)
      if (probes::term_id(o.term()) == term.id) ev.residuals[&o] = failing_samples(o, settings, 32);
  }
  for (const auto& o : obs) ev.by_term[probes::term_id(o.term())].push_back(&o);
  for (const auto& term : terms) {
    if (term.status != TermStatus::Pass || term.id == "position") continue;
    for (const auto& o : obs)
      if (probes::term_id(o.term()) == term.id) ev.passing.push_back(&o);
  }
  return ev;
}

// The diagnosis of one failing term, once every term's candidates are known: the candidates that
// explain the most failing terms are named, or else the residual is described.
Diagnosis decide_term(const FailingTerm& f, const std::map<std::string, int>& explains,
                      const Evidence& ev, const EvalSettings& settings,
                      RuleVerdicts& rule_verdicts) {
  Diagnosis d;
  // One consistent story across terms: keep the candidates that explain the most failing
  // terms. Those left are the same function of every probe's inputs: named together.
  const auto explained = [&](const Candidate& c) { return explains.at(c.entry->id); };
  int best = 0;
  for (const auto& c : f.found) best = std::max(best, explained(c));
  std::vector<Candidate> kept;
  for (const auto& c : f.found)
    if (explained(c) == best || c.second) kept.push_back(c);
  if (!kept.empty()) {
    name_mistakes(kept, d);
    return d;
  }
  // No name explains every sample: the residual is described, not the nearest name.
  d.explanation = "no known mistake explains this term: " + describe_residual(f.observed, settings);
  const auto& c = f.nearest;
  if (c.entry) {
    d.closest = c.entry->id;  // in the JSON for tools; never given as the student's mistake
    d.residual = c.fit.max_ratio;
  }
  d.hint = "compare this term's code with the formula in the assignment";
  d.likely = likely_substitution(f.term->id, f.observed, ev.passing, ev.by_term, ev.residuals,
                                 settings, kLikelyBudget, rule_verdicts);
  if (d.likely) {
    d.explanation += ". Likely: " + d.likely->sentence;
    d.hint = substitution_hint(d.likely->rule);
  }
  return d;
}

}  // namespace

void diagnose_terms(const spec::Spec& spec, const std::vector<Observation>& obs,
                    const EvalSettings& settings, std::vector<TermResult>& terms, bool pairs) {
  if (said_degenerate(obs, terms)) return;
  const Evidence ev = gather_evidence(obs, terms, settings);
  std::vector<FailingTerm> failing;     // in the terms' order
  std::map<std::string, int> explains;  // mistake id → how many failing terms it explains
  Verdicts verdicts;
  RuleVerdicts rule_verdicts;
  for (auto& term : terms) {
    if (term.status != TermStatus::Fail || term.id == "position") continue;
    FailingTerm f;
    f.term = &term;
    for (const auto& o : obs)
      if (probes::term_id(o.term()) == term.id) {
        f.observed.push_back(&o);
        f.kind = o.term();
      }
    if (f.observed.empty()) continue;
    f.found = explain(term.id, f.observed, ev.passing, ev.by_term, settings, f.nearest, pairs,
                      verdicts, ev.residuals);
    std::set<std::string> ids;
    for (const auto& c : f.found) {
      ids.insert(c.entry->id);
      if (c.second) ids.insert(c.second->id);
    }
    for (const auto& id : ids) ++explains[id];
    failing.push_back(std::move(f));
  }
  for (const auto& f : failing) {
    Diagnosis d = decide_term(f, explains, ev, settings, rule_verdicts);
    // The catalogue's and the rules' texts are templates: in the spec's conventions and names.
    d.explanation = expand(d.explanation, spec);
    d.hint = expand(d.hint, spec);
    add_fitted(f.kind, spec, f.observed, d);
    f.term->diagnosis = std::move(d);
  }
}

}  // namespace fiatlux::check
