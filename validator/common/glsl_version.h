// GLSL versions and the profile each is written for: what the spec accepts (spec/), what lint
// says (lint/rule_version.cc) and which context the check makes for a pair (check/check.cc).
//
// Desktop GLSL 1.40 and later is core unless its #version line says "compatibility"; legacy GLSL
// (1.10 to 1.30, or no #version at all: 1.10) has no profiles and runs in a compatibility
// context, whose fixed-function state feeds gl_Vertex, gl_ModelViewMatrix and the rest; GLSL ES
// (1.00, 3.00, 3.10, 3.20, the last three written "300 es") runs in an OpenGL ES context.
#pragma once

#include <string>

#include "common/location.h"
#include "common/source.h"

namespace fiatlux {

enum class GlslProfile { Core, Compatibility, ES };

const char* glsl_profile_name(GlslProfile p);  // "core", "compatibility", "es"
bool is_es_version(int number);                // 100, 300, 310, 320
bool is_desktop_version(int number);           // 110 ... 460
// The profile a #version line means: `word` is what follows the number ("core", "es",
// "compatibility" or empty).
GlslProfile profile_of(int number, const std::string& word);
// The line to write for a version in its profile: "#version 100", "#version 300 es",
// "#version 120", "#version 330 core", "#version 150 compatibility".
std::string version_line(int number, GlslProfile profile);

// The #version line of a shader: number, profile word and location (number 0 and line 1 when
// absent).
struct VersionLine {
  int number = 0;
  std::string profile;
  Location where;
  GlslProfile glsl_profile() const { return profile_of(number, profile); }
};
VersionLine find_version(const SourceFile& file);

// A stage cut out of a larger file (a script, a page, a combined file) keeps every line at its
// number, so its #version line may follow empty lines, which GLSL ES forbids. This moves a
// #version line that only white space precedes to the first line (its own line left empty) and
// records where it stood (SourceFile::version_at); other lines keep their numbers and columns.
void hoist_version(SourceFile& file);

// `file`'s defines as lines of "#define NAME VALUE" (empty without defines).
std::string define_lines(const SourceFile& file);
// The text a driver compiles: file.text with its defines inserted after the #version line (or at
// the top without one), followed by a #line directive, so the driver's messages keep the file's
// own line numbers.
std::string text_with_defines(const SourceFile& file);

}  // namespace fiatlux
