// Legacy GLSL's fixed-function built-ins a spec may bind a light, the material or the global
// ambient to (gl_LightSource[i], gl_FrontMaterial, gl_LightModel.ambient; specs/README.md "WebGL
// and legacy GLSL"): their names, and whether each binding means what a compatibility context
// feeds them.
#pragma once

#include <optional>
#include <string>

#include "common/expected.h"
#include "spec/spec.h"

namespace fiatlux::spec {

// "gl_LightSource[3]" → 3 (0 to 7, GL_LIGHT0 to GL_LIGHT7); nullopt for any other name.
std::optional<int> light_source_index(const std::string& name);

// Whether a struct's instance name is a fixed-function built-in: gl_LightSource[i] or
// gl_FrontMaterial.
bool fixed_function_struct(const std::string& name);

// After the whole spec is read: every member of a light named gl_LightSource[i] and of a material
// named gl_FrontMaterial is the built-in member its semantic stands for, in the built-in's type,
// under the spec's conventions (a spotCutoff is in degrees); no two lights share an index; a
// global ambient named gl_LightModel.ambient is a vec4. An Error of kind Input at the member.
Status check_fixed_function(const Spec& spec);

}  // namespace fiatlux::spec
