// Each host language's lookups in the C names the scanner reads. Rust: gl::GetUniformLocation →
// glGetUniformLocation, CString::new(x).unwrap().as_ptr() → the string x, format!(..) → format(..),
// glium's uniform! { a: v, ... } → a lookup of "a". JavaScript: gl.getUniformLocation →
// glGetUniformLocation, gl.uniform3fv → glUniform3fv, three.js's `uniforms: { a: { value } }` and
// `material.uniforms.a` → lookups of "a". Python: "a[{}]".format(i) → format("a[{}]", i),
// moderngl's prog["a"].value → a lookup of "a" on prog.
#include <algorithm>
#include <array>
#include <cctype>
#include <set>

#include "hostlint/internal/lexer.h"

namespace fiatlux::hostlint {
namespace {

bool punct(const std::vector<Token>& t, size_t i, std::string_view p) {
  return i < t.size() && t[i].is_punct(p);
}
bool ident(const std::vector<Token>& t, size_t i, std::string_view s = "") {
  return i < t.size() && t[i].kind == TokenKind::Identifier && (s.empty() || t[i].text == s);
}

// The index of the bracket closing the one at `open`, or t.size().
size_t closing(const std::vector<Token>& t, size_t open) {
  int depth = 0;
  for (size_t k = open; k < t.size(); ++k) {
    if (punct(t, k, "(") || punct(t, k, "[") || punct(t, k, "{")) ++depth;
    if ((punct(t, k, ")") || punct(t, k, "]") || punct(t, k, "}")) && --depth == 0) return k;
  }
  return t.size();
}

Token like(const Token& at, TokenKind kind, std::string text) {
  Token t = at;
  t.kind = kind;
  t.text = std::move(text);
  t.prefix.clear();
  t.suffix.clear();
  return t;
}

// The entries `key: value, ...` of the braces at `open` as `( via("key"), ... )`.
size_t object_keys(const std::vector<Token>& t, size_t open, const std::string& via,
                   std::vector<Token>& out) {
  const size_t close = closing(t, open);
  out.push_back(like(t[open], TokenKind::Punct, "("));
  bool first = true;
  for (size_t k = open + 1; k < close; ++k) {
    const bool key = (ident(t, k) || t[k].kind == TokenKind::String) && punct(t, k + 1, ":");
    // three.js sets a struct (or an array of them) from an object: { value: { on: true, ... } }.
    const bool object = punct(t, k + 2, "{") && ident(t, k + 3, "value") && punct(t, k + 4, ":") &&
                        (punct(t, k + 5, "{") || punct(t, k + 5, "["));
    if (key && !object) {
      if (!first) out.push_back(like(t[k], TokenKind::Punct, ","));
      first = false;
      out.push_back(like(t[k], TokenKind::Identifier, via));
      out.push_back(like(t[k], TokenKind::Punct, "("));
      out.push_back(like(t[k], TokenKind::String, t[k].text));
      out.push_back(like(t[k], TokenKind::Punct, ")"));
    }
    // On to the next entry: past the value, brackets and all.
    while (k < close && !punct(t, k, ",")) {
      if (punct(t, k, "(") || punct(t, k, "[") || punct(t, k, "{")) k = closing(t, k);
      ++k;
    }
  }
  out.push_back(like(t[close < t.size() ? close : t.size() - 1], TokenKind::Punct, ")"));
  return close;
}

std::string webgl_name(const std::string& method) {
  static const std::set<std::string> calls = {"getUniformLocation", "getAttribLocation",
                                              "bindAttribLocation", "useProgram", "createProgram"};
  const bool uniform = method.rfind("uniform", 0) == 0 && method.size() > 7 &&
                       (std::isdigit(static_cast<unsigned char>(method[7])) ||
                        method.rfind("uniformMatrix", 0) == 0);
  if (!calls.count(method) && !uniform) return "";
  std::string out = "gl" + method;
  out[2] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[2])));
  return out;
}

// Rust's conversions between a name and the pointer GL takes: `.unwrap()`, `.as_ptr()`,
// `.expect("..")`, `as *const GLchar`.
size_t skip_rust_conversion(const std::vector<Token>& t, size_t i) {
  static const std::set<std::string> methods = {"unwrap",    "as_ptr",   "as_c_str", "as_str",
                                                "to_string", "to_owned", "into",     "as_bytes",
                                                "clone",     "expect",   "borrow"};
  if (punct(t, i, ".") && ident(t, i + 1) && methods.count(t[i + 1].text) && punct(t, i + 2, "("))
    return closing(t, i + 2) + 1;
  if (!ident(t, i, "as")) return i;
  size_t k = i + 1;
  while (k < t.size() && (ident(t, k) || punct(t, k, "*") || punct(t, k, "&") ||
                          punct(t, k, "::") || punct(t, k, "<") || punct(t, k, ">")))
    ++k;
  return k;
}

void rewrite_rust(const std::vector<Token>& t, std::vector<Token>& out) {
  for (size_t i = 0; i < t.size();) {
    if (const size_t next = skip_rust_conversion(t, i); next != i) {
      i = next;
      continue;
    }
    Token tok = t[i];
    if (ident(t, i) && i >= 2 && punct(t, i - 1, "::") && ident(t, i - 2, "gl") &&
        std::isupper(static_cast<unsigned char>(tok.text[0])))
      tok.text = "gl" + tok.text;
    if (ident(t, i, "new") && i >= 2 && punct(t, i - 1, "::") && ident(t, i - 2, "CString"))
      tok.text = "string";  // CString::new(x): the characters of x
    if (ident(t, i, "uniform") && punct(t, i + 1, "!") && punct(t, i + 2, "{")) {
      i = object_keys(t, i + 2, "uniform!", out) + 1;
      continue;
    }
    out.push_back(tok);
    i += ident(t, i, "format") && punct(t, i + 1, "!") ? 2 : 1;
  }
}

void rewrite_javascript(const std::vector<Token>& t, std::vector<Token>& out) {
  for (size_t i = 0; i < t.size(); ++i) {
    Token tok = t[i];
    if (ident(t, i) && i > 0 && punct(t, i - 1, ".")) {
      if (std::string gl = webgl_name(tok.text); !gl.empty()) tok.text = gl;
    }
    const bool table = ident(t, i, "uniforms") && (punct(t, i + 1, ":") || punct(t, i + 1, "=")) &&
                       punct(t, i + 2, "{");
    if (table) {  // three.js: uniforms: { lightPos: { value: ... }, ... }
      out.push_back(tok);
      out.push_back(t[i + 1]);
      i = object_keys(t, i + 2, "ShaderMaterial.uniforms", out);
      continue;
    }
    if (ident(t, i) && i >= 2 && punct(t, i - 1, ".") && ident(t, i - 2, "uniforms") &&
        !punct(t, i + 1, "(")) {  // material.uniforms.lightPos.value = ...
      out.push_back(like(tok, TokenKind::Identifier, "ShaderMaterial.uniforms"));
      out.push_back(like(tok, TokenKind::Punct, "("));
      out.push_back(like(tok, TokenKind::String, tok.text));
      out.push_back(like(tok, TokenKind::Punct, ")"));
      continue;
    }
    out.push_back(tok);
  }
}

void rewrite_python(const std::vector<Token>& t, std::vector<Token>& out) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i].kind == TokenKind::String && punct(t, i + 1, ".") && ident(t, i + 2, "format") &&
        punct(t, i + 3, "(")) {  // "lights[{}].pos".format(i) → format("lights[{}].pos", i)
      out.push_back(t[i + 2]);
      out.push_back(t[i + 3]);
      out.push_back(t[i]);
      if (!punct(t, i + 4, ")")) out.push_back(like(t[i], TokenKind::Punct, ","));
      i += 3;
      continue;
    }
    // moderngl: prog["lightPos"].value = ..., prog["lightPos"].write(...)
    const bool member = i > 0 && ident(t, i - 1) && punct(t, i, "[") && i + 1 < t.size() &&
                        t[i + 1].kind == TokenKind::String && punct(t, i + 2, "]") &&
                        punct(t, i + 3, ".") &&
                        (ident(t, i + 4, "value") || ident(t, i + 4, "write"));
    if (member) {
      out.push_back(like(t[i], TokenKind::Punct, "."));
      out.push_back(like(t[i + 1], TokenKind::Identifier, "program[]"));
      out.push_back(like(t[i], TokenKind::Punct, "("));
      out.push_back(t[i + 1]);
      out.push_back(like(t[i + 2], TokenKind::Punct, ")"));
      i += 2;
      continue;
    }
    out.push_back(t[i]);
  }
}

}  // namespace

std::vector<Token> rewrite_for_scanner(HostLanguage lang, std::vector<Token> tokens) {
  std::vector<Token> out;
  out.reserve(tokens.size());
  switch (lang) {
    case HostLanguage::Rust: rewrite_rust(tokens, out); break;
    case HostLanguage::JavaScript: rewrite_javascript(tokens, out); break;
    case HostLanguage::Python: rewrite_python(tokens, out); break;
    case HostLanguage::Cpp: return tokens;
  }
  return out;
}

}  // namespace fiatlux::hostlint
