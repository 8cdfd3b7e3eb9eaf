// Substitution rules: what the diagnosis says of a failing term that no catalogued mistake
// explains. Each rule is the model with one of the term's inputs or factors replaced by another
// quantity a student may have written instead (model/variant.h's substitution deviations): the
// ambient follows k_d instead of k_a, the specular the light's diffuse colour, the diffuse the
// direction to the eye, the cone is inverted... A rule that fits most of the term's samples,
// and that no probe of a passing term refutes, is given as "likely", with the share of samples it
// fits: a description from the evidence, never a mistake's name (docs/MODEL.md lists the rules).
// Adding a rule is one entry in substitutions.cc and one mutant in tests/mutants.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "check/check.h"

namespace fiatlux::check {

struct SubstitutionRule {
  // What the rule changes: a deviation of the model (model/variant.h), tried in all lights and
  // in each kind alone; only the first k elements of each light array (k fitted from 2 up); or
  // the whole output times a constant (fitted from the samples where the model fails).
  enum class Kind { Variant, FirstElements, OutputScale };
  std::string id;    // stable, as in docs/MODEL.md
  std::string term;  // the term whose inputs it swaps
  model::Variant variant;
  std::string sentence;  // what the output follows, in the student's terms ({k}, {n}: fitted)
  std::string hint;
  Kind kind = Kind::Variant;
};

const std::vector<SubstitutionRule>& substitution_rules();

// The rule (in one light kind or all) that best describes `term`'s failing output: it fits at
// least kLikelyShare of the term's decided samples, a rule of another term fits as much of its own
// term's probes (`by_term`), and no probe of a passing term contradicts it. Each candidate is tried
// first on `residuals` (the samples where the model fails), and on everything only if it fixes
// most of them. At most `budget` candidates; the same observations always give the same answer.
// `verdicts` keeps what does not depend on the term (a rule at home, refuted or not) for the
// next failing term of the same check.
inline constexpr double kLikelyShare = 0.97;
using SampleSubsets = std::map<const Observation*, std::vector<size_t>>;
using ObservationsByTerm = std::map<std::string, std::vector<const Observation*>>;
using RuleVerdicts = std::map<std::string, bool>;
std::optional<Likely> likely_substitution(const std::string& term,
                                          const std::vector<const Observation*>& mine,
                                          const std::vector<const Observation*>& passing,
                                          const ObservationsByTerm& by_term,
                                          const SampleSubsets& residuals,
                                          const EvalSettings& settings, int budget,
                                          RuleVerdicts& verdicts);
// The rule's hint ("" for an unknown id).
const std::string& substitution_hint(const std::string& id);

}  // namespace fiatlux::check
