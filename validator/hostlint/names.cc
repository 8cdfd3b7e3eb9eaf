#include "hostlint/internal/names.h"

#include <algorithm>
#include <array>

namespace fiatlux::hostlint {
namespace {

template <size_t N>
bool one_of(const std::string& s, const std::array<std::string_view, N>& list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// Calls that hand back the string they are given (constructors, views, conversions).
constexpr std::array<std::string_view, 9> kStringCtors = {
    "string",        "string_view", "basic_string", "QString", "QStringLiteral",
    "QLatin1String", "QByteArray",  "u8string",     "wstring"};
// Methods that give the same characters (`.c_str()`).
constexpr std::array<std::string_view, 8> kStringViews = {
    "c_str", "data", "str", "toStdString", "toUtf8", "toLatin1", "constData", "toLocal8Bit"};
// Calls that give a number's digits: an array index, in a name.
constexpr std::array<std::string_view, 4> kNumberText = {"to_string", "to_wstring", "number",
                                                         "itoa"};

StrValue literal(std::string text) {
  StrValue v;
  v.pattern = std::move(text);
  v.literal = true;
  return v;
}

StrValue unknown(std::string what) {
  StrValue v;
  v.pattern = std::string(1, kWild);
  v.unknown = std::move(what);
  return v;
}

void append(StrValue& out, const StrValue& v) {
  out.pattern += v.pattern;
  out.literal = out.literal || v.literal;
  if (out.unknown.empty()) out.unknown = v.unknown;
}

// A literal-only value as a format string, converted by `convert`; anything else is unknown.
template <typename F>
StrValue formatted(const StrValue& fmt, F convert) {
  if (!fmt.literal || fmt.pattern.find(kWild) != std::string::npos) {
    return fmt.literal ? fmt : unknown("a format string built at run time");
  }
  StrValue v = literal(convert(fmt.pattern));
  return v;
}

class Evaluator {
 public:
  Evaluator(const TokenStream& ts, const NameEnv& env) : ts_(ts), env_(env) {}

  StrValue expression(size_t b, size_t e, std::string_view sep) const {
    StrValue out;
    int operands = 0;
    StrValue last;
    size_t start = b;
    for (size_t k = b; k <= e; ++k) {
      if (k < e && ts_.is_open(k) && ts_.partner(k) < e) {
        k = ts_.partner(k);
        continue;
      }
      if (k < e && !ts_.punct(k, sep)) continue;
      if (k > start) {
        last = operand(start, k);
        append(out, last);
        ++operands;
      }
      start = k + 1;
    }
    if (operands == 0) return unknown("an empty expression");
    out.whole_param = operands == 1 && last.whole_param;
    return out;
  }

 private:
  // Untrusted input: a name nested a thousand parentheses deep is not read, not a stack overflow.
  StrValue operand(size_t b, size_t e) const {
    if (depth_ > 64) return unknown("an expression nested too deep");
    ++depth_;
    StrValue v = operand_at_depth(b, e);
    --depth_;
    return v;
  }

  StrValue operand_at_depth(size_t b, size_t e) const {
    if (ts_.punct(b, "(") && ts_.partner(b) == e - 1) return expression(b + 1, e - 1, "+");
    bool all_strings = true;
    std::string joined;
    for (size_t k = b; k < e && all_strings; ++k) {
      all_strings =
          ts_.at(k).kind == TokenKind::String || (ts_.at(k).kind == TokenKind::Char && e - b == 1);
      joined += ts_.at(k).text;
    }
    if (all_strings) return literal(joined);
    // x.c_str(), x.str(), name.toStdString(): the same characters as x.
    if (e - b >= 4 && ts_.punct(e - 1, ")") && ts_.punct(e - 2, "(") && ts_.ident(e - 3) &&
        (ts_.punct(e - 4, ".") || ts_.punct(e - 4, "->")) &&
        one_of(ts_.at(e - 3).text, kStringViews))
      return operand(b, e - 4);
    // A C-style cast: (const char*)name.
    if (ts_.punct(b, "(") && ts_.partner(b) + 1 < e) return operand(ts_.partner(b) + 1, e);
    if (ts_.punct(e - 1, ")") || ts_.punct(e - 1, "}")) {
      const size_t open = ts_.partner(e - 1);
      if (open > b + 1 && open < e && ts_.ident(open - 1) && ts_.punct(open - 2, ".") &&
          ts_.at(open - 1).text == "arg") {  // Qt: QString("lights[%1].pos").arg(i)
        return formatted(operand(b, open - 2), qt_arg_pattern);
      }
      if (open > b && open < e && ts_.ident(open - 1) && qualifier_only(b, open - 1))
        return call(ts_.at(open - 1).text, open);
    }
    const std::string key = chain_key(ts_, {b, e});
    if (key.empty()) return unknown("'" + ts_.text(b, e) + "'");
    if (const StrValue* v = env_.string_var(key)) {
      StrValue copy = *v;
      copy.whole_param = false;
      return copy;
    }
    if (env_.is_param(key)) {
      StrValue v = unknown("parameter '" + key + "'");
      v.whole_param = true;
      return v;
    }
    return unknown("'" + key + "'");
  }

  // True when [b, e) is empty or a qualifier such as `std::` or `fmt::`.
  bool qualifier_only(size_t b, size_t e) const {
    for (size_t k = b; k < e; ++k)
      if (!ts_.ident(k) && !ts_.punct(k, "::")) return false;
    return true;
  }

  StrValue call(const std::string& callee, size_t open) const {
    const auto args = ts_.args(open);
    auto arg = [&](size_t i) {
      return i < args.size() ? expression(args[i].first, args[i].second, "+")
                             : unknown("a missing argument");
    };
    if (one_of(callee, kStringCtors) && args.size() == 1) return arg(0);
    if (one_of(callee, kNumberText)) return unknown("");  // digits: fine as an index
    if (callee == "format" || callee == "vformat") return formatted(arg(0), brace_pattern);
    if (callee == "StrFormat") return formatted(arg(0), printf_pattern);
    if (callee == "StrCat") {
      StrValue out;
      for (size_t i = 0; i < args.size(); ++i) append(out, arg(i));
      return args.empty() ? unknown("StrCat()") : out;
    }
    return unknown("the result of " + callee + "()");
  }

  const TokenStream& ts_;
  const NameEnv& env_;
  mutable int depth_ = 0;
};

}  // namespace

std::string display_name(const std::string& pattern) {
  std::string s = pattern;
  std::replace(s.begin(), s.end(), kWild, '*');
  return s;
}

StrValue eval_string(const TokenStream& ts, Range r, const NameEnv& env, std::string_view sep) {
  return Evaluator(ts, env).expression(r.first, r.second, sep);
}

HostName classify(const StrValue& v) {
  HostName n;
  for (char c : v.pattern)
    if (c != kWild || n.pattern.empty() || n.pattern.back() != kWild) n.pattern += c;
  n.from = v.unknown;
  if (!v.literal) {
    n.state = v.whole_param ? HostName::State::Passthrough : HostName::State::Unresolved;
    return n;
  }
  n.state = HostName::State::Resolved;
  for (size_t i = 0; i < n.pattern.size(); ++i) {
    if (n.pattern[i] != kWild) continue;
    const bool index =
        i > 0 && n.pattern[i - 1] == '[' && i + 1 < n.pattern.size() && n.pattern[i + 1] == ']';
    if (!index) n.state = HostName::State::Unresolved;
  }
  return n;
}

std::string chain_key(const TokenStream& ts, Range r) {
  size_t b = r.first;
  const size_t e = r.second;
  if (ts.ident(b, "this") && ts.punct(b + 1, "->")) b += 2;
  if (b >= e) return "";
  std::string key;
  for (size_t k = b; k < e; ++k) {
    const bool want_ident = (k - b) % 2 == 0;
    if (want_ident) {
      if (!ts.ident(k)) return "";
      key += ts.at(k).text;
    } else if (ts.punct(k, ".") || ts.punct(k, "->") || ts.punct(k, "::")) {
      key += ts.at(k).text;
    } else {
      return "";
    }
  }
  return (e - b) % 2 == 1 ? key : "";
}

std::string printf_pattern(std::string_view f) {
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '%') {
      out += f[i];
      continue;
    }
    if (i + 1 < f.size() && f[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    auto skip = [&](std::string_view set) {
      while (j < f.size() && set.find(f[j]) != std::string_view::npos) ++j;
    };
    skip("-+ #0");
    skip("0123456789*");
    if (j < f.size() && f[j] == '.') {
      ++j;
      skip("0123456789*");
    }
    skip("hlLqjzt");
    out += kWild;
    i = j < f.size() ? j : f.size();  // j is the conversion letter
  }
  return out;
}

std::string brace_pattern(std::string_view f) {
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) {
    if ((f[i] == '{' || f[i] == '}') && i + 1 < f.size() && f[i + 1] == f[i]) {
      out += f[i++];
    } else if (f[i] == '{') {
      const size_t close = f.find('}', i);
      out += kWild;
      i = close == std::string_view::npos ? f.size() : close;
    } else {
      out += f[i];
    }
  }
  return out;
}

std::string qt_arg_pattern(std::string_view f) {
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] == '%' && i + 1 < f.size() && f[i + 1] >= '1' && f[i + 1] <= '9') {
      while (i + 1 < f.size() && f[i + 1] >= '0' && f[i + 1] <= '9') ++i;
      out += kWild;
    } else {
      out += f[i];
    }
  }
  return out;
}

}  // namespace fiatlux::hostlint
