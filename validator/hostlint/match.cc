#include "hostlint/internal/match.h"

#include <cctype>
#include <cstdlib>

namespace fiatlux::hostlint {
namespace {
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
}  // namespace

bool index_glob(const std::string& p, const std::string& s) {
  size_t i = 0, j = 0;
  while (i < p.size() && j <= s.size()) {
    if (p[i] == kWild) {
      if (j >= s.size() || !digit(s[j])) return false;
      while (j < s.size() && digit(s[j])) ++j;
      ++i;
    } else if (j < s.size() && p[i] == s[j]) {
      ++i;
      ++j;
    } else {
      return false;
    }
  }
  return i == p.size() && j == s.size();
}

bool loose_glob(const std::string& p, const std::string& s) {
  // Backtracking on the last wildcard: linear enough for names of a few dozen characters.
  size_t i = 0, j = 0, star = std::string::npos, mark = 0;
  while (j < s.size()) {
    if (i < p.size() && p[i] == kWild) {
      star = i++;
      mark = ++j;  // at least one character
    } else if (i < p.size() && p[i] == s[j]) {
      ++i;
      ++j;
    } else if (star != std::string::npos) {
      i = star + 1;
      j = ++mark;
    } else {
      return false;
    }
  }
  return i == p.size();
}

std::vector<UniformMatch> match_uniforms(const frontend::Reflection& r, const std::string& p) {
  std::vector<UniformMatch> out;
  for (const auto& u : r.uniforms) {
    if (index_glob(p, u.name)) {
      out.push_back({&u, -1});
      continue;
    }
    // An array of a basic type: "weights[3]" (or "weights[*]") is one of its elements.
    if (u.type.array_size == 0 || u.type.is_struct || p.size() < u.name.size() + 3) continue;
    if (p.compare(0, u.name.size(), u.name) != 0 || p[u.name.size()] != '[' || p.back() != ']')
      continue;
    const std::string index = p.substr(u.name.size() + 1, p.size() - u.name.size() - 2);
    int element = 0;
    if (index != std::string(1, kWild)) {
      if (index.empty() || index.size() > 6) continue;
      bool digits = true;
      for (char c : index) digits = digits && digit(c);
      if (!digits) continue;
      element = std::atoi(index.c_str());
      if (u.type.array_size > 0 && element >= u.type.array_size) continue;
    }
    out.push_back({&u, element});
  }
  return out;
}

std::string any_index(const std::string& p) {
  std::string out;
  for (size_t i = 0; i < p.size(); ++i) {
    out += p[i];
    if (p[i] != '[') continue;
    size_t j = i + 1;
    while (j < p.size() && digit(p[j])) ++j;
    if (j > i + 1 && j < p.size() && p[j] == ']') {
      out += kWild;
      i = j - 1;
    }
  }
  return out;
}

}  // namespace fiatlux::hostlint
