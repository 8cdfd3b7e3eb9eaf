// Loading user files (shaders, specs, host code) safely: every failure is a clear Error naming the
// file, never a crash. Student files are untrusted.
#pragma once

#include <cstddef>
#include <string>

#include "common/expected.h"
#include "common/limits.h"

namespace fiatlux {

struct SourceFile {
  std::string path;  // as the user named it; used in every diagnostic
  std::string text;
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
