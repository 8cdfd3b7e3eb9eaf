#include "hostlint/internal/lexer.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace fiatlux::hostlint {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$' ||
         static_cast<unsigned char>(c) >= 0x80;  // UTF-8: C++ allows non-ASCII identifiers
}
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }
bool is_hex(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
int hex_value(char c) {
  if (is_digit(c)) return c - '0';
  return (c >= 'a' ? c - 'a' : c - 'A') + 10;
}

bool is_encoding_prefix(std::string_view id) {
  static const std::array<std::string_view, 10> prefixes = {"L",  "u",  "U",  "u8",  "R",
                                                            "LR", "uR", "UR", "u8R", ""};
  return !id.empty() && std::find(prefixes.begin(), prefixes.end(), id) != prefixes.end();
}

void append_utf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | ((cp >> 18) & 0x07));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Longest first: the lexer takes the longest punctuator that matches.
constexpr std::array<std::string_view, 27> kPuncts = {
    "<=>", "<<=", ">>=", "->*", "...", "::", "->", ".*", "++", "--", "<<", ">>", "<=", ">=",
    "==",  "!=",  "&&",  "||",  "+=",  "-=", "*=", "/=", "%=", "&=", "|=", "^=", "##"};

class Lexer {
 public:
  explicit Lexer(std::string_view text) : s_(text) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < s_.size(); ++i)
      if (s_[i] == '\n') line_starts_.push_back(i + 1);
  }

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      if (at_end()) break;
      out.push_back(next());
    }
    return out;
  }

 private:
  // The position after any backslash-newline pairs at p.
  size_t skip_splices(size_t p) const {
    while (p < s_.size() && s_[p] == '\\') {
      size_t q = p + 1;
      if (q < s_.size() && s_[q] == '\r') ++q;
      if (q >= s_.size() || s_[q] != '\n') break;
      p = q + 1;
    }
    return p;
  }
  size_t here() { return pos_ = skip_splices(pos_); }
  bool at_end() { return here() >= s_.size(); }
  // The n-th character ahead after splicing, '\0' past the end.
  char peek(int n = 0) {
    size_t p = here();
    for (int i = 0; i < n && p < s_.size(); ++i) p = skip_splices(p + 1);
    return p < s_.size() ? s_[p] : '\0';
  }
  char get() {
    size_t p = here();
    if (p >= s_.size()) return '\0';
    pos_ = p + 1;
    return s_[p];
  }

  void skip_space_and_comments() {
    while (!at_end()) {
      const char c = peek();
      if (c == '\n') {
        get();
        ++logical_;
        line_start_ = true;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        get();
      } else if (c == '/' && peek(1) == '/') {
        while (!at_end() && peek() != '\n') get();  // a splice continues the comment
      } else if (c == '/' && peek(1) == '*') {
        get();
        get();
        while (!at_end() && !(peek() == '*' && peek(1) == '/')) get();
        if (!at_end()) {
          get();
          get();
        }
      } else {
        return;
      }
    }
  }

  Token start_token(TokenKind kind) {
    Token t;
    t.kind = kind;
    const size_t p = here();
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), p);
    const size_t line = static_cast<size_t>(it - line_starts_.begin());  // from 1
    t.line = static_cast<int>(line);
    t.column = static_cast<int>(p - line_starts_[line - 1] + 1);
    t.logical_line = logical_;
    t.starts_line = line_start_;
    line_start_ = false;
    return t;
  }

  std::string read_ident() {
    std::string id;
    while (!at_end() && is_ident_char(peek())) id += get();
    return id;
  }

  Token next() {
    const char c = peek();
    if (is_ident_start(c)) {
      Token t = start_token(TokenKind::Identifier);
      t.text = read_ident();
      const char q = peek();
      if ((q == '"' || (q == '\'' && t.text.back() != 'R')) && is_encoding_prefix(t.text))
        return literal(std::move(t));
      return t;
    }
    if (is_digit(c) || (c == '.' && is_digit(peek(1)))) return number();
    if (c == '"' || c == '\'') return literal(start_token(TokenKind::String));
    Token t = start_token(TokenKind::Punct);
    for (auto p : kPuncts) {
      bool match = true;
      for (size_t i = 0; i < p.size() && match; ++i) match = peek(static_cast<int>(i)) == p[i];
      if (!match) continue;
      for (size_t i = 0; i < p.size(); ++i) t.text += get();
      return t;
    }
    t.text = std::string(1, get());
    return t;
  }

  Token number() {
    Token t = start_token(TokenKind::Number);
    while (!at_end()) {
      const char c = peek();
      const char last = t.text.empty() ? '\0' : t.text.back();
      if ((c == '+' || c == '-') && (last == 'e' || last == 'E' || last == 'p' || last == 'P')) {
        t.text += get();
      } else if (is_ident_char(c) || c == '.') {
        t.text += get();
      } else if (c == '\'' && is_ident_char(peek(1))) {  // digit separator: 1'000'000
        t.text += get();
      } else {
        break;
      }
    }
    return t;
  }

  // `t` holds the prefix (if any) and the position; the cursor is on the opening quote.
  Token literal(Token t) {
    t.prefix = t.kind == TokenKind::Identifier ? t.text : "";
    t.text.clear();
    const char quote = get();
    t.kind = quote == '"' ? TokenKind::String : TokenKind::Char;
    if (t.is_raw() && raw_body(t)) return t;
    for (;;) {
      if (at_end() || peek() == '\n') break;  // unterminated: ends with the line
      const char c = get();
      if (c == quote) break;
      if (c == '\\') {
        escape(t.text);
      } else {
        t.text += c;
      }
    }
    if (is_ident_start(peek())) t.suffix = read_ident();
    return t;
  }

  // R"delim( ... )delim": the body as written, splices kept. False when the delimiter is not valid
  // (then the literal is read as an ordinary one).
  bool raw_body(Token& t) {
    const size_t open = pos_;  // just after the quote; no splicing inside a raw string
    size_t p = open;
    while (p < s_.size() && p - open <= 16 && s_[p] != '(') {
      const char c = s_[p];
      if (c == ' ' || c == ')' || c == '\\' || c == '\t' || c == '\v' || c == '\f' || c == '\n')
        return false;
      ++p;
    }
    if (p >= s_.size() || s_[p] != '(' || p - open > 16) return false;
    const std::string close = ")" + std::string(s_.substr(open, p - open)) + "\"";
    const size_t end = s_.find(close, p + 1);
    const size_t body_end = end == std::string_view::npos ? s_.size() : end;
    t.text = std::string(s_.substr(p + 1, body_end - p - 1));
    pos_ = end == std::string_view::npos ? s_.size() : end + close.size();
    if (is_ident_start(peek())) t.suffix = read_ident();
    return true;
  }

  void escape(std::string& out) {
    if (at_end() || peek() == '\n') return;
    const char e = get();
    switch (e) {
      case 'n': out += '\n'; return;
      case 't': out += '\t'; return;
      case 'r': out += '\r'; return;
      case 'a': out += '\a'; return;
      case 'b': out += '\b'; return;
      case 'f': out += '\f'; return;
      case 'v': out += '\v'; return;
      case 'x': {
        uint32_t v = 0;
        while (!at_end() && is_hex(peek())) v = (v << 4) | static_cast<uint32_t>(hex_value(get()));
        out += static_cast<char>(v & 0xFF);
        return;
      }
      case 'u':
      case 'U': {
        uint32_t v = 0;
        for (int i = 0; i < (e == 'u' ? 4 : 8) && !at_end() && is_hex(peek()); ++i)
          v = (v << 4) | static_cast<uint32_t>(hex_value(get()));
        append_utf8(out, std::min<uint32_t>(v, 0x10FFFF));
        return;
      }
      default: break;
    }
    if (e >= '0' && e <= '7') {
      uint32_t v = static_cast<uint32_t>(e - '0');
      for (int i = 0; i < 2 && peek() >= '0' && peek() <= '7'; ++i)
        v = v * 8 + static_cast<uint32_t>(get() - '0');
      out += static_cast<char>(v & 0xFF);
      return;
    }
    out += e;  // \\ \" \' \? and unknown escapes
  }

  std::string_view s_;
  size_t pos_ = 0;
  std::vector<size_t> line_starts_;
  int logical_ = 0;
  bool line_start_ = true;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text) { return Lexer(text).run(); }

}  // namespace fiatlux::hostlint
