// Matching the host's names (patterns with kWild for run-time array indices) against the uniforms
// the shaders declare, GL's way: "dirLight.on", "pointLights[2].pos", and for an array of a basic
// type both "weights" and "weights[3]".
#pragma once

#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "hostlint/internal/names.h"

namespace fiatlux::hostlint {

// kWild matches one or more digits; everything else matches itself.
bool index_glob(const std::string& pattern, const std::string& name);
// kWild matches one or more characters of any kind (for names only partly known).
bool loose_glob(const std::string& pattern, const std::string& name);

struct UniformMatch {
  const frontend::DeclaredUniform* uniform;
  int element;  // the index into an array of a basic type ("weights[3]" → 3), else -1
};
std::vector<UniformMatch> match_uniforms(const frontend::Reflection& r, const std::string& pattern);

// The pattern with every array index made kWild: "pointLights[4].pos" → "pointLights[*].pos".
std::string any_index(const std::string& pattern);

}  // namespace fiatlux::hostlint
