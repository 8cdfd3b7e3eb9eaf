// What a glUniform* call (or a typed wrapper such as setVec3) can set, and whether that fits a
// uniform's GLSL type. GL's rule (GL 4.6, 7.6.1): the call's size and type must match the
// uniform's, except that a bool may be set with the f, i or ui form and a sampler with 1i;
// anything else fails with GL_INVALID_OPERATION and leaves the uniform as it was.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "frontend/frontend.h"

namespace fiatlux::hostlint {

struct GlSetter {
  enum class Base { Float, Int, Uint, Double };
  Base base = Base::Float;
  int components = 1;        // 1 to 4; for a matrix, its columns
  int rows = 0;              // matrices only: 2 to 4; 0 for scalars and vectors
  bool takes_count = false;  // the ...v forms and matrices: (location, count, values)
};

// "glUniform3fv", "glProgramUniformMatrix4fv", "glUniform1i"; nothing for other names.
std::optional<GlSetter> parse_gl_uniform(std::string_view call);
// A wrapper named for its type: setFloat, setVec3, setMat4, setBool, setInt (case-insensitive
// after "set"); nothing when the name says no type (setUniform).
std::optional<GlSetter> parse_typed_setter(std::string_view call);

// Whether `s` can set a uniform of type `t` (true, too, when fiatlux does not know the type).
bool setter_fits(const GlSetter& s, const frontend::TypeInfo& t);
std::string describe(const GlSetter& s);  // "a float", "a vec3", "an int", "a mat4"
// The calls that set a uniform of this GLSL type: "glUniform3fv (or glUniform3f)".
std::string gl_call_for(const std::string& glsl_type);

}  // namespace fiatlux::hostlint
