// Loading user files (shaders, specs, host code) safely: every failure is a clear Error naming the
// file, never a crash. Student files are untrusted.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/expected.h"
#include "common/limits.h"
#include "common/location.h"

namespace fiatlux {

// A macro the host defines before compiling, as `glslangValidator -D` or a host that substitutes
// NUM_POINT_LIGHTS does: `fiatlux --define NAME=VALUE`, or the spec's "defines".
struct Define {
  std::string name, value;
};

struct SourceFile {
  std::string path;  // as the user named it; used in every diagnostic
  std::string text;
  std::vector<Define> defines = {};  // compiled as if defined after the #version line
  // Where the #version line stands in the user's file when it was moved to the first line (GLSL
  // ES wants it before any newline; common/glsl_version.h hoist_version): find_version says this.
  Location version_at = {};
};

struct SourceLimits {
  size_t max_bytes = limits::kMaxShaderBytes;  // 1 MiB (common/limits.h)
  bool allow_empty = false;
};

// Reads a text file: rejects a missing file, a directory, an empty file (unless allowed), one over
// the size limit, one holding NUL bytes or bytes that are not UTF-8. `what` names the file's role in
// messages ("vertex shader", "spec").
Expected<SourceFile> load_text_file(const std::string& path, const std::string& what,
                                    const SourceLimits& limits = {});

// Offset of the first byte that is not valid UTF-8, or npos.
size_t first_invalid_utf8(const std::string& text);

}  // namespace fiatlux
