// The quantities a diagnosis fits from the measured output, said in its sentence: the shininess a
// highlight fits (and whether it is a constant), the attenuation's exponent, where a cone ends.
// Internal to check/ (diagnose.cc); the fitters themselves are declared in diagnose.h for tests.
#pragma once

#include <string>
#include <vector>

#include "check/check.h"

namespace fiatlux::check {

// A number as the diagnosis's sentences give it: `digits` significant digits.
std::string diagnosis_number(double v, int digits = 3);

// Adds to `d` what the term's probes let fit (Diagnosis::fitted) and says it in the explanation
// when it tells something: only for the mistakes it concerns, or for any when none is named.
void add_fitted(probes::Term term, const spec::Spec& spec,
                const std::vector<const Observation*>& mine_all, Diagnosis& d);

}  // namespace fiatlux::check
