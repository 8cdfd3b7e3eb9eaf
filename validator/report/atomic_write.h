// Every file fiatlux writes (a check's reports, a grade run's results and summaries, a spec draft)
// is written atomically here: a temporary file beside the target, flushed and closed, renamed over
// it and the folder synced, so that a grader reading the file never sees half of it and a killed
// run leaves the old file or the new one, never a torn one.
#pragma once

#include <string>

#include "common/expected.h"

namespace fiatlux::report {

// The temporary's name starts with this, in the target's folder: `fiatlux grade` removes what a
// killed writer left (grade/internal/files.h, remove_stale_temporaries).
inline constexpr const char kTemporaryPrefix[] = ".fiatlux-tmp.";

// Writes `text` to `path` ("-" writes to stdout instead). The Error names the path when the folder
// is missing or not writable; it is of kind `failure` (a user's --out is a usage error, a grade
// run's own folder an internal one).
Status write_file_atomic(const std::string& path, const std::string& text,
                         ErrorKind failure = ErrorKind::Usage);

}  // namespace fiatlux::report
