#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>

#include "common/limits.h"

#ifndef FIATLUX_SOURCE_DIR
#error "FIATLUX_SOURCE_DIR must name the source tree (for specs/cse167.json)"
#endif

namespace fiatlux::fuzz {

const spec::Spec& default_spec() {
  static const spec::Spec spec = [] {
    auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
    if (!s) {
      std::fprintf(stderr, "fuzz: cannot load the default spec: %s\n", s.error().message.c_str());
      std::abort();
    }
    return *s;
  }();
  return spec;
}

bool acceptable_text(std::string_view text, std::size_t max_bytes, bool allow_empty) {
  if (text.size() > max_bytes) return false;
  if (text.empty()) return allow_empty;
  if (text.find('\0') != std::string_view::npos) return false;
  return first_invalid_utf8(std::string(text)) == std::string::npos;
}

void split_pair(std::string_view input, std::string& vertex, std::string& fragment) {
  const size_t sep = input.find('\0');
  if (sep == std::string_view::npos) {
    vertex = fragment = std::string(input);
    return;
  }
  vertex = std::string(input.substr(0, sep));
  fragment = std::string(input.substr(sep + 1));
}

std::string ByteReader::text(std::size_t max_len) {
  const std::size_t len = static_cast<std::size_t>(byte()) % (max_len + 1);
  std::string s;
  for (std::size_t i = 0; i < len && !empty(); ++i) s += static_cast<char>(byte());
  for (;;) {  // replace each byte that is not UTF-8, as validated input never holds one
    const size_t bad = first_invalid_utf8(s);
    if (bad == std::string::npos) break;
    s[bad] = '?';
  }
  return s;
}

}  // namespace fiatlux::fuzz
