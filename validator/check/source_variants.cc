// The accepted variants the output cannot tell from the model, noted from the shaders' source.
#include <cctype>

#include "check/internal/check_steps.h"

namespace fiatlux::check {
namespace {

// The text without comments (a scan, not a regex: student sources are untrusted and std::regex
// recurses per character), for the accepted-variant notes below.
std::string without_comments(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      auto end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 1;
      out += ' ';
    } else if (!std::isspace(static_cast<unsigned char>(text[i]))) {
      out += text[i];
    }
  }
  return out;  // without whitespace either: "2.0*dot(n,l)*n-l"
}

// True when `text` (no whitespace) has `name(` at position i, not preceded by an identifier char.
bool call_at(const std::string& text, size_t i, const std::string& name) {
  if (text.compare(i, name.size() + 1, name + "(") != 0) return false;
  return i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
}

// r built by hand: 2*dot(..) or 2.0*max(dot(..)...
bool builds_reflection(const std::string& t) {
  for (size_t i = t.find("dot("); i != std::string::npos; i = t.find("dot(", i + 1)) {
    if (!call_at(t, i, "dot")) continue;
    size_t j = i;
    if (j >= 4 && t.compare(j - 4, 4, "max(") == 0) j -= 4;
    if (j == 0 || t[j - 1] != '*') continue;
    std::string before = t.substr(j >= 8 ? j - 8 : 0, j - 1 - (j >= 8 ? j - 8 : 0));
    for (const char* two : {"2.0f", "2.0", "2.", "2"}) {
      const std::string k = two;
      if (before.size() >= k.size() && before.compare(before.size() - k.size(), k.size(), k) == 0) {
        const size_t at = before.size() - k.size();
        if (at == 0 || !std::isalnum(static_cast<unsigned char>(before[at - 1]))) return true;
      }
    }
  }
  return false;
}

// The cone test on cosines: a comparison with cos(...) on either side.
bool compares_cosines(const std::string& t) {
  for (size_t i = t.find("cos("); i != std::string::npos; i = t.find("cos(", i + 1)) {
    if (!call_at(t, i, "cos")) continue;
    size_t b = i;
    if (b > 0 && t[b - 1] == '=') --b;
    if (b > 0 && (t[b - 1] == '<' || t[b - 1] == '>')) return true;
    int depth = 0;
    size_t k = i + 3;
    for (; k < t.size(); ++k) {
      if (t[k] == '(') ++depth;
      else if (t[k] == ')' && --depth == 0) break;
    }
    if (k + 1 < t.size() && (t[k + 1] == '<' || t[k + 1] == '>')) return true;
  }
  return false;
}

}  // namespace

// The accepted variants the output cannot tell from the model (they are the same function), noted
// from the source where the shader writes them: r built by hand, the cone test on cosines.
void note_source_variants(const SourceFile& vertex, const SourceFile& fragment,
                          std::vector<TermResult>& terms) {
  const std::string text = without_comments(vertex.text) + "\n" + without_comments(fragment.text);
  auto add = [&](const char* term, const std::string& note) {
    for (auto& t : terms)
      if (t.id == term && t.status == TermStatus::Pass) t.notes.push_back(note);
  };
  if (builds_reflection(text) && text.find("reflect(") == std::string::npos)
    add("specular",
        "matches the accepted variant 'reflect_by_hand' (r built as 2(n.l)n - l, "
        "the same as reflect(-l, n))");
  if (compares_cosines(text))
    add("spot",
        "matches the accepted variant 'cone_test_on_cosines' (dot(s, -l) compared "
        "with cos(cutoff), the same as comparing angles)");
}

}  // namespace fiatlux::check
