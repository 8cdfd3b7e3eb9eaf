// The draft's reader of GLSL statements (source_hints.cc uses it): a tokenizer and an expression
// parser, enough to see which uniforms a fragment shader multiplies, divides, compares or passes
// to which function. Not a GLSL front end: anything it does not know parses as nothing.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace fiatlux::draft {

struct Token {
  std::string text;
  int line = 0;
  bool ident = false;
};

// Comments and preprocessor lines out; identifiers, numbers (each as "0") and operators
// (two-character ones kept whole) in, with their lines.
std::vector<Token> tokenize(const std::string& src);

struct Node {
  enum Kind { Leaf, Num, Call, Bin, Neg, Other } kind = Other;
  std::vector<std::string> comps;  // Leaf: "light", "ambient"; Call: the function's name
  std::string op;                  // Bin
  std::vector<std::unique_ptr<Node>> kids;
  int line = 0;
};
using NodeP = std::unique_ptr<Node>;

// The expression in tokens [begin, end); nullptr unless all of them make one expression it knows.
NodeP parse_expression(const std::vector<Token>& tokens, size_t begin, size_t end);

}  // namespace fiatlux::draft
