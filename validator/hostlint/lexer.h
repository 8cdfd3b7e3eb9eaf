// A C++ tokenizer for host sources: enough of translation phases 1-3 to find uniform names
// reliably. Line splices (backslash-newline) are removed everywhere but in raw strings, comments
// vanish, string literals are decoded, and every token keeps the line and column (from 1, bytes) of
// its first byte in the file. It never fails: an unterminated literal or comment ends at the end of
// its line (literal) or of the file (comment), as a compiler would report and recover.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fiatlux::hostlint {

enum class TokenKind { Identifier, Number, String, Char, Punct };

struct Token {
  TokenKind kind = TokenKind::Punct;
  // Identifiers, numbers, punctuators: the spelling, splices removed. Strings and characters: the
  // value between the quotes, escapes decoded (raw strings: as written).
  std::string text;
  std::string prefix;        // a literal's encoding prefix, R included: "", "L", "u8", "R", "u8R"
  std::string suffix;        // a literal's user-defined suffix: "s" in "abc"s
  int line = 0;              // of the first byte, from 1
  int column = 0;            // bytes, from 1
  int logical_line = 0;      // lines after splicing, from 0: a directive's tokens share one
  bool starts_line = false;  // the first token of its logical line (a '#' there is a directive)

  bool is_punct(std::string_view p) const { return kind == TokenKind::Punct && text == p; }
  bool is_ident(std::string_view s) const { return kind == TokenKind::Identifier && text == s; }
  bool is_raw() const { return !prefix.empty() && prefix.back() == 'R'; }
};

std::vector<Token> tokenize(std::string_view text);

}  // namespace fiatlux::hostlint
