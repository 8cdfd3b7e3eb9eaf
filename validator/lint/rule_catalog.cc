#include "lint/lint.h"

#include "common/rule_ids.h"

namespace fiatlux::lint {

const std::vector<RuleInfo>& rule_catalog() {
  static const std::vector<RuleInfo> rules = {
      {rules::kCompileError, "The shader does not compile",
       "glslang, the GLSL reference compiler, rejects this line."},
      {rules::kCompileWarning, "The compiler warns about this line",
       "glslang accepts the shader but warns about this line."},
      {rules::kLinkError, "The two stages do not link",
       "The vertex and fragment shaders do not fit together into one program."},
      {rules::kVersionMissing, "No #version line",
       "Without #version the shader is GLSL 1.10, which a 3.3 core context rejects."},
      {rules::kVersionNotAccepted, "A #version the spec does not accept",
       "The assignment's spec lists the GLSL versions and profiles its host program creates."},
      {rules::kUniformMissing, "A uniform the spec requires is not declared",
       "The host sets this uniform by name; without it the host's glUniform call does nothing."},
      {rules::kUniformMisspelled, "A uniform's name differs from the spec's",
       "The shader declares a name close to one the spec requires: the host looks up the spec's "
       "name, gets -1, and the value is never set."},
      {rules::kUniformType, "A uniform has the wrong GLSL type",
       "The host sets the uniform with the glUniform call for the spec's type; another type makes "
       "the call fail with GL_INVALID_OPERATION."},
      {rules::kUniformArraySize, "An array of lights has the wrong size",
       "The spec fixes how many lights of this type the host sets."},
      {rules::kUniformUnknown, "A used uniform the spec does not know",
       "The host never sets it, so it reads as zero."},
      {rules::kUniformUnused, "A required uniform never reaches the output",
       "The compiler optimises it out: glGetUniformLocation returns -1 and the host's glUniform "
       "call silently does nothing. Usually the term that should use it is missing."},
      {rules::kAttributeMissing, "A vertex attribute the spec requires is missing",
       "The host feeds positions and normals through these attributes."},
      {rules::kAttributeType, "A vertex attribute has the wrong type",
       "The host feeds the attribute with the spec's type."},
      {rules::kAttributeLocation, "A vertex attribute has the wrong location",
       "The host binds the attribute at the spec's fixed location."},
      {rules::kAttributeLocationUnset, "A vertex attribute has no fixed location",
       "Without layout(location = N) the linker picks the location; the host expects the spec's."},
      {rules::kVaryingBool, "A bool (or a struct holding one) passed between stages",
       "GLSL forbids bool and structs containing bool as vertex outputs and fragment inputs "
       "(GLSL 4.60, 4.3.4 and 4.3.6); glslang and Mesa accept it or explain it badly."},
      {rules::kVaryingNotFlat, "An integer or double fragment input without flat",
       "Integer and double fragment inputs cannot be interpolated and must be qualified flat."},
      {rules::kVaryingMismatch, "A fragment input's type differs from the output",
       "A fragment input must have the same type as the vertex output of the same name."},
      {rules::kVaryingUnfed, "A fragment input no vertex output feeds",
       "Every fragment input needs a vertex output of the same name and type."},
      {rules::kFragmentOutput, "The fragment shader has no colour output",
       "The fragment shader must write one output: the colour."},
      {rules::kFragmentOutputExtra, "More than one fragment output",
       "fiatlux takes the output at location 0 as the colour."},
      {rules::kHighpTermMediump, "A term the spec requires at highp computed at mediump",
       "The spec's highp_terms lists a term this GLSL ES fragment shader computes at its default "
       "mediump (or lowp) precision; GPUs that honour mediump compute it with 16-bit floats. The "
       "check fails the term only where the model itself at 16 bits misses its tolerance."},
  };
  return rules;
}

const RuleInfo* find_rule(const std::string& id) {
  for (const auto& r : rule_catalog())
    if (id == r.id) return &r;
  return nullptr;
}

}  // namespace fiatlux::lint
