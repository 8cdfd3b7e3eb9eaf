#include "grade/internal/names.h"

#include <cstdio>

#include "common/source.h"
#include "common/strings.h"

namespace fiatlux::grade {

std::string json_name(const std::string& name, bool* escaped) {
  if (first_invalid_utf8(name) == std::string::npos) {
    if (escaped) *escaped = false;
    return name;
  }
  if (escaped) *escaped = true;
  std::string out;
  std::string rest = name;
  while (!rest.empty()) {
    const size_t bad = first_invalid_utf8(rest);
    const std::string good = rest.substr(0, bad);
    for (char c : good) out += c == '\\' ? std::string("\\\\") : std::string(1, c);
    if (bad == std::string::npos) break;
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(rest[bad]));
    out += buf;
    rest = rest.substr(bad + 1);
  }
  return out;
}

std::string unescape_name(const std::string& s) {
  std::string out;
  auto hex = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '\\') {
      out += '\\';
      ++i;
    } else if (s[i] == '\\' && i + 3 < s.size() && s[i + 1] == 'x' && hex(s[i + 2]) >= 0 &&
               hex(s[i + 3]) >= 0) {
      out += static_cast<char>(hex(s[i + 2]) * 16 + hex(s[i + 3]));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string shown_name(const std::string& name) { return visible_text(name, false); }

}  // namespace fiatlux::grade
