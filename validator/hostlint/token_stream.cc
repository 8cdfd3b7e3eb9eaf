#include "hostlint/internal/token_stream.h"

namespace fiatlux::hostlint {

TokenStream::TokenStream(std::string file, std::vector<Token> tokens)
    : file_(std::move(file)), t_(std::move(tokens)), match_(t_.size(), t_.size()) {
  // A closer matches the nearest opener of its kind; openers it skips stay unmatched (broken code
  // must not make the scanner run off: it then just sees less structure).
  std::vector<size_t> open;
  for (size_t i = 0; i < t_.size(); ++i) {
    if (is_open(i)) {
      open.push_back(i);
      continue;
    }
    const char* opener = punct(i, ")") ? "(" : punct(i, "]") ? "[" : punct(i, "}") ? "{" : nullptr;
    if (!opener) continue;
    for (size_t k = open.size(); k-- > 0;) {
      if (!punct(open[k], opener)) continue;
      match_[open[k]] = i;
      match_[i] = open[k];
      open.resize(k);
      break;
    }
  }
}

Location TokenStream::where(size_t i) const {
  const Token& t = at(i);
  if (i >= t_.size() && !t_.empty()) return Location{file_, t_.back().line, t_.back().column};
  return Location{file_, t.line, t.column};
}

std::vector<Range> TokenStream::args(size_t open) const {
  std::vector<Range> out;
  const size_t close = partner(open);
  if (close >= t_.size()) return out;
  size_t start = open + 1;
  for (size_t k = start; k < close; ++k) {
    if (is_open(k) && partner(k) < close) {
      k = partner(k);
    } else if (punct(k, ",")) {
      out.emplace_back(start, k);
      start = k + 1;
    }
  }
  if (start < close || !out.empty()) out.emplace_back(start, close);
  return out;
}

size_t TokenStream::expr_end(size_t b) const {
  size_t k = b;
  while (k < t_.size()) {
    if (is_open(k)) {
      if (partner(k) >= t_.size()) return t_.size();
      k = partner(k) + 1;
      continue;
    }
    if (punct(k, ";") || punct(k, ",") || punct(k, ")") || punct(k, "]") || punct(k, "}")) return k;
    ++k;
  }
  return k;
}

std::string TokenStream::text(size_t b, size_t e) const {
  std::string s;
  for (size_t k = b; k < e && k < t_.size(); ++k) {
    const Token& t = t_[k];
    if (!s.empty() && t.kind != TokenKind::Punct && (t_[k - 1].kind != TokenKind::Punct)) s += ' ';
    if (t.kind == TokenKind::String) {
      s += t.prefix + "\"" + t.text + "\"" + t.suffix;
    } else {
      s += t.text;
    }
    if (s.size() > 40) return s.substr(0, 37) + "...";
  }
  return s;
}

}  // namespace fiatlux::hostlint
