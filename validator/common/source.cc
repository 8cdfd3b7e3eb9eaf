#include "common/source.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fiatlux {

size_t first_invalid_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  size_t i = 0;
  while (i < n) {
    unsigned char c = s[i];
    size_t len;
    uint32_t cp;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
      cp = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      cp = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      cp = c & 0x07u;
    } else {
      return i;
    }
    if (i + len > n) return i;
    for (size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (s[i + k] & 0x3Fu);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8.
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
        (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
      return i;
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
    return make_error(ErrorKind::Input, what + " is over the limit of " +
                                            std::to_string(limits.max_bytes) + " bytes",
                      Location{path});
  }
  if (file.text.empty() && !limits.allow_empty) {
    return make_error(ErrorKind::Input, what + " '" + path + "' is empty", Location{path},
                      "write the " + what + " into it, or name the right file");
  }
  if (auto nul = file.text.find('\0'); nul != std::string::npos) {
    return make_error(ErrorKind::Input, what + " contains a NUL byte: it is not a text file",
                      location_of_offset(path, file.text, nul),
                      "save it as plain UTF-8 text");
  }
  if (auto bad = first_invalid_utf8(file.text); bad != std::string::npos) {
    return make_error(ErrorKind::Input, what + " is not valid UTF-8",
                      location_of_offset(path, file.text, bad), "save it as plain UTF-8 text");
  }
  return file;
}

}  // namespace fiatlux
