// The float precision a GLSL ES fragment shader computes at, as fiatlux reads it from the text: the
// lint's highp-term-mediump rule and the check's mediump notes (check/precision.cc) share it.
#pragma once

#include <optional>

#include "common/location.h"
#include "common/source.h"

namespace fiatlux::lint {

// Where a GLSL ES fragment shader declares its default float precision mediump or lowp
// (`precision mediump float;`, outside a comment) and nowhere highp: the declaration's location.
// nullopt for desktop GLSL, a shader declaring `precision highp float;` (the WebGL idiom under
// `#ifdef GL_FRAGMENT_PRECISION_HIGH` included) or one declaring none. A variable qualified
// highp does not change it: the rule reads the default alone.
std::optional<Location> mediump_float_default(const SourceFile& fragment);

}  // namespace fiatlux::lint
