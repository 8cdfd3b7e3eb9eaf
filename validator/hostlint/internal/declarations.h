// The uniforms and vertex inputs a pair declares, read from its text without the compiler: for a
// pair that does not compile, so that its host code is still checked against the names it
// declares (`uniform vec3 eye;`, `uniform struct L { ... } light;`, `struct L {...}; uniform L
// lights[4];`, `layout(location = 0) in vec3 position;`). Every uniform counts as used, and
// nothing here says whether a type is right: only host-name-undeclared is judged from it.
#pragma once

#include "common/source.h"
#include "frontend/frontend.h"

namespace fiatlux::hostlint {

frontend::Reflection declared_names(const SourceFile& vertex, const SourceFile& fragment);

}  // namespace fiatlux::hostlint
