// The one source of the sentences a check says about the model: each term's description, each
// mistake's explanation and hint, each substitution rule's sentence and hint, and the fitted
// quantities' sentences. Every one is built from the spec the check ran under: its conventions
// (the attenuation law, Phong or Blinn-Phong, a hard or smooth cone and the cutoff's units, how
// the ambient term is treated, which way the directional light points) and the names it binds
// (StructUniform::uniform_name; a constant is said as its value, never as a uniform). Every
// report format shows these sentences; tests/unit/check/wording_test.cc renders them under every
// convention and every bundled and test spec, and checks them against the spec they came from.
#pragma once

#include <string>
#include <vector>

#include "spec/spec.h"

namespace fiatlux::check {

struct MistakeEntry;

// What term `id` checks, in one sentence, under the spec's conventions ("" for an unknown id).
std::string term_description(const std::string& id, const spec::Spec& spec);

// The catalogue's texts are templates: `{kind.semantic}` (kind: dir, point, spot, light — the
// first light that has it — or material) is the GLSL the shaders read for that quantity (its
// uniform, `0.1 * lightColor` for a scaled colour, the number for a constant, words when the spec
// has none); `{transform.x}` and `{attribute.x}` likewise; and the convention-dependent phrases
// (`{law}`, `{atten_code}`, `{cone_code}`, ...) listed in wording.cc. expand() fills them in.
std::string expand(const std::string& text, const spec::Spec& spec);

// A mistake's explanation and hint under the spec (expand() of the catalogue's templates).
std::string mistake_explanation(const MistakeEntry& e, const spec::Spec& spec);
std::string mistake_hint(const MistakeEntry& e, const spec::Spec& spec);

// The model's attenuation law as a formula, "1/(c d^2)", "1/(c d)", "1/(k_c + k_l d + k_q d^2)".
std::string law_formula(model::AttenuationLaw law);
// The power of d the law falls off as (-2, -1), or 0 for the quadratic law (no single power).
int law_exponent(model::AttenuationLaw law);

// "; your light falls off as d^-1.00, the model says d^-2" (a power law), or, under the quadratic
// law, the model's own fitted falloff over the same samples (`model_k`).
std::string falloff_sentence(double fitted_k, double model_k, const spec::Spec& spec);

// "; your cone ends at about 0.8 rad, the probe's cutoff is 0.5 rad (sent as 28.6 degrees)": the
// model's edge is the cutoff of a hard cone and the outer cutoff of a smooth one; "" when the
// fitted edge is the model's. `cutoff` and `outer` are the probe's, in radians.
std::string cone_edge_sentence(double edge, double cutoff, double outer, const spec::Spec& spec);

// Every name the spec binds: each member's uniform (every element of an array), the transforms,
// the attributes, counts, "times" uniforms, the global ambient and the "set" uniforms. What a
// sentence may quote.
std::vector<std::string> bound_names(const spec::Spec& spec);

}  // namespace fiatlux::check
