// Reading a student's files without reading anything else: every path component below the
// submission folder is opened with no link following (O_NOFOLLOW, fstatat with
// AT_SYMLINK_NOFOLLOW), and what is not a plain file of the submission's own is refused with a
// reason the student can act on: a symbolic link, a FIFO, a device, a socket, a hard link to a
// file outside the folder. docs/GRADING.md lists what a submission may contain.
#pragma once

#include <optional>
#include <string>

#include "common/expected.h"
#include "common/source.h"

namespace fiatlux::grade {

struct OpenedFile {
  int fd = -1;          // open read-only, close-on-exec; -1 when missing or refused
  std::string refused;  // why the file is not accepted, for the student ("" when it is)
  int error = 0;        // errno when it could not be opened (missing, a folder, unreadable)
};

// Opens `rel` (a relative name: "shader.frag", "src/shader.frag") under the folder `root`.
// `root` itself must not be a symbolic link. The caller closes fd.
OpenedFile open_submission_file(const std::string& root, const std::string& rel);

// The file loaded as common/source.h's load_text_file loads it (size limit, empty, NUL, UTF-8),
// named `rel` in every message; a refused file is an Error with the reason.
Expected<SourceFile> load_submission_file(const std::string& root, const std::string& rel,
                                          const std::string& what);

// What the fingerprint reads: the file's bytes (at most `max_bytes`) and its size, or the reason
// it was refused, or that it is missing. Nothing outside the submission is read.
struct FileIdentity {
  std::string state;  // "missing", "refused: ...", or "file"
  std::string bytes;  // the head of the file when state is "file"
  long long size = 0;
};
FileIdentity identify_submission_file(const std::string& root, const std::string& rel,
                                      size_t max_bytes);

}  // namespace fiatlux::grade
