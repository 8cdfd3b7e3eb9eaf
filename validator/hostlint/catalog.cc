#include "hostlint/hostlint.h"

#include "common/rule_ids.h"

namespace fiatlux::hostlint {

const std::vector<lint::RuleInfo>& rule_catalog() {
  static const std::vector<lint::RuleInfo> rules = {
      {rules::kHostNameUndeclared, "The host looks up a name the shaders do not declare",
       "glGetUniformLocation (or glGetAttribLocation, or a wrapper such as setVec3) returns -1 for "
       "a name the shaders do not declare, and every glUniform call with that location silently "
       "does nothing: the light stays black. Usually a misspelt member or a missing array index. "
       "Each lookup is judged against its own shader program's pair (docs/RULES.md): one of "
       "another program is not judged, and where the program is unknown a name like nothing the "
       "shaders or the spec declare is a warning, and one a --host-pair pair declares is none."},
      {rules::kHostNameInactive, "The host looks up a uniform the driver optimises out",
       "The shaders declare the uniform but never use it in the output, so the linker drops it: "
       "the "
       "lookup returns -1 and the value the host sets goes nowhere."},
      {rules::kHostUniformNeverSet, "A uniform the spec requires is never set",
       "No host code looks this uniform up, so it is never set and reads as zero (a light that is "
       "off, a black colour, a zero matrix)."},
      {rules::kHostUniformType, "A glUniform call of the wrong size or type",
       "The glUniform* variant (or a typed wrapper such as setFloat) does not fit the uniform's "
       "GLSL type, or its count is larger than the array: the call fails with "
       "GL_INVALID_OPERATION (or drops values) and the uniform keeps its old value."},
      {rules::kHostNameUnresolved, "A looked-up name is built at run time",
       "fiatlux cannot read a name built from values only known when the program runs, so it "
       "cannot check it."},
      {rules::kHostMacroBudget, "The host's macros expand past the scan budget",
       "The host scanner expands each file's object-like #defines up to a budget (docs/LIMITS.md) "
       "so that a file of doubling macros cannot make it run for hours; past it no macro is "
       "expanded and lookups whose names come from one are not checked."},
      {rules::kHostLookupPerFrame, "Locations looked up every frame",
       "glGetUniformLocation is a string search in the driver; the slides' advice is to look each "
       "location up once after linking and only call glUniform* per frame."},
  };
  return rules;
}

const lint::RuleInfo* find_rule(const std::string& id) {
  for (const auto& r : rule_catalog())
    if (id == r.id) return &r;
  return nullptr;
}

}  // namespace fiatlux::hostlint
