// Shaders as some courses keep them: both stages in one file, each after a marker line
// (`#shader vertex` / `#shader fragment`, or `#type vertex` / `#type fragment`|`pixel`).
#pragma once

#include <string>

#include "common/expected.h"
#include "common/source.h"

namespace fiatlux {

struct StagePair {
  SourceFile vertex, fragment;
};

// Whether `file` holds a stage marker line at all.
bool has_stage_markers(const SourceFile& file);

// Splits a combined file into its two stages. Each stage keeps the combined file's path and every
// line at its own number: the other stage's lines, and the marker lines, become empty lines
// (GLSL allows white space before `#version`), so every diagnostic points at the original file's
// line and column. Lines before the first marker belong to both stages. An unknown stage
// (`#shader geometry`), a stage given twice, a missing stage, or a file without markers is an
// Input error at the marker (or the file) with what to do.
Expected<StagePair> split_stages(const SourceFile& file);

}  // namespace fiatlux
