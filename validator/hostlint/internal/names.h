// Reading the name a host call passes: string literals (adjacent ones joined, #defines already
// expanded), `+` concatenation, std::string / std::format / std::to_string, the string variables
// and parameters of the enclosing function. A part only known at run time becomes kWild; a name
// whose every such part is an array index (`"pointLights[" + std::to_string(i) + "].pos"`) is a
// pattern, `pointLights[*].pos`, matched against every element.
#pragma once

#include <string>
#include <string_view>

#include "hostlint/internal/token_stream.h"

namespace fiatlux::hostlint {

inline constexpr char kWild = '\x01';
std::string display_name(const std::string& pattern);  // kWild shown as '*'

// A name as the host code builds it.
struct HostName {
  enum class State {
    Resolved,     // known, up to array indices
    Passthrough,  // exactly a parameter of the enclosing function (a wrapper's body): not checked
    Unresolved,   // built at run time
  };
  State state = State::Unresolved;
  std::string pattern;  // kWild for each run-time part
  std::string from;     // what a run-time part comes from, for the note ("parameter 'prefix'")
};

// A string value while scanning.
struct StrValue {
  std::string pattern;
  bool literal = false;      // part of it is literal text
  bool whole_param = false;  // it is exactly one parameter of the enclosing function
  std::string unknown;       // the first part that could not be read, described
};

// The variables in scope where an expression is read.
class NameEnv {
 public:
  virtual ~NameEnv() = default;
  virtual const StrValue* string_var(const std::string& key) const = 0;
  virtual bool is_param(const std::string& key) const = 0;
};

// The value of the expression in r; operands joined by `sep` ("+", or "<<" for a stream).
StrValue eval_string(const TokenStream& ts, Range r, const NameEnv& env,
                     std::string_view sep = "+");
HostName classify(const StrValue& v);
// "a", "this->a.b" → "a.b", "ns::k": the variable an expression names, or "" when it is not one.
std::string chain_key(const TokenStream& ts, Range r);
// Format strings with each conversion as kWild: printf ("%d"), std::format ("{}"), Qt ("%1").
std::string printf_pattern(std::string_view fmt);
std::string brace_pattern(std::string_view fmt);
std::string qt_arg_pattern(std::string_view fmt);

}  // namespace fiatlux::hostlint
