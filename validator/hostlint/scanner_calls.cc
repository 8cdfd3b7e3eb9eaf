// The calls a scan records: lookups, glUniform* and typed setters, C string copies; and the
// assignments that give string and location variables their values.
#include <cstdlib>

#include "hostlint/internal/scanner_impl.h"

namespace fiatlux::hostlint::detail {
namespace {

// Identifiers after which a name( is still a call: C++'s, and Python's, JavaScript's and Rust's
// keywords before an expression.
constexpr std::array<std::string_view, 20> kBeforeCall = {
    "return", "else", "do", "co_return", "co_yield", "throw", "case",  "if",     "elif",  "while",
    "not",    "and",  "or", "in",        "assert",   "await", "yield", "unsafe", "match", "of"};
std::optional<int> int_literal(const TokenStream& ts, Range r) {
  if (r.second != r.first + 1 || ts.at(r.first).kind != TokenKind::Number) return std::nullopt;
  const std::string& s = ts.at(r.first).text;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 0);
  while (end && (*end == 'u' || *end == 'U' || *end == 'l' || *end == 'L')) ++end;
  if (!end || *end != '\0' || v < 0 || v > 1 << 20) return std::nullopt;
  return static_cast<int>(v);
}

}  // namespace

bool Scanner::is_call_site(size_t i) const {
  const Token& prev = ts_.at(i - 1);
  if (i == 0) return fn_.has_value();
  if (prev.kind == TokenKind::Identifier) return one_of(prev.text, kBeforeCall);
  if (fn_) return true;
  static const std::array<std::string_view, 6> outside = {"=", "(", ",", ".", "->", "?"};
  return prev.kind == TokenKind::Punct && one_of(prev.text, outside);
}

std::optional<LookupSpec> Scanner::lookup_spec(const std::string& id) const {
  if (id == "glGetUniformLocation" || id == "glGetUniformLocationARB")
    return LookupSpec{LookupKind::Uniform, 1, true};
  if (id == "glGetAttribLocation" || id == "glGetAttribLocationARB")
    return LookupSpec{LookupKind::Attribute, 1, true};
  if (id == "glBindAttribLocation" || id == "glBindAttribLocationARB")
    return LookupSpec{LookupKind::Attribute, 2, false};
  // Other languages' lookups by name, rewritten so (lexer.h): glium, three.js, moderngl.
  if (id == "uniform!" || id == "ShaderMaterial.uniforms" || id == "program[]")
    return LookupSpec{LookupKind::Uniform, 0, false};
  if (auto found = wrappers_.find(id); found != wrappers_.end())
    return LookupSpec{LookupKind::Uniform, found->second->name_param, false, found->second};
  const auto& w = opts_.uniform_setters;
  if (std::find(w.begin(), w.end(), id) != w.end())
    return LookupSpec{LookupKind::Uniform, -1, false};
  return std::nullopt;
}

// The Lookup made by the call at i (made once), or -1 when i is not a lookup call.
int Scanner::lookup_for(size_t i) {
  if (auto it = lookup_at_.find(i); it != lookup_at_.end()) return it->second;
  const auto spec = lookup_spec(ts_.at(i).text);
  if (!spec || !ts_.punct(i + 1, "(") || !is_call_site(i)) return -1;
  const auto args = ts_.args(i + 1);
  std::optional<Range> arg;
  if (spec->wrapper) {
    // A wrapper found by its body: its name argument, when it is text or a parameter passed on
    // (any other call of a function of that name is not a lookup).
    const size_t n = static_cast<size_t>(spec->arg);
    if (n < args.size()) {
      const StrValue v = eval_string(ts_, args[n], *this);
      const std::string key = chain_key(ts_, args[n]);
      const bool location =
          locations().count(key) || file_locations_.count(key) || all_locations_.count(key);
      if (v.literal || v.whole_param || (!key.empty() && !location)) arg = args[n];
    }
  } else if (spec->arg >= 0) {
    if (args.size() > static_cast<size_t>(spec->arg)) arg = args[static_cast<size_t>(spec->arg)];
  } else {
    for (const auto& a : args)
      if (!arg && eval_string(ts_, a, *this).literal) arg = a;
    for (const auto& a : args)
      if (!arg && is_param(chain_key(ts_, a))) arg = a;
    if (!arg && !args.empty()) {
      // setUniformValue(loc, v): an overload taking a location, not a name.
      const std::string key = chain_key(ts_, args.front());
      if (locations().count(key) || file_locations_.count(key) || all_locations_.count(key))
        return -1;
      arg = args.front();
    }
  }
  if (!arg) return -1;
  Lookup l;
  l.kind = spec->kind;
  l.via = ts_.at(i).text;
  l.gl_lookup = spec->gl;
  l.name = classify(eval_string(ts_, *arg, *this));
  l.where = ts_.where(arg->first);
  l.frame = current_frame();
  set_program(l, i, *spec, args);
  out_.lookups.push_back(std::move(l));
  const int index = static_cast<int>(out_.lookups.size()) - 1;
  lookup_at_[i] = index;
  if (spec->wrapper) {
    if (auto g = wrapper_setter(ts_.at(i).text, args))
      out_.sets.push_back({ts_.at(i).text, *g, index, std::nullopt, ts_.where(i)});
  } else if (spec->arg < 0) {
    if (auto g = parse_typed_setter(ts_.at(i).text))
      out_.sets.push_back({ts_.at(i).text, *g, index, std::nullopt, ts_.where(i)});
  }
  return index;
}

// A lookup call whose value is the whole of r (casts and parentheses aside), or npos.
size_t Scanner::lookup_call_in(Range r) const {
  for (size_t k = r.first; k < r.second; ++k) {
    if (!ts_.ident(k) || !ts_.punct(k + 1, "(") || !lookup_spec(ts_.at(k).text)) continue;
    for (size_t after = ts_.partner(k + 1) + 1; after < r.second; ++after)
      if (!ts_.punct(after, ")")) return npos;
    return k;
  }
  return npos;
}

void Scanner::call(size_t i) {
  const std::string& id = ts_.at(i).text;
  if (lookup_spec(id)) {
    lookup_for(i);
  } else if (auto g = parse_gl_uniform(id)) {
    if (is_call_site(i)) gl_set(i, *g, id.rfind("glProgramUniform", 0) == 0);
  } else {
    program_call(i);
    copy_into(i);
  }
}

void Scanner::gl_set(size_t i, const GlSetter& g, bool program_form) {
  const auto args = ts_.args(i + 1);
  const size_t loc = program_form ? 1 : 0;
  if (args.size() <= loc) return;
  UniformSet s{ts_.at(i).text, g, -1, std::nullopt, ts_.where(i)};
  if (g.takes_count && args.size() > loc + 1) s.count = int_literal(ts_, args[loc + 1]);
  if (size_t c = lookup_call_in(args[loc]); c != npos) {
    s.lookup = lookup_for(c);
  } else if (const std::string key = chain_key(ts_, args[loc]); !key.empty()) {
    // A local or a parameter is this function's own; a member may hold a location looked up in
    // another function (init), resolved once the whole file is read.
    const bool local = fn_ && (fn_->params.count(key) || fn_->assigned.count(key));
    if (auto it = locations().find(key); it != locations().end()) {
      s.lookup = it->second;
    } else if (auto f = file_locations_.find(key); !local && f != file_locations_.end()) {
      s.lookup = f->second;
    } else if (!local) {
      pending_.emplace_back(out_.sets.size(), key);
    }
  }
  out_.sets.push_back(s);
}

// snprintf(buf, n, "pointLights[%d].pos", i), strcpy(buf, "..."), strcat(buf, "..."): a string
// variable filled by a C call.
void Scanner::copy_into(size_t i) {
  static const std::map<std::string, std::pair<size_t, char>> calls = {
      {"sprintf", {1, 'f'}},   {"snprintf", {2, 'f'}},   {"sprintf_s", {2, 'f'}},
      {"_snprintf", {2, 'f'}}, {"snprintf_s", {3, 'f'}}, {"strcpy", {1, 'c'}},
      {"strncpy", {1, 'c'}},   {"strcpy_s", {2, 'c'}},   {"strcat", {1, 'a'}},
      {"strncat", {1, 'a'}},   {"strcat_s", {2, 'a'}}};
  auto it = calls.find(ts_.at(i).text);
  if (it == calls.end()) return;
  const auto args = ts_.args(i + 1);
  const auto [index, how] = it->second;
  const std::string key = args.empty() ? "" : chain_key(ts_, args[0]);
  if (key.empty() || args.size() <= index) return;
  StrValue v = eval_string(ts_, args[index], *this);
  if (how == 'f') v.pattern = printf_pattern(v.pattern);
  if (how == 'a') {
    auto old = strings().find(key);
    if (old == strings().end()) {
      strings().erase(key);
      return;
    }
    v.pattern = old->second.pattern + v.pattern;
    v.literal = true;
  }
  store_string(key, v);
}

void Scanner::assignment(size_t i) {
  size_t b = i, e = i;
  if (ts_.ident(i - 1)) {
    b = i - 1;
    while (b >= 2 && (ts_.punct(b - 1, ".") || ts_.punct(b - 1, "->") || ts_.punct(b - 1, "::")) &&
           ts_.ident(b - 2))
      b -= 2;
  } else if (ts_.punct(i - 1, "]")) {  // char name[] = "dirLight.on";
    const size_t open = ts_.partner(i - 1);
    if (open < 2 || open >= ts_.size() || !ts_.ident(open - 1)) return;
    const std::string& type = ts_.at(open - 2).text;
    if (type != "char" && type != "GLchar" && type != "wchar_t") return;
    b = open - 1;
    e = open;
  }
  const std::string key = b < e ? chain_key(ts_, {b, e}) : "";
  const Range rhs{i + 1, ts_.expr_end(i + 1)};
  if (key.empty() || rhs.first >= rhs.second) return;
  if (fn_) fn_->assigned.insert(key);
  const bool append = ts_.punct(i, "+=");
  if (size_t c = append ? npos : lookup_call_in(rhs); c != npos) {
    if (int index = lookup_for(c); index >= 0) {
      locations()[key] = index;
      all_locations_[key].push_back(index);
      strings().erase(key);
      return;
    }
  }
  locations().erase(key);
  StrValue v = eval_string(ts_, rhs, *this);
  if (append) {
    auto old = strings().find(key);
    StrValue joined;
    if (old != strings().end()) {
      joined = old->second;
    } else {
      joined.pattern = std::string(1, kWild);
    }
    joined.pattern += v.pattern;
    joined.literal = joined.literal || v.literal;
    if (joined.unknown.empty()) joined.unknown = v.unknown.empty() ? "'" + key + "'" : v.unknown;
    v = joined;
  }
  store_string(key, v);
}
}  // namespace fiatlux::hostlint::detail
