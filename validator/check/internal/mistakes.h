// The catalogue of known mistakes (docs/MODEL.md's table), each a variant of the reference
// model: the same pure functions with one change, a stable id, an explanation and a fix hint
// pointing at the GLSL a student would have written. Accepted variants live here too, marked.
#pragma once

#include <string>
#include <vector>

#include "check/evaluate.h"

namespace fiatlux::check {

// What a diagnosis fits from the output when it names a mistake of the kind (check/fitted.cc),
// and says in its sentence: the shininess a highlight fits, the attenuation's exponent, where the
// cone ends.
enum class Fitted { None, Shininess, AttenuationExponent, ConeEdge };

// One known mistake: adding one is adding one entry in mistakes.cc (and the synthetic output of
// tests/unit/check/diagnose_test.cc names it without more).
struct MistakeEntry {
  std::string id;
  // The term its probes exercise (its home: a name given for another failing term must explain
  // this one's probes too, diagnose.cc); "" for one that concerns several (the inputs' mistakes).
  std::string term;
  Hypothesis hypothesis;    // the output it predicts: the model's variant, an input's deviation
  std::string explanation;  // what the output shows, in plain language
  std::string hint;         // the GLSL to look for and what to write instead
  Fitted fitted = Fitted::None;  // what its diagnosis fits and says, if anything
  bool accepted = false;         // an accepted variant: a note, not a failure
  // Ids that are the same function of the inputs: no probe can separate them, so they are named
  // together (tests/unit/check proves each equivalence rather than assuming it).
  std::vector<std::string> equivalent = {};
  // Needs mesh probes (interpolation across a triangle) to show; point probes cannot.
  bool needs_mesh = false;
  // Needs an array of lights to show (tests/arrays covers it; the default spec has none).
  bool needs_arrays = false;
};

// The registry: adding a mistake is adding one entry in mistakes.cc.
const std::vector<MistakeEntry>& mistake_catalogue();
// The term a mistake belongs to (MistakeEntry::term), "" for an id the catalogue does not hold.
const std::string& home_term(const std::string& mistake_id);
const MistakeEntry* find_mistake(const std::string& id);
// Whether the mistake can occur under a spec's conventions (model::deviation_applies for each of
// its deviations): a Blinn-Phong spec has no "blinn_phong" mistake but a "phong_instead_of_blinn".
bool mistake_applies(const MistakeEntry& e, const model::Conventions& conventions);

}  // namespace fiatlux::check
