// The diagnosis: when a term fails, evaluate the catalogue of known mistakes on the same samples
// with the same tolerance and name the entry that explains the output at every decidable sample;
// try pairs where no single entry does; otherwise report "unexplained" with the closest entry.
// Never name an entry that does not fit within tolerance.
#pragma once

#include "check/check.h"
#include "check/internal/mistakes.h"

namespace fiatlux::check {

// `pairs`: also try two mistakes at once where no single one explains a term.
void diagnose_terms(const spec::Spec& spec, const std::vector<Observation>& obs,
                    const EvalSettings& settings, std::vector<TermResult>& terms,
                    bool pairs = true);

// Fitted quantities, exposed for tests.
// The log-log slope of the measured falloff of diffuse + specular with distance (−2 for the
// model's inverse-square law); nullopt when too few samples carry signal. `of_model`: the same fit
// of the exact model's output over the same samples (the quadratic law has no single power).
std::optional<double> fitted_attenuation_exponent(const std::vector<const Observation*>& obs,
                                                  bool of_model = false);
// The shininess a directional-light probe's measured highlight fits (median over samples of
// log(specular / k_s L_s) / log(r·v)); nullopt for other probes or too little signal.
std::optional<double> fitted_shininess(const Observation& o);
// The angle (radians) where the measured cone ends: the midpoint between the widest lit sample
// and the narrowest unlit one; nullopt when the probes show no edge.
std::optional<double> fitted_cone_edge(const std::vector<const Observation*>& obs);

}  // namespace fiatlux::check
