// The part of the preprocessor a uniform-name scan needs, applied to one file's tokens: directives
// are removed, code in a branch that is certainly off (#if 0, the #else of #if 1, #ifndef of a name
// this file defines) is dropped, and object-like #defines of this file are expanded where they are
// used (`#define LIGHT "dirLight"` makes `LIGHT ".on"` two adjacent literals). A condition fiatlux
// cannot evaluate (#ifdef _WIN32) keeps every branch: a lookup in either may run.
#pragma once

#include <vector>

#include "hostlint/lexer.h"

namespace fiatlux::hostlint {

// Expanded tokens take the position of the macro's use.
std::vector<Token> preprocess(const std::vector<Token>& tokens);

}  // namespace fiatlux::hostlint
