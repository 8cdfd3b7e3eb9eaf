// Report files are written atomically: a temporary file beside the target, flushed and closed,
// then renamed over it, so that a grader reading the file never sees half of it and a killed run
// leaves the old file or the new one, never a torn one.
#pragma once

#include <string>

#include "common/expected.h"

namespace fiatlux::report {

// Writes `text` to `path` ("-" writes to stdout instead). An Error of kind Usage names the path
// when the folder is missing or not writable.
Status write_file_atomic(const std::string& path, const std::string& text);

}  // namespace fiatlux::report
