// Rust, JavaScript / TypeScript and Python host files as the scanner's tokens. Each language's
// literals and comments are read its own way; interpolated strings (`${i}`, f"{i}") become a
// `+` of their parts; Python's indentation becomes braces and its line ends semicolons; then
// lang_rewrite.cc gives each language's lookups the C names the scanner knows.
#include <algorithm>
#include <array>
#include <cctype>

#include "hostlint/internal/lexer.h"

namespace fiatlux::hostlint {
namespace {

bool ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$' ||
         static_cast<unsigned char>(c) >= 0x80;
}
bool ident_char(char c) { return ident_start(c) || std::isdigit(static_cast<unsigned char>(c)); }

constexpr std::array<std::string_view, 24> kPuncts = {
    "===", "!==", "**=", "...", "::", "->", "=>", "==", "!=", "<=", ">=", "&&",
    "||",  "+=",  "-=",  "*=",  "/=", "**", "?.", "??", "<<", ">>", "++", "--"};

class ScriptLexer {
 public:
  ScriptLexer(HostLanguage lang, std::string_view s) : lang_(lang), s_(s) {}

  std::vector<Token> run() {
    while (pos_ < s_.size()) {
      if (newline()) continue;
      const char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f') {
        ++pos_;
        ++col_;
      } else if (!comment()) {
        token();
      }
    }
    if (lang_ == HostLanguage::Python) {
      end_line();
      while (indents_.size() > 1) {
        indents_.pop_back();
        push(TokenKind::Punct, "}");
      }
    }
    return std::move(out_);
  }

 private:
  char at(size_t p) const { return p < s_.size() ? s_[p] : '\0'; }
  void advance(size_t n) {
    for (size_t k = 0; k < n && pos_ < s_.size(); ++k) {
      if (s_[pos_++] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
    }
  }
  Token& push(TokenKind kind, std::string text) {
    Token t;
    t.kind = kind;
    t.text = std::move(text);
    t.line = tok_line_ ? tok_line_ : line_;
    t.column = tok_col_ ? tok_col_ : col_;
    t.logical_line = line_;
    out_.push_back(std::move(t));
    return out_.back();
  }
  void mark() {
    tok_line_ = line_;
    tok_col_ = col_;
  }

  // Python: a line end outside brackets ends a statement; the next line's indentation opens or
  // closes blocks. Elsewhere a newline is space.
  bool newline() {
    if (s_[pos_] != '\n') return false;
    advance(1);
    if (lang_ != HostLanguage::Python || depth_ > 0) return true;
    end_line();
    size_t p = pos_, width = 0;
    while (at(p) == ' ' || at(p) == '\t') width += at(p++) == '\t' ? 8 : 1;
    if (at(p) == '\n' || at(p) == '#' || at(p) == '\r' || p >= s_.size()) return true;
    mark();
    tok_col_ = static_cast<int>(width) + 1;
    if (width > indents_.back()) {
      if (!out_.empty() && out_.back().is_punct(";")) out_.pop_back();
      if (!out_.empty() && out_.back().is_punct(":")) out_.pop_back();
      indents_.push_back(width);
      push(TokenKind::Punct, "{");
    }
    while (width < indents_.back() && indents_.size() > 1) {
      indents_.pop_back();
      push(TokenKind::Punct, "}");
    }
    tok_line_ = tok_col_ = 0;
    return true;
  }
  void end_line() {
    if (!out_.empty() && !out_.back().is_punct(";") && !out_.back().is_punct("{") &&
        !out_.back().is_punct("}"))
      push(TokenKind::Punct, ";");
  }

  bool comment() {
    if (lang_ == HostLanguage::Python) {
      if (s_[pos_] != '#') return false;
      while (pos_ < s_.size() && s_[pos_] != '\n') advance(1);
      return true;
    }
    if (s_[pos_] != '/' || (at(pos_ + 1) != '/' && at(pos_ + 1) != '*')) return false;
    if (at(pos_ + 1) == '/') {
      while (pos_ < s_.size() && s_[pos_] != '\n') advance(1);
      return true;
    }
    advance(2);
    int nest = 1;  // Rust block comments nest
    while (pos_ < s_.size() && nest > 0) {
      if (s_[pos_] == '*' && at(pos_ + 1) == '/') {
        --nest;
        advance(2);
      } else if (lang_ == HostLanguage::Rust && s_[pos_] == '/' && at(pos_ + 1) == '*') {
        ++nest;
        advance(2);
      } else {
        advance(1);
      }
    }
    return true;
  }

  void token() {
    mark();
    const char c = s_[pos_];
    if (ident_start(c)) {
      size_t e = pos_;
      while (e < s_.size() && ident_char(s_[e])) ++e;
      const std::string id(s_.substr(pos_, e - pos_));
      if (string_prefix(id, e)) {
        tok_line_ = tok_col_ = 0;
        return;
      }
      advance(e - pos_);
      push(TokenKind::Identifier, id);
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      number();
    } else if (c == '"' || c == '\'' || (c == '`' && lang_ == HostLanguage::JavaScript)) {
      if (c == '\'' && lang_ == HostLanguage::Rust && !rust_char()) {
        advance(1);  // a lifetime: 'a
      } else {
        quoted("");
      }
    } else {
      punct();
    }
    tok_line_ = tok_col_ = 0;
  }

  // r"..", b"..", c"..", br#".."#, f"..", rb'..': a literal with a prefix, read when there is one.
  bool string_prefix(const std::string& id, size_t e) {
    const char q = at(e);
    std::string lower = id;
    for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (lang_ == HostLanguage::Rust) {
      static const std::array<std::string_view, 5> prefixes = {"r", "b", "c", "br", "cr"};
      const bool raw = lower.find('r') != std::string::npos;
      if (std::find(prefixes.begin(), prefixes.end(), id) == prefixes.end()) return false;
      if (!(q == '"' || (raw && q == '#'))) return false;
      advance(e - pos_);
      quoted(raw ? "r" : "");
      return true;
    }
    if (lang_ != HostLanguage::Python || (q != '"' && q != '\'') || lower.size() > 2) return false;
    for (char ch : lower)
      if (std::string_view("rbuf").find(ch) == std::string_view::npos) return false;
    advance(e - pos_);
    quoted(lower);
    return true;
  }

  bool rust_char() const {
    return at(pos_ + 1) == '\\' || (at(pos_ + 2) == '\'' && at(pos_ + 1) != '\'');
  }

  void number() {
    size_t e = pos_;
    while (e < s_.size() &&
           (ident_char(s_[e]) || s_[e] == '.' ||
            ((s_[e] == '+' || s_[e] == '-') && (s_[e - 1] == 'e' || s_[e - 1] == 'E'))))
      ++e;
    if (e > pos_ + 1 && s_[e - 1] == '.') --e;  // 0..4 and 1.method()
    push(TokenKind::Number, std::string(s_.substr(pos_, e - pos_)));
    advance(e - pos_);
  }

  void punct() {
    for (auto p : kPuncts) {
      if (s_.substr(pos_, p.size()) != p) continue;
      push(TokenKind::Punct, std::string(p));
      advance(p.size());
      return;
    }
    const char c = s_[pos_];
    if (c == '(' || c == '[' || c == '{') ++depth_;
    if ((c == ')' || c == ']' || c == '}') && depth_ > 0) --depth_;
    push(TokenKind::Punct, std::string(1, c));
    advance(1);
  }

  void quoted(const std::string& prefix);
  // One part of an interpolated string: `${expr}` or f"{expr}", as an operand of `+`.
  void interpolation(std::string& text, size_t close_at);
  void flush_part(std::string& text, bool& parts);

  HostLanguage lang_;
  std::string_view s_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  int tok_line_ = 0, tok_col_ = 0;
  int depth_ = 0;
  std::vector<size_t> indents_{0};
  std::vector<Token> out_;
};

void ScriptLexer::flush_part(std::string& text, bool& parts) {
  if (parts) push(TokenKind::Punct, "+");
  push(TokenKind::String, text);
  text.clear();
  parts = true;
}

void ScriptLexer::interpolation(std::string& text, size_t close_at) {
  std::string expr(s_.substr(pos_, close_at - pos_));
  const size_t spec = expr.find_first_of(":!");
  if (lang_ == HostLanguage::Python && spec != std::string::npos) expr.resize(spec);
  while (!expr.empty() && std::isspace(static_cast<unsigned char>(expr.back()))) expr.pop_back();
  while (!expr.empty() && std::isspace(static_cast<unsigned char>(expr.front()))) expr.erase(0, 1);
  bool simple = !expr.empty() && ident_start(expr[0]);
  for (char ch : expr) simple = simple && (ident_char(ch) || ch == '.');
  push(TokenKind::Punct, "+");
  push(TokenKind::Identifier, simple ? expr : "__expression");
  push(TokenKind::Punct, "+");
  push(TokenKind::String, text);  // the part after it starts empty
  text.clear();
  advance(close_at + 1 - pos_);
}

void ScriptLexer::quoted(const std::string& prefix) {
  const bool raw = prefix.find('r') != std::string::npos;
  const bool interpolated = prefix.find('f') != std::string::npos || at(pos_) == '`';
  size_t hashes = 0;
  while (raw && lang_ == HostLanguage::Rust && at(pos_) == '#') {
    ++hashes;
    advance(1);
  }
  const char q = at(pos_);
  const bool triple = lang_ == HostLanguage::Python && at(pos_ + 1) == q && at(pos_ + 2) == q;
  advance(triple ? 3 : 1);
  const std::string close = std::string(triple ? 3 : 1, q) + std::string(hashes, '#');
  std::string text;
  bool parts = false;
  if (interpolated) push(TokenKind::Punct, "(");
  while (pos_ < s_.size() && s_.substr(pos_, close.size()) != close) {
    const char c = s_[pos_];
    if (c == '\n' && !triple && q != '`' && !raw) break;  // unterminated: ends with its line
    if (c == '\\' && !raw && pos_ + 1 < s_.size()) {
      const char e = s_[pos_ + 1];
      text += e == 'n' ? '\n' : e == 't' ? '\t' : e == '0' ? '\0' : e;
      advance(2);
      continue;
    }
    const bool open = interpolated && ((q == '`' && c == '$' && at(pos_ + 1) == '{') ||
                                       (q != '`' && c == '{' && at(pos_ + 1) != '{'));
    if (open) {
      const size_t from = pos_ + (q == '`' ? 2 : 1);
      const size_t end = s_.find('}', from);
      if (end == std::string_view::npos) break;
      if (!parts) {
        flush_part(text, parts);
      } else {
        out_.back().text = text;  // the part between two interpolations
        text.clear();
      }
      advance(from - pos_);
      interpolation(text, end);
      continue;
    }
    if (interpolated && q != '`' && (c == '{' || c == '}') && at(pos_ + 1) == c) advance(1);
    text += c;
    advance(1);
  }
  advance(close.size());
  if (!interpolated || !parts) {
    push(TokenKind::String, text).prefix = prefix;
  } else if (!text.empty()) {
    out_.back().text = text;  // the string after the last part
  }
  if (interpolated) push(TokenKind::Punct, ")");
}

}  // namespace

HostLanguage language_of(std::string_view path) {
  const size_t dot = path.rfind('.');
  std::string ext(dot == std::string_view::npos ? "" : path.substr(dot));
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".rs") return HostLanguage::Rust;
  if (ext == ".py") return HostLanguage::Python;
  static const std::array<std::string_view, 7> js = {".js", ".mjs", ".cjs", ".jsx",
                                                     ".ts", ".tsx", ".mts"};
  if (std::find(js.begin(), js.end(), ext) != js.end()) return HostLanguage::JavaScript;
  return HostLanguage::Cpp;
}

std::vector<Token> tokenize_script(HostLanguage lang, std::string_view text) {
  return rewrite_for_scanner(lang, ScriptLexer(lang, text).run());
}

}  // namespace fiatlux::hostlint
