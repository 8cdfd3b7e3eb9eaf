// The front end: compiles a vertex + fragment pair with glslang (desktop GLSL, no SPIR-V, no GL)
// and reflects what the pair declares. Diagnostics from the compiler are remapped to the user's
// files with a column.
#pragma once

#include <string>
#include <vector>

#include "common/glsl_version.h"
#include "common/diagnostics.h"
#include "common/source.h"

namespace fiatlux::frontend {

enum class Stage { Vertex, Fragment };
const char* stage_name(Stage s);  // "vertex", "fragment"

// A GLSL type as declared, enough for the spec check and the interface rules.
struct TypeInfo {
  std::string name;  // "vec3", "bool", "mat4", "DirLight" (a struct's type name)
  bool is_struct = false;
  bool is_integer = false;  // int, uint, ivecN, uvecN (and structs holding them)
  bool has_bool = false;    // bool, bvecN (and structs holding them)
  bool is_double = false;
  int array_size = 0;       // 0: not an array; -1: unsized
  std::string str() const;  // "vec3", "float[4]", "DirLight"
};

// One declared uniform leaf, flattened GL-style: "model", "dirLight.on", "pointLights[2].pos",
// "weights" (an array of a basic type keeps its array size in type.array_size).
struct DeclaredUniform {
  std::string name;
  TypeInfo type;
  std::vector<Stage> stages;  // the stages that declare it
  Location where;             // its declaration (the member's, for struct members)
  Location instance_where;    // the declaration of the uniform it belongs to ("} pointLight;")
  bool live = false;          // glslang's reflection lists it as used by the linked program
  bool initialized = false;   // declared with an initialiser (`uniform float s = 32.0;`)
  bool is_sampler = false;    // an opaque sampler type: it reads texture unit 0, not zero
};

// A stage input or output (attributes, varyings, fragment outputs), not flattened.
struct InterfaceVar {
  std::string name;
  TypeInfo type;
  bool flat = false;
  int location = -1;  // layout(location = N), -1 when none
  std::string block;  // an interface block's name ("VS_OUT" of `out VS_OUT {...} vs_out;`), or ""
  Location where;
};

struct Reflection {
  int version = 0;      // #version (110 when missing)
  std::string profile;  // "core", "compatibility" or "" (none given)
  bool version_given = false;
  Location version_where;                  // the #version line of the vertex shader
  std::vector<DeclaredUniform> uniforms;   // every declared leaf, used or not
  std::vector<std::string> live_uniforms;  // glslang's reflection names, as it spells them
  // The uniform blocks' names ("Camera"): their members are uniforms "Camera.view".
  std::vector<std::string> uniform_blocks;
  std::vector<InterfaceVar> attributes;    // vertex inputs
  std::vector<InterfaceVar> vertex_outputs;
  std::vector<InterfaceVar> fragment_inputs;
  std::vector<InterfaceVar> fragment_outputs;

  const DeclaredUniform* uniform(const std::string& name) const;
  const InterfaceVar* attribute(const std::string& name) const;
};

struct CompileResult {
  bool vertex_ok = false;
  bool fragment_ok = false;
  bool linked = false;
  Reflection reflection;  // filled from whatever compiled
  bool ok() const { return vertex_ok && fragment_ok && linked; }
};

// Compiles and links the pair. Compiler messages go to `sink` as rule "compile-error" /
// "compile-warning" / "link-error", at the user's file, line and column.
CompileResult compile(const SourceFile& vertex, const SourceFile& fragment, DiagnosticSink& sink);

// The #version line of a shader (common/glsl_version.h).
using fiatlux::find_version;
using fiatlux::VersionLine;

}  // namespace fiatlux::frontend
