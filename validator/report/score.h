// Points for a check result: one item per scored term, a compile or lint failure scoring 0.
// Every grading format (text, JSON, Gradescope, PrairieLearn, JUnit, HTML, the batch summary)
// scores through here, and says how each item was decided with score_note().
//
// The arithmetic (the spec's "scoring" and "partial", spec::Scoring):
//   - a passing term earns its weight;
//   - "per_term": a failing term earns 0;
//   - "per_mistake" (the default): a failing term whose diagnosis names a mistake is charged only
//     where that mistake is charged: at the mistake's own term (check::home_term) when that term
//     fails and names it, else at the first failing term (in report order) that names it. Every
//     other term the mistake explains keeps its weight ("excused"). A failure no named mistake
//     explains is charged at its own term;
//   - "partial": "samples": a charged term earns its weight times the fraction of its decided
//     samples within tolerance, rounded (down, nearest or up) to a multiple of round_to, never
//     beyond the weight.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/result.h"
#include "report/context.h"
#include "spec/spec.h"

namespace fiatlux::report {

// How a scored term's points were decided.
enum class Charge {
  Pass,         // the term passes: its weight
  Mistake,      // a named mistake is charged here
  Unexplained,  // it fails and no named mistake explains it (or per_term scoring): charged here
  Excused,      // it fails because of a mistake charged under another term: its weight
};
const char* charge_name(Charge c);  // "pass", "mistake", "unexplained", "excused"

struct ScoreItem {
  std::string id;  // the term id
  double points = 0;
  double max_points = 0;
  bool passed = false;  // the term passes (an excused term does not, though it keeps its points)
  Charge charge = Charge::Pass;
  std::vector<std::string> mistakes;  // Mistake: those charged here; Excused: the one that excuses
  std::string charged_under;          // Excused: the term the mistake is charged under
  // Partial credit on a charged term: decided samples within tolerance of those decided.
  bool partial = false;
  int within = 0, decided = 0;
};

struct Score {
  double points = 0;
  double max_points = 0;
  std::vector<ScoreItem> items;
  spec::Scoring rules;
  double fraction() const { return max_points > 0 ? points / max_points : 0.0; }
};

// The default weight of each term (a spec's "points" may override them).
const std::map<std::string, double>& default_term_points();

// Skipped terms are not scored. A result that stopped at lint, or at the driver, carries every
// term the spec's lights call for as failed (run_check fills them), so it scores 0 of the full
// total. `overrides` replaces default weights by term id.
Score score_check(const check::CheckResult& result,
                  const std::map<std::string, double>& overrides = {},
                  const spec::Scoring& rules = {});

// The same with the context's "points" and "scoring" (what every format calls).
Score score_check(const check::CheckResult& result, const ReportContext& context);

// `weight` × `fraction` rounded as `rules` say, within [0, weight].
double partial_points(double weight, double fraction, const spec::Scoring& rules);

// One line on how the item was decided, the same words in every format:
// "fails because of `attenuation_linear`, charged under Attenuation: keeps its 1 point",
// "mistake `attenuation_linear` charged here: 0 of 1 point", "passes: 2 of 2 points",
// "no named mistake explains it: 0.73 of 1 point (partial credit: 1496 of 2048 samples ...)".
std::string score_note(const ScoreItem& item);

// The rules in words: "per mistake (each named mistake costs its points once), no partial credit".
std::string scoring_words(const spec::Scoring& rules);

// "score", "max_score", "scoring" and "score_items" as report.json and --json hold them.
void put_score_json(nlohmann::json& j, const Score& score);

}  // namespace fiatlux::report
