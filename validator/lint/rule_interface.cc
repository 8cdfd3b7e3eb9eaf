// varying-bool, varying-not-flat, varying-mismatch, varying-unfed, fragment-output(-extra):
// the stage interface rules both compilers miss or explain badly.
#include <cctype>

#include "lint/rules.h"

namespace fiatlux::lint {
namespace {

using frontend::InterfaceVar;

// GLSL 1.10 to 1.40, 1.50 compatibility and ES 1.00 have the built-in outputs gl_FragColor and
// gl_FragData: a fragment shader there that writes one has its colour output.
bool writes_legacy_output(const SourceFile& fragment) {
  const auto v = frontend::find_version(fragment);
  const int number = v.number == 0 ? 110 : v.number;
  const bool legacy =
      number == 100 || number < 150 || (number == 150 && v.profile == "compatibility");
  if (!legacy) return false;
  for (const char* name : {"gl_FragColor", "gl_FragData"}) {
    const std::string n = name;
    for (size_t at = fragment.text.find(n); at != std::string::npos;
         at = fragment.text.find(n, at + 1)) {
      const size_t end = at + n.size();
      const auto word = [&](size_t i) {
        const char c = fragment.text[i];
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
      };
      if ((at == 0 || !word(at - 1)) && (end >= fragment.text.size() || !word(end))) return true;
    }
  }
  return false;
}

class InterfaceRule : public Rule {
 public:
  const char* name() const override { return "interface"; }
  // The interface can be checked from each stage's declarations even when linking failed.
  bool needs_link() const override { return false; }

  void run(const LintInput& in, DiagnosticSink& sink) const override {
    const auto& r = in.compiled.reflection;
    for (const auto& v : r.vertex_outputs) check_bool(v, "vertex output", sink);
    for (const auto& v : r.fragment_inputs) {
      check_bool(v, "fragment input", sink);
      if ((v.type.is_integer || v.type.is_double) && !v.flat && !v.type.has_bool) {
        sink.report(rules::kVaryingNotFlat, v.where,
                    "fragment input '" + v.name + "' is " + v.type.str() +
                        ": integer and double inputs cannot be interpolated and must be flat",
                    "write 'flat in " + v.type.str() + " " + v.name +
                        ";' (and 'flat out' in the vertex shader)");
      }
    }
    if (in.compiled.vertex_ok && in.compiled.fragment_ok) {
      for (const auto& fin : r.fragment_inputs) {
        const InterfaceVar* out = feeding_output(fin, r.vertex_outputs);
        if (!out) {
          const std::string what = !fin.block.empty()  ? "block '" + fin.block + "'"
                                   : fin.location >= 0 ? "'" + fin.name + "' (location " +
                                                             std::to_string(fin.location) + ")"
                                                       : "'" + fin.name + "'";
          sink.report(
              rules::kVaryingUnfed, fin.where,
              "fragment input " + what + " has no vertex output " +
                  (fin.block.empty()
                       ? fin.location >= 0 ? "of that name or location" : "of that name"
                       : "block of that name") +
                  " feeding it",
              fin.block.empty()
                  ? "declare 'out " + fin.type.str() + " " + fin.name +
                        ";' in the vertex shader and write it in main()"
                  : "declare 'out " + fin.block +
                        " { ... } name;' in the vertex shader "
                        "with the same members (blocks match by block name, GLSL 4.60 4.3.9)");
        } else if (out->type.str() != fin.type.str()) {
          sink.report(rules::kVaryingMismatch, fin.where,
                      "fragment input '" + fin.name + "' is " + fin.type.str() +
                          " but the vertex output is " + out->type.str(),
                      "give both the same type");
        }
      }
    }
    if (in.compiled.fragment_ok) {
      if (r.fragment_outputs.empty() && !writes_legacy_output(in.fragment)) {
        sink.report(rules::kFragmentOutput, Location{in.fragment.path, 1, 1},
                    "the fragment shader declares no output, so it writes no colour",
                    "declare 'out vec4 color;' and assign it in main()");
      } else if (r.fragment_outputs.size() > 1) {
        sink.report(rules::kFragmentOutputExtra, r.fragment_outputs[1].where,
                    "the fragment shader has " + std::to_string(r.fragment_outputs.size()) +
                        " outputs; the one at location 0 is taken as the colour",
                    "keep a single 'out vec4' for the colour");
      }
    }
  }

 private:
  // The vertex output that feeds a fragment input, as the linker matches them: an interface block
  // by its block name (not its instance name, GLSL 4.60 section 4.3.9), a variable with
  // layout(location = N) by location (section 4.4.1), any other by name.
  static const InterfaceVar* feeding_output(const InterfaceVar& fin,
                                            const std::vector<InterfaceVar>& outputs) {
    for (const auto& vo : outputs) {
      if (!fin.block.empty()) {
        if (vo.block == fin.block) return &vo;
      } else if (fin.location >= 0 && vo.location == fin.location && vo.block.empty()) {
        return &vo;
      }
    }
    if (!fin.block.empty()) return nullptr;
    for (const auto& vo : outputs)
      if (vo.block.empty() && vo.name == fin.name) return &vo;
    return nullptr;
  }

  static void check_bool(const InterfaceVar& v, const char* what, DiagnosticSink& sink) {
    if (!v.type.has_bool) return;
    const std::string kind = v.type.is_struct ? "a struct holding a bool" : "a bool";
    sink.report(rules::kVaryingBool, v.where,
                std::string(what) + " '" + v.name + "' is " + kind +
                    ": GLSL forbids bool, and structs containing bool, as vertex outputs and "
                    "fragment inputs (GLSL 4.60 sections 4.3.4 and 4.3.6); glslang accepts it and "
                    "Mesa's message ('must be qualified with flat') misleads",
                v.type.is_struct
                    ? "do not forward the light struct: declare the same 'uniform struct ... " +
                          std::string("name;' in the fragment shader instead; uniforms are visible "
                                      "to every stage")
                    : "pass it as a uniform, or as a 'flat' int");
  }
};

}  // namespace

std::unique_ptr<Rule> make_interface_rule() { return std::make_unique<InterfaceRule>(); }

}  // namespace fiatlux::lint
