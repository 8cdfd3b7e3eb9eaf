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

// The languages of host code, by a file's extension: .rs Rust; .js .mjs .cjs .jsx .ts .tsx .mts
// JavaScript / TypeScript; .py Python; anything else C++.
enum class HostLanguage { Cpp, Rust, JavaScript, Python };
HostLanguage language_of(std::string_view path);

// A Rust, JavaScript or Python file as the tokens of the C++ scanner (lexer_langs.cc): strings
// decoded (r#"..."#, c"...", b'...', '''...'''), an interpolated string (`a[${i}]`, f"a[{i}]") as
// the `+` of its parts, comments dropped; Python's blocks as braces and its line ends as `;`.
std::vector<Token> tokenize_script(HostLanguage lang, std::string_view text);
// Each language's lookups in the C names the scanner reads (lang_rewrite.cc): gl::Uniform3f and
// gl.uniform3f as glUniform3f, CString::new(x).unwrap().as_ptr() as x, glium's uniform!{ a: v },
// three.js's `uniforms: { a: { value } }` and moderngl's prog["a"] as lookups of "a".
std::vector<Token> rewrite_for_scanner(HostLanguage lang, std::vector<Token> tokens);

}  // namespace fiatlux::hostlint
