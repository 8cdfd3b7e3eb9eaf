// attribute-missing, attribute-type, attribute-location, attribute-location-unset.
#include "common/glsl_version.h"
#include "lint/rules.h"

namespace fiatlux::lint {
namespace {

class AttributeRule : public Rule {
 public:
  const char* name() const override { return "attributes"; }

  void run(const LintInput& in, DiagnosticSink& sink) const override {
    const auto& refl = in.compiled.reflection;
    for (const auto& f : in.spec.attributes) {
      // gl_Vertex and gl_Normal: legacy GLSL declares them, the fixed-function arrays feed them.
      if (f.name.rfind("gl_", 0) == 0) continue;
      const std::string want = glsl_name(f.type);
      const auto* a = refl.attribute(f.name);
      // The host binds by location where the spec fixes one: a vertex input of another name at
      // that location is fed all the same.
      if (!a && f.location)
        for (const auto& other : refl.attributes)
          if (other.location == *f.location) a = &other;
      // An input outside the model (texture coordinates, a colour): the host feeds it a
      // constant, and a pair that does not read it needs none.
      if (!a && !f.value.empty()) continue;
      if (!a) {
        std::string hint = "declare 'layout (location = " + std::to_string(f.location.value_or(0)) +
                           ") in " + want + " " + f.name + ";' in the vertex shader";
        for (const auto& other : refl.attributes) {
          if (near_name(f.name, other.name)) {
            hint = "did you mean '" + f.name + "' for '" + other.name + "'? " + hint;
            break;
          }
        }
        sink.report(rules::kAttributeMissing, Location{in.vertex.path, 1, 1},
                    "the vertex shader has no input '" + f.name + "' (the vertex " + f.semantic +
                        ")" +
                        (f.location ? " and none at location " + std::to_string(*f.location)
                                    : std::string()),
                    hint, f.semantic);
        continue;
      }
      if (a->type.name != want || a->type.array_size != 0) {
        sink.report(
            rules::kAttributeType, a->where,
            "vertex input '" + a->name + "' is " + a->type.str() + "; the spec makes it " + want,
            "declare it as 'in " + want + " " + a->name + ";'");
      }
      if (!f.location) continue;
      // GLSL ES 1.00 and desktop GLSL before 3.30 cannot say a location: the host binds the input
      // by name (glBindAttribLocation or glGetAttribLocation), as fiatlux does.
      const int version = in.compiled.reflection.version;
      if (a->location < 0 && (version == 100 || (version < 330 && !is_es_version(version))))
        continue;
      if (a->location < 0) {
        sink.report(rules::kAttributeLocationUnset, a->where,
                    "vertex input '" + a->name +
                        "' has no layout location; the host binds it at "
                        "location " +
                        std::to_string(*f.location),
                    "write 'layout (location = " + std::to_string(*f.location) + ") in " + want +
                        " " + a->name + ";'");
      } else if (a->location != *f.location) {
        sink.report(rules::kAttributeLocation, a->where,
                    "vertex input '" + a->name + "' is at location " + std::to_string(a->location) +
                        " but the host feeds the " + f.semantic + " at location " +
                        std::to_string(*f.location),
                    "write 'layout (location = " + std::to_string(*f.location) + ")'");
      }
    }
  }
};

}  // namespace

std::unique_ptr<Rule> make_attribute_rule() { return std::make_unique<AttributeRule>(); }

}  // namespace fiatlux::lint
