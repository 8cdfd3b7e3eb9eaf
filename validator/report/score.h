// Points for a check result: one item per scored term, a compile or lint failure scoring 0.
// Every grading format (Gradescope, PrairieLearn, JUnit, the batch summary) scores through here.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "check/check.h"

namespace fiatlux::report {

struct ScoreItem {
  std::string id;      // the term id, or "lint"
  double points = 0;
  double max_points = 0;
  bool passed = false;
};

struct Score {
  double points = 0;
  double max_points = 0;
  std::vector<ScoreItem> items;
  double fraction() const { return max_points > 0 ? points / max_points : 0.0; }
};

// The default weight of each term (a spec's "points" may override them).
const std::map<std::string, double>& default_term_points();

// Skipped terms are not scored. A result that stopped at lint, or at the driver, carries every
// term the spec's lights call for as failed (run_check fills them), so it scores 0 of the full
// total. `overrides` replaces default weights by term id.
Score score_check(const check::CheckResult& result,
                  const std::map<std::string, double>& overrides = {});

}  // namespace fiatlux::report
