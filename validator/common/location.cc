#include "common/location.h"

#include "common/expected.h"

namespace fiatlux {

std::string Location::str() const {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

Location location_of_offset(const std::string& file, const std::string& text, size_t offset) {
  Location loc{file, 1, 1};
  if (offset > text.size()) offset = text.size();
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++loc.line;
      loc.column = 1;
    } else {
      ++loc.column;
    }
  }
  return loc;
}

std::string Error::format() const {
  std::string s;
  if (where.known()) s += where.str() + ": ";
  s += "error: " + message;
  if (!hint.empty()) s += "\n  hint: " + hint;
  return s;
}

}  // namespace fiatlux
