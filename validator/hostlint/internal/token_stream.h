// A file's preprocessed tokens with bracket matching and the small queries the scanner and the name
// evaluator share.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/location.h"
#include "hostlint/internal/lexer.h"

namespace fiatlux::hostlint {

using Range = std::pair<size_t, size_t>;  // [first, last) token indices

class TokenStream {
 public:
  TokenStream(std::string file, std::vector<Token> tokens);

  size_t size() const { return t_.size(); }
  // The token at i; past the end, an empty punctuator (so lookahead needs no bounds checks).
  const Token& at(size_t i) const { return i < t_.size() ? t_[i] : end_; }
  bool punct(size_t i, std::string_view p) const { return at(i).is_punct(p); }
  bool ident(size_t i) const { return at(i).kind == TokenKind::Identifier; }
  bool ident(size_t i, std::string_view s) const { return at(i).is_ident(s); }
  // For ( [ {: the index of the matching closer, and the reverse; size() when unmatched.
  size_t partner(size_t i) const { return i < match_.size() ? match_[i] : t_.size(); }
  bool is_open(size_t i) const { return punct(i, "(") || punct(i, "[") || punct(i, "{"); }
  Location where(size_t i) const;
  const std::string& file() const { return file_; }

  // The arguments of the call whose '(' is at `open`, split at top-level commas.
  std::vector<Range> args(size_t open) const;
  // Where an expression starting at b ends: the first top-level ; , ) ] } (or the end).
  size_t expr_end(size_t b) const;
  // The tokens of [b, e) as written, space-separated, shortened to about 40 characters.
  std::string text(size_t b, size_t e) const;

 private:
  std::string file_;
  std::vector<Token> t_;
  std::vector<size_t> match_;
  Token end_;
};

}  // namespace fiatlux::hostlint
