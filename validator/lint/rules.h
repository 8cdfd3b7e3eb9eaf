// Factories for the rule families; rules.cc lists them in the order they run.
#pragma once

#include <memory>

#include "common/rule_ids.h"
#include "lint/lint.h"

namespace fiatlux::lint {

std::unique_ptr<Rule> make_version_rule();
std::unique_ptr<Rule> make_uniform_rule();
std::unique_ptr<Rule> make_attribute_rule();
std::unique_ptr<Rule> make_interface_rule();
std::unique_ptr<Rule> make_precision_rule();

// Helpers shared by the rules.
const char* glsl_name(spec::GlslType t);
// True when `declared` is a plausible misspelling of `wanted`: the same number of '.'-separated
// components, each within a third of its length (case-insensitive edit distance).
bool near_name(const std::string& wanted, const std::string& declared);

}  // namespace fiatlux::lint
