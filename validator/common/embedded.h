// Shaders as web courses keep them, read in place: GLSL in JavaScript or TypeScript template
// literals, in HTML <script type="x-shader/x-vertex"> elements, or one file compiled twice with
// VERTEX / FRAGMENT defined. Each stage keeps the file's path, and every character outside it
// becomes a space (newlines kept), so every diagnostic points at the original file's line and
// column (GLSL allows white space before #version).
#pragma once

#include <string>

#include "common/expected.h"
#include "common/stages.h"

namespace fiatlux {

// `from`: "js" (JavaScript or TypeScript: template literals holding #version, gl_Position or
// gl_FragColor; the one writing gl_Position is the vertex stage) or "html" (script elements of
// type x-shader/x-vertex and x-shader/x-fragment). A file without exactly one of each, or a
// template that interpolates `${...}`, is an Input error at its place with what to do.
Expected<StagePair> extract_stages(const SourceFile& file, const std::string& from);
bool is_extract_kind(const std::string& from);  // "js", "html"

// One file whose stages are chosen by a macro (`#ifdef VERTEX` ... `#ifdef FRAGMENT`, or
// VERTEX_SHADER / FRAGMENT_SHADER, _VERTEX_ / _FRAGMENT_): the names it tests, when it tests one
// of each; empty strings otherwise.
struct StageMacros {
  std::string vertex, fragment;
  bool found() const { return !vertex.empty() && !fragment.empty(); }
};
StageMacros stage_macros(const SourceFile& file);
// The file twice, each stage with its macro defined as 1 (SourceFile::defines).
StagePair split_by_macros(const SourceFile& file, const StageMacros& macros);

// One file holding both stages, however it holds them: a script or page when `from` is "js" or
// "html", else marker lines (common/stages.h) or stage macros. Each stage's defines are its stage
// macro's, if any.
Expected<StagePair> stages_of_file(const SourceFile& file, const std::string& from);

}  // namespace fiatlux
