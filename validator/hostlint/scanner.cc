// The scan walks the tokens once, keeping the brace structure: which function (and which loop) a
// token is in, that function's parameters and the string and location variables assigned so far.
#include <cctype>

#include "common/strings.h"
#include "hostlint/internal/scanner_impl.h"

namespace fiatlux::hostlint {
namespace detail {
namespace {

// Identifiers followed by ( that do not name a function being defined.
constexpr std::array<std::string_view, 18> kNotFunctions = {
    "if",     "for",     "while",    "switch",   "catch",         "return",
    "sizeof", "alignof", "decltype", "noexcept", "static_assert", "throw",
    "new",    "delete",  "typeid",   "alignas",  "__attribute__", "__declspec"};
// Keywords before a call that opens a Python block.
constexpr std::array<std::string_view, 9> kBeforeBlock = {"if",  "elif", "while", "in",    "not",
                                                          "and", "or",   "with",  "assert"};
// Qualifiers between a function's ) and its body.
constexpr std::array<std::string_view, 7> kQualifiers = {
    "const", "volatile", "noexcept", "override", "final", "mutable", "throw"};
// Calls that end a frame: a loop around one runs every frame.
constexpr std::array<std::string_view, 5> kSwaps = {
    "glfwSwapBuffers", "SDL_GL_SwapWindow", "glutSwapBuffers", "swapBuffers", "SwapBuffers"};

}  // namespace

HostScan Scanner::run() {
  for (size_t i = 0; i < ts_.size();) i = step(i);
  for (auto [set, key] : pending_) {  // a location kept in a member, looked up elsewhere
    auto it = all_locations_.find(key);
    if (it == all_locations_.end()) continue;
    std::set<std::string> names;
    for (int l : it->second) names.insert(out_.lookups[static_cast<size_t>(l)].name.pattern);
    if (names.size() == 1) out_.sets[set].lookup = it->second.front();
  }
  out_.literals.assign(literals_.begin(), literals_.end());
  return std::move(out_);
}

size_t Scanner::step(size_t i) {
  if (ts_.punct(i, "{") && i == body_) {
    scopes_.push_back({true, fn_ ? fn_->frame : -1, ""});
    body_ = npos;
  } else if (ts_.punct(i, "{")) {
    open_brace(i);
  } else if (ts_.punct(i, "}")) {
    if (!scopes_.empty()) {
      if (scopes_.back().function_body) leave_function();
      scopes_.pop_back();
    }
  } else if (ts_.at(i).kind == TokenKind::String) {
    if (literals_.size() < 4096) literals_.insert(ts_.at(i).text);
    if (is_shader_path(ts_.at(i).text)) program_path(i);
  } else if (ts_.punct(i, "=") || ts_.punct(i, "+=")) {
    assignment(i);
  } else if (ts_.punct(i, "[") && fn_ && ts_.punct(ts_.partner(i) + 1, "(")) {
    add_params(ts_.partner(i) + 1, *fn_, false);  // a lambda's parameters
  } else if (ts_.ident(i)) {
    if (!fn_) {
      if (size_t body = function_body(i); body != npos) {
        enter_function(i);
        body_ = body;
        return ts_.partner(i + 1) + 1;  // on through the member initializers to the body
      }
    }
    identifier(i);
  }
  return i + 1;
}

void Scanner::identifier(size_t i) {
  const std::string& id = ts_.at(i).text;
  if ((id == "for" || id == "while") && ts_.punct(i + 1, "(")) {
    const size_t close = ts_.partner(i + 1);
    if (ts_.punct(close + 1, "{")) loop_bodies_[close + 1] = i;
  } else if (id == "do" && ts_.punct(i + 1, "{")) {
    loop_bodies_[i + 1] = i;
  }
  const std::string& prev = ts_.at(i - 1).text;
  if (i > 0 && (prev == "string" || prev == "string_view" || prev == "QString") &&
      (ts_.punct(i + 1, "(") || ts_.punct(i + 1, "{"))) {  // std::string name("...")
    store_string(id, eval_string(ts_, {i + 2, ts_.partner(i + 1)}, *this));
  }
  if (i > 0 && ts_.punct(i + 1, ";") && prev.size() >= 12 &&
      prev.compare(prev.size() - 12, 12, "stringstream") == 0)
    strings().erase(id);  // a fresh std::ostringstream
  if (ts_.punct(i + 1, "(")) {
    call(i);
  } else if (ts_.punct(i + 1, "<<") &&
             (i == 0 || ts_.punct(i - 1, ";") || ts_.punct(i - 1, "{") || ts_.punct(i - 1, "}"))) {
    auto it = strings().find(id);  // ss << "pointLights[" << i << "].pos";
    StrValue v = it != strings().end() ? it->second : StrValue{};
    const StrValue more = eval_string(ts_, {i + 2, ts_.expr_end(i + 2)}, *this, "<<");
    v.pattern += more.pattern;
    v.literal = v.literal || more.literal;
    if (v.unknown.empty()) v.unknown = more.unknown;
    store_string(id, v);
  }
}

void Scanner::store_string(const std::string& key, const StrValue& v) {
  if (v.literal) {
    strings()[key] = v;
  } else {
    strings().erase(key);
  }
}

// Where the body of a function defined at i begins, or npos when i does not define one.
size_t Scanner::function_body(size_t i) const {
  if (!ts_.punct(i + 1, "(") || one_of(ts_.at(i).text, kNotFunctions)) return npos;
  if (ts_.punct(i - 1, ".") || ts_.punct(i - 1, "->") || ts_.punct(i - 1, "=")) return npos;
  // Python's `if ready():` / `for x in items():` read as `if ready() {`.
  if (ts_.ident(i - 1) && one_of(ts_.at(i - 1).text, kBeforeBlock)) return npos;
  size_t k = ts_.partner(i + 1) + 1;
  for (;;) {
    if (ts_.ident(k) && one_of(ts_.at(k).text, kQualifiers)) {
      k = ts_.punct(k + 1, "(") ? ts_.partner(k + 1) + 1 : k + 1;
    } else if (ts_.punct(k, "&") || ts_.punct(k, "&&")) {
      ++k;
    } else if (ts_.punct(k, "[") && ts_.punct(k + 1, "[")) {
      k = ts_.partner(k) + 1;
    } else if (ts_.punct(k, "->")) {  // a trailing return type
      while (k < ts_.size() && !ts_.punct(k, "{") && !ts_.punct(k, ";") && !ts_.punct(k, "="))
        k = ts_.is_open(k) ? ts_.partner(k) + 1 : k + 1;
    } else {
      break;
    }
  }
  if (ts_.punct(k, "{")) return k;
  if (ts_.ident(k, "try") && ts_.punct(k + 1, "{")) return k + 1;
  if (!ts_.punct(k, ":")) return npos;
  const size_t colon = k;
  for (++k; k < ts_.size();) {  // a constructor's member initializers
    while (k < ts_.size() && !ts_.punct(k, "(") && !ts_.punct(k, "{") && !ts_.punct(k, ";")) ++k;
    if (!ts_.is_open(k) || ts_.partner(k) >= ts_.size()) break;
    k = ts_.partner(k) + 1;
    if (ts_.punct(k, "...")) ++k;
    if (ts_.punct(k, "{")) return k;
    if (!ts_.punct(k, ",")) break;
    ++k;
  }
  // TypeScript's return type: f(a: number): THREE.Material {
  for (k = colon + 1; ts_.ident(k) || ts_.punct(k, ".") || ts_.punct(k, "<") || ts_.punct(k, ">") ||
                      ts_.punct(k, "|") || ts_.punct(k, "[") || ts_.punct(k, "]");)
    ++k;
  return k > colon + 1 && ts_.punct(k, "{") ? k : npos;
}

void Scanner::add_params(size_t open, Function& f, bool own) const {
  for (auto [b, e] : ts_.args(open)) {
    for (size_t k = b; k < e; ++k) {
      if (ts_.punct(k, "=")) e = k;
    }
    // `name: Type` (Rust, TypeScript, Python): the name first; C++: the name last.
    size_t name = npos, type_b = b, type_e = e;
    for (size_t k = b + 1; k < e && name == npos; ++k) {
      if (ts_.punct(k, ":") && ts_.ident(k - 1)) {
        name = k - 1;
        type_b = k + 1;
      }
    }
    for (size_t k = e; name == npos && k-- > b;) {
      if (ts_.ident(k)) {
        name = k;
        type_e = k;
      }
    }
    if (name == npos) continue;
    f.params.insert(ts_.at(name).text);
    // A method's receiver (Rust's &self, Python's self) is not one of its callers' arguments.
    const bool self_param = ts_.at(name).text == "self" && b == ts_.args(open).front().first;
    if (!own || self_param) continue;
    std::vector<std::string> words;
    for (size_t k = type_b; k < type_e; ++k)
      if (ts_.ident(k)) words.push_back(ts_.at(k).text);
    f.param_list.push_back(ts_.at(name).text);
    f.param_types.push_back(simple_type(words));
  }
}

void Scanner::enter_function(size_t i) {
  Function f;
  f.name = ts_.at(i).text;
  f.where = ts_.where(i);
  if (ts_.punct(i - 1, "~")) f.name = "~" + f.name;
  size_t k = ts_.punct(i - 1, "~") ? i - 1 : i;
  const bool qualified = ts_.punct(k - 1, "::");
  while (k >= 2 && ts_.punct(k - 1, "::") && ts_.ident(k - 2)) {
    f.name = ts_.at(k - 2).text + "::" + f.name;
    k -= 2;
  }
  if (!qualified) {
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
      if (s->class_name.empty()) continue;
      f.name = s->class_name + "::" + f.name;
      break;
    }
  }
  add_params(i + 1, f, true);
  f.first_lookup = out_.lookups.size();
  f.first_set = out_.sets.size();
  if (per_frame_name(ts_.at(i).text)) {
    out_.frames.push_back({"'" + f.name + "' runs every frame (by its name)", ts_.where(i)});
    f.frame = static_cast<int>(out_.frames.size()) - 1;
  }
  fn_ = std::move(f);
}

void Scanner::open_brace(size_t i) {
  Scope s;
  s.frame = current_frame();
  if (auto loop = loop_bodies_.find(i); fn_ && loop != loop_bodies_.end() && s.frame < 0) {
    const std::string draw = frame_call_in(i);
    if (!draw.empty()) {
      const Location at = ts_.where(loop->second);
      out_.frames.push_back({"the loop at " + std::to_string(at.line) + ":" +
                                 std::to_string(at.column) + " runs every frame (it calls " + draw +
                                 ")",
                             at});
      s.frame = static_cast<int>(out_.frames.size()) - 1;
    }
  }
  if (!fn_) {  // class Name ... {   struct Name {
    for (size_t k = i; k-- > 0 && i - k < 64;) {
      if (ts_.punct(k, ";") || ts_.punct(k, "{") || ts_.punct(k, "}")) break;
      if ((ts_.ident(k, "class") || ts_.ident(k, "struct") || ts_.ident(k, "union")) &&
          ts_.ident(k + 1)) {
        s.class_name = ts_.at(k + 1).text;
        break;
      }
    }
  }
  scopes_.push_back(s);
}

// A call in the braces at `open` that draws or ends a frame, or "".
std::string Scanner::frame_call_in(size_t open) const {
  for (size_t k = open + 1; k < ts_.partner(open) && k < ts_.size(); ++k) {
    if (!ts_.ident(k) || !ts_.punct(k + 1, "(")) continue;
    const std::string& id = ts_.at(k).text;
    if (id.rfind("glDraw", 0) == 0 || one_of(id, kSwaps) || per_frame_name(id)) return id;
  }
  return "";
}
}  // namespace detail

bool per_frame_name(const std::string& function) {
  static const std::set<std::string> words = {"draw",   "render", "display", "paint",
                                              "update", "frame",  "redraw",  "repaint"};
  const std::string name =
      function.substr(function.rfind(':') == std::string::npos ? 0 : function.rfind(':') + 1);
  std::string word;
  for (size_t i = 0; i <= name.size(); ++i) {
    const char c = i < name.size() ? name[i] : '\0';
    const bool alpha = std::isalpha(static_cast<unsigned char>(c)) != 0;
    const bool upper = std::isupper(static_cast<unsigned char>(c)) != 0;
    const bool next_lower =
        i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
    const bool prev_upper = i > 0 && std::isupper(static_cast<unsigned char>(name[i - 1]));
    const bool prev_lower = i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]));
    if (!alpha || (upper && (prev_lower || (prev_upper && next_lower)))) {
      if (words.count(to_lower(word))) return true;
      word.clear();
    }
    if (alpha) word += c;
  }
  return false;
}

HostScan scan_host(const SourceFile& file, const ScanOptions& options) {
  return detail::Scanner(file, options).run();
}

}  // namespace fiatlux::hostlint
