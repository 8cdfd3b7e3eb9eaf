#include "common/source.h"

#include "common/strings.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fiatlux {

size_t first_invalid_utf8(const std::string& text) {
  unsigned cp = 0;
  for (size_t i = 0; i < text.size();) {
    const size_t len = utf8_sequence(text, i, cp);
    if (len == 0) return i;
    i += len;
  }
  return std::string::npos;
}

Expected<SourceFile> load_text_file(const std::string& path, const std::string& what,
                                    const SourceLimits& limits) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return make_error(ErrorKind::Input,
                      "cannot read " + what + " '" + path + "': " + std::strerror(errno),
                      Location{path}, "check the path; it is taken relative to the current folder");
  }
  if (S_ISDIR(st.st_mode)) {
    return make_error(ErrorKind::Input, what + " '" + path + "' is a directory, not a file",
                      Location{path}, "name the file inside it");
  }
  if (!S_ISREG(st.st_mode)) {
    return make_error(ErrorKind::Input, what + " '" + path + "' is not a regular file",
                      Location{path});
  }
  if (static_cast<unsigned long long>(st.st_size) > limits.max_bytes) {
    return make_error(ErrorKind::Input,
                      what + " is " + std::to_string(st.st_size) + " bytes, over the limit of " +
                          std::to_string(limits.max_bytes) + " bytes",
                      Location{path}, "is this the right file? shaders and specs are small text");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return make_error(ErrorKind::Input,
                      "cannot open " + what + " '" + path + "': " + std::strerror(errno),
                      Location{path});
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  SourceFile file{path, ss.str()};
  if (file.text.size() > limits.max_bytes) {  // grew since stat, or a special file
    return make_error(ErrorKind::Input,
                      what + " is over the limit of " + std::to_string(limits.max_bytes) + " bytes",
                      Location{path});
  }
  if (file.text.empty() && !limits.allow_empty) {
    return make_error(ErrorKind::Input, what + " '" + path + "' is empty", Location{path},
                      "write the " + what + " into it, or name the right file");
  }
  if (auto nul = file.text.find('\0'); nul != std::string::npos) {
    return make_error(ErrorKind::Input, what + " contains a NUL byte: it is not a text file",
                      location_of_offset(path, file.text, nul), "save it as plain UTF-8 text");
  }
  if (auto bad = first_invalid_utf8(file.text); bad != std::string::npos) {
    return make_error(ErrorKind::Input, what + " is not valid UTF-8",
                      location_of_offset(path, file.text, bad), "save it as plain UTF-8 text");
  }
  return file;
}

}  // namespace fiatlux
