// The tokenizer and the Pratt parser of expression.h.
#include "draft/internal/expression.h"

#include <cctype>

namespace fiatlux::draft {

std::vector<Token> tokenize(const std::string& src) {
  std::vector<Token> out;
  int line = 1;
  bool line_start = true;
  for (size_t i = 0; i < src.size();) {
    const char c = src[i];
    if (c == '\n') {
      ++line, ++i, line_start = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '#' && line_start) {
      while (i < src.size() && src[i] != '\n') i += (src[i] == '\\' && i + 1 < src.size()) ? 2 : 1;
      continue;
    }
    line_start = false;
    if (src.compare(i, 2, "//") == 0) {
      while (i < src.size() && src[i] != '\n') ++i;
      continue;
    }
    if (src.compare(i, 2, "/*") == 0) {
      const size_t end = src.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? src.size() : end + 2;
      for (size_t k = i; k < stop; ++k) line += src[k] == '\n';
      i = stop;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < src.size() && (std::isalnum(static_cast<unsigned char>(src[j])) || src[j] == '_'))
        ++j;
      out.push_back({src.substr(i, j - i), line, true});
      i = j;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < src.size() && std::isdigit(static_cast<unsigned char>(src[i + 1])))) {
      size_t j = i;
      while (j < src.size() &&
             (std::isalnum(static_cast<unsigned char>(src[j])) || src[j] == '.' ||
              ((src[j] == '+' || src[j] == '-') && (src[j - 1] == 'e' || src[j - 1] == 'E'))))
        ++j;
      out.push_back({"0", line, false});
      i = j;
      continue;
    }
    static const char* two[] = {
        "+=", "-=", "*=", "/=", "<=", ">=", "==", "!=", "&&", "||", "++", "--"};
    std::string op(1, c);
    for (const char* t : two)
      if (src.compare(i, 2, t) == 0) op = t;
    out.push_back({op, line, false});
    i += op.size();
  }
  return out;
}

namespace {

// A Pratt parser over one statement's tokens; nullptr on anything it does not know.
class Parser {
 public:
  Parser(const std::vector<Token>& t, size_t begin, size_t end) : t_(t), i_(begin), end_(end) {}
  NodeP parse() {
    auto n = expr(0);
    return i_ == end_ ? std::move(n) : nullptr;
  }

 private:
  const std::string& peek() const {
    static const std::string none;
    return i_ < end_ ? t_[i_].text : none;
  }
  static int prec(const std::string& op) {
    if (op == "?") return 1;
    if (op == "||") return 2;
    if (op == "&&") return 3;
    if (op == "==" || op == "!=") return 4;
    if (op == "<" || op == ">" || op == "<=" || op == ">=") return 5;
    if (op == "+" || op == "-") return 6;
    if (op == "*" || op == "/") return 7;
    return 0;
  }
  NodeP expr(int min) {
    auto left = unary();
    if (!left) return nullptr;
    while (true) {
      const std::string op = peek();
      const int p = prec(op);
      if (p == 0 || p <= min) break;
      ++i_;
      if (op == "?") {
        auto a = expr(0);
        if (!a || peek() != ":") return nullptr;
        ++i_;
        auto b = expr(0);
        if (!b) return nullptr;
        auto n = std::make_unique<Node>();
        n->kind = Node::Call;
        n->comps = {"?:"};
        n->kids.push_back(std::move(left));
        n->kids.push_back(std::move(a));
        n->kids.push_back(std::move(b));
        left = std::move(n);
        continue;
      }
      auto right = expr(p);
      if (!right) return nullptr;
      auto n = std::make_unique<Node>();
      n->kind = Node::Bin;
      n->op = op;
      n->line = left->line;
      n->kids.push_back(std::move(left));
      n->kids.push_back(std::move(right));
      left = std::move(n);
    }
    return left;
  }
  NodeP unary() {
    if (peek() == "-" || peek() == "!" || peek() == "+") {
      const bool neg = peek() == "-";
      const int line = t_[i_].line;
      ++i_;
      auto x = unary();
      if (!x) return nullptr;
      if (!neg) return x;
      auto n = std::make_unique<Node>();
      n->kind = Node::Neg;
      n->line = line;
      n->kids.push_back(std::move(x));
      return n;
    }
    return postfix(primary());
  }
  NodeP primary() {
    if (i_ >= end_) return nullptr;
    const Token& tk = t_[i_];
    auto n = std::make_unique<Node>();
    n->line = tk.line;
    if (tk.text == "(") {
      ++i_;
      auto x = expr(0);
      if (!x || peek() != ")") return nullptr;
      ++i_;
      return x;
    }
    if (tk.text == "0") {
      ++i_;
      n->kind = Node::Num;
      return n;
    }
    if (!tk.ident) return nullptr;
    ++i_;
    if (peek() == "(") {  // a call (or a constructor)
      ++i_;
      n->kind = Node::Call;
      n->comps = {tk.text};
      if (peek() != ")") {
        while (true) {
          auto a = expr(0);
          if (!a) return nullptr;
          n->kids.push_back(std::move(a));
          if (peek() == ",") {
            ++i_;
            continue;
          }
          break;
        }
      }
      if (peek() != ")") return nullptr;
      ++i_;
      return n;
    }
    n->kind = Node::Leaf;
    n->comps = {tk.text};
    return n;
  }
  // Members, indices, swizzles after a primary.
  NodeP postfix(NodeP n) {
    while (n) {
      if (peek() == "." && i_ + 1 < end_ && t_[i_ + 1].ident) {
        if (n->kind == Node::Leaf) n->comps.push_back(t_[i_ + 1].text);
        i_ += 2;
      } else if (peek() == "[") {
        ++i_;
        auto index = expr(0);
        if (!index || peek() != "]") return nullptr;
        ++i_;
      } else if (peek() == "++" || peek() == "--") {
        ++i_;
      } else {
        break;
      }
    }
    return n;
  }

  const std::vector<Token>& t_;
  size_t i_, end_;
};

}  // namespace

NodeP parse_expression(const std::vector<Token>& tokens, size_t begin, size_t end) {
  return Parser(tokens, begin, end).parse();
}

}  // namespace fiatlux::draft
