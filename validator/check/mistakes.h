// The catalogue of known mistakes (docs/MODEL.md's table), each a variant of the reference
// model: the same pure functions with one change, a stable id, an explanation and a fix hint
// pointing at the GLSL a student would have written. Accepted variants live here too, marked.
#pragma once

#include <string>
#include <vector>

#include "check/evaluate.h"

namespace fiatlux::check {

struct MistakeEntry {
  std::string id;
  Hypothesis hypothesis;
  std::string explanation;  // what the output shows, in plain language
  std::string hint;         // the GLSL to look for and what to write instead
  bool accepted = false;    // an accepted variant: a note, not a failure
  // Ids that are the same function of the inputs: no probe can separate them, so they are named
  // together (tests/unit/check proves each equivalence rather than assuming it).
  std::vector<std::string> equivalent;
  // Needs mesh probes (interpolation across a triangle) to show; point probes cannot.
  bool needs_mesh = false;
  // Needs an array of lights to show (tests/arrays covers it; the default spec has none).
  bool needs_arrays = false;
};

// The registry: adding a mistake is adding one entry in mistakes.cc.
const std::vector<MistakeEntry>& mistake_catalogue();
// The term a mistake belongs to (its probes exercise it), "" for one that concerns several (the
// inputs' mistakes). A mistake is named for a failing term only if it also explains the output on
// its own term's probes (diagnose.cc).
const std::string& home_term(const std::string& mistake_id);
const MistakeEntry* find_mistake(const std::string& id);
// Whether the mistake can occur under a spec's conventions (model::deviation_applies for each of
// its deviations): a Blinn-Phong spec has no "blinn_phong" mistake but a "phong_instead_of_blinn".
bool mistake_applies(const MistakeEntry& e, const model::Conventions& conventions);

}  // namespace fiatlux::check
