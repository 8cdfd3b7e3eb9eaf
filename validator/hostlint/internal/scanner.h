// The scan of one host file: every uniform and attribute lookup (glGetUniformLocation,
// glGetAttribLocation, glBindAttribLocation, the wrapper functions, each language's forms), every
// call that sets a uniform with a type (glUniform*, glProgramUniform*, typed wrappers) linked to
// the lookup that named its location, the scopes that run every frame, the programs built from
// shader files and the program each lookup names, and the wrappers the file defines.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/location.h"
#include "common/source.h"
#include "hostlint/internal/gl_types.h"
#include "hostlint/internal/names.h"

namespace fiatlux::hostlint {

enum class LookupKind { Uniform, Attribute };

struct Lookup {
  LookupKind kind = LookupKind::Uniform;
  std::string via;         // the call: "glGetUniformLocation", "setVec3"
  bool gl_lookup = false;  // glGetUniformLocation or glGetAttribLocation itself
  HostName name;
  Location where;  // the name argument (the call, when it has none)
  int frame = -1;  // index into HostScan::frames when it runs every frame, else -1
  // The expression that holds its program, as written ("lit", "m_particles", "shader.ID"): the
  // program argument of glGetUniformLocation, a wrapper's receiver (`lit.setVec3`) or program
  // argument, else what glUseProgram (or `x.use()`) made current before it in the function; "" when
  // none. `program_param`: that expression is a parameter of the function, which no other
  // function's program build can tell.
  std::string program;
  bool program_param = false;
  std::string function;  // the enclosing function ("Renderer::draw"), "" at file level
  int param = -1;        // Passthrough: the index of the parameter it passes on
};

// A shader program built from named shader files: `Shader lit("phong.vert", "phong.frag")`,
// `prog = LoadShaders("a.vs", "a.fs")`, `m_sky = new Shader(...)`, a member initializer, or a
// function that names shader files and assigns glCreateProgram() to a variable.
struct ProgramBuild {
  std::string key;                   // the variable or member that holds it ("lit", "m_sky")
  std::string function;              // where it is built, "" at file level
  std::vector<std::string> shaders;  // the paths as written
  Location where;                    // the first path
};

// A function that passes one of its parameters on as a uniform's name, to glGetUniformLocation
// or to another wrapper: its callers' arguments are the names.
struct WrapperDef {
  std::string name;        // unqualified: "setVec3"
  int name_param = 0;      // the parameter that is the name
  int program_param = -1;  // a parameter passed on as the program, -1 when none
  int value_param = -1;    // the parameter after the name (the value), -1 when none
  std::string value_type;  // that parameter's type, simplified ("vec3", "float"): for overloads
  int arity = 0;           // its parameters: overloads differ in them
  std::optional<GlSetter> setter;  // what the glUniform* call in its body sets
  Location where;                  // the function's name
};

// A function or loop that runs every frame.
struct FrameScope {
  std::string what;  // "'Scene::draw' runs every frame (by its name)"
  Location where;
};

// A call that sets a uniform with a given size and type.
struct UniformSet {
  std::string via;  // "glUniform3fv", "setFloat"
  GlSetter setter;
  int lookup = -1;           // the Lookup that named its location, -1 when not known
  std::optional<int> count;  // the count argument, when it is a literal
  Location where;            // the call
};

struct HostScan {
  std::vector<Lookup> lookups;
  std::vector<UniformSet> sets;
  std::vector<FrameScope> frames;
  std::vector<ProgramBuild> programs;
  std::vector<WrapperDef> wrappers;   // the wrappers this file defines
  std::vector<std::string> literals;  // every string literal's text, for names read from tables
  // Where the file's macro expansion ran past the budget (preprocess.h), and the macro's name:
  // from there on no macro was expanded, so lookups built from one are not seen.
  std::optional<Location> over_budget;
  std::string over_budget_macro;
};

struct ScanOptions {
  // Wrapper functions taking a uniform's name as their first string argument.
  std::vector<std::string> uniform_setters;
  // Wrappers found in the project's code (find_wrappers), by their bodies.
  std::vector<WrapperDef> wrappers;
};

HostScan scan_host(const SourceFile& file, const ScanOptions& options);

// Every file scanned with the wrappers the files define: each scan finds the functions that pass
// a parameter on to glGetUniformLocation or to a wrapper already known, and the files are scanned
// again until no new one turns up (at most a few rounds: one per level of wrapping).
std::vector<HostScan> scan_project(const std::vector<SourceFile>& files, ScanOptions options);

// "const glm::vec3&" → "vec3", "GLfloat" → "float", "unsigned int" → "int": a type as the
// overloads of a wrapper are told apart.
std::string simple_type(const std::vector<std::string>& words);

// True when a function of this name runs every frame by convention: one of its words (camelCase or
// snake_case) is draw, render, display, paint, update, frame, redraw or repaint.
bool per_frame_name(const std::string& function);

}  // namespace fiatlux::hostlint
