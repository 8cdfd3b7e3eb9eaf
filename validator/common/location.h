#pragma once

#include <string>

namespace fiatlux {

// A position in a user's file. line and column count from 1; 0 means unknown.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return !file.empty(); }
  // "file:line:col", "file:line" or "file" depending on what is known.
  std::string str() const;
};

// Line and column (both from 1) of a byte offset into text. Columns count bytes, as compilers do.
Location location_of_offset(const std::string& file, const std::string& text, size_t offset);

}  // namespace fiatlux
