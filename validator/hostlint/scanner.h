// The scan of one C++ file: every uniform and attribute lookup (glGetUniformLocation,
// glGetAttribLocation, glBindAttribLocation and the spec's wrapper functions), every call that sets
// a uniform with a type (glUniform*, glProgramUniform*, setVec3-style wrappers) linked to the
// lookup that named its location, and the scopes that run every frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/location.h"
#include "common/source.h"
#include "hostlint/gl_types.h"
#include "hostlint/names.h"

namespace fiatlux::hostlint {

enum class LookupKind { Uniform, Attribute };

struct Lookup {
  LookupKind kind = LookupKind::Uniform;
  std::string via;         // the call: "glGetUniformLocation", "setVec3"
  bool gl_lookup = false;  // glGetUniformLocation or glGetAttribLocation itself
  HostName name;
  Location where;  // the name argument (the call, when it has none)
  int frame = -1;  // index into HostScan::frames when it runs every frame, else -1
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
  // Where the file's macro expansion ran past the budget (preprocess.h), and the macro's name:
  // from there on no macro was expanded, so lookups built from one are not seen.
  std::optional<Location> over_budget;
  std::string over_budget_macro;
};

struct ScanOptions {
  // Wrapper functions taking a uniform's name as their first string argument.
  std::vector<std::string> uniform_setters;
};

HostScan scan_host(const SourceFile& file, const ScanOptions& options);

// True when a function of this name runs every frame by convention: one of its words (camelCase or
// snake_case) is draw, render, display, paint, update, frame, redraw or repaint.
bool per_frame_name(const std::string& function);

}  // namespace fiatlux::hostlint
