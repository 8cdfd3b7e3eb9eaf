// The part of the preprocessor a uniform-name scan needs, applied to one file's tokens: directives
// are removed, code in a branch that is certainly off (#if 0, the #else of #if 1, #ifndef of a name
// this file defines) is dropped, and object-like #defines of this file are expanded where they are
// used (`#define LIGHT "dirLight"` makes `LIGHT ".on"` two adjacent literals). A condition fiatlux
// cannot evaluate (#ifdef _WIN32) keeps every branch: a lookup in either may run.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "hostlint/internal/lexer.h"

namespace fiatlux::hostlint {

// The expansion budget (docs/LIMITS.md): at most kMaxHostExpansionTokens tokens come from macro
// bodies in one file, and macros nest at most kMaxHostMacroDepth deep. Past the budget no macro is
// expanded any more (its name stays as it is), so the scan stays linear in the file: 40 doubling
// #defines (2^40 tokens) cost the budget, not hours.
inline constexpr size_t kMaxHostExpansionTokens = size_t{1} << 20;  // 1048576
inline constexpr int kMaxHostMacroDepth = 32;

struct Preprocessed {
  std::vector<Token> tokens;
  // The use of a macro at which the budget ran out (its position, its name), when it did.
  std::optional<Token> over_budget;
};

// Expanded tokens take the position of the macro's use.
Preprocessed preprocess_file(const std::vector<Token>& tokens);
std::vector<Token> preprocess(const std::vector<Token>& tokens);

}  // namespace fiatlux::hostlint
