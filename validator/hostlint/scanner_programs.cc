// Which program a lookup belongs to, as far as one file tells: the calls that build a program
// from shader files and the variable that keeps it, glUseProgram and `x.use()`, a wrapper's
// receiver; and the wrappers a file defines, found by their bodies.
#include <cctype>

#include "common/strings.h"
#include "hostlint/internal/scanner_impl.h"

namespace fiatlux::hostlint {
namespace detail {
namespace {

// Identifiers before `name(` that do not make it a declaration `Type name(...)`.
constexpr std::array<std::string_view, 12> kNotTypes = {"return", "else",  "case",      "new",
                                                        "delete", "throw", "co_return", "goto",
                                                        "in",     "of",    "await",     "yield"};
// Methods that make a program current: `lit.use()`.
constexpr std::array<std::string_view, 8> kUses = {
    "use", "Use", "bind", "Bind", "activate", "Activate", "useProgram", "UseProgram"};

bool chain_link(const TokenStream& ts, size_t k) {
  return ts.punct(k, ".") || ts.punct(k, "->") || ts.punct(k, "::");
}

// The first token of an identifier chain `a.b->c::d` that ends at `last`.
size_t chain_start(const TokenStream& ts, size_t last) {
  size_t b = last;
  while (b >= 2 && chain_link(ts, b - 1) && ts.ident(b - 2)) b -= 2;
  return b;
}

}  // namespace

bool is_shader_path(const std::string& s) {
  if (s.size() < 4 || s.size() > 260) return false;
  for (char c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '(' || c == '{')
      return false;
  static const std::array<std::string_view, 11> exts = {
      ".vert", ".frag",   ".vs",       ".fs",      ".vsh",    ".fsh",
      ".glsl", ".vertex", ".fragment", ".vshader", ".fshader"};
  const std::string lower = to_lower(s);
  for (auto ext : exts) {
    if (lower.size() <= ext.size() + 0 || lower.compare(lower.size() - ext.size(), ext.size(), ext))
      continue;
    const char before = lower[lower.size() - ext.size() - 1];
    if (before != '/' && before != '\\') return true;
  }
  return false;
}

size_t Scanner::callee_start(size_t c) const {
  if (c == npos || c >= ts_.size()) return npos;
  size_t b = c;
  if (ts_.punct(b, ">")) {  // std::make_unique<Shader>
    int depth = 0;
    size_t k = b;
    for (; k > 0 && c - k < 64; --k) {
      if (ts_.punct(k, ">")) ++depth;
      if (ts_.punct(k, "<") && --depth == 0) break;
    }
    if (!ts_.punct(k, "<") || k == 0 || !ts_.ident(k - 1)) return npos;
    b = k - 1;
  }
  if (!ts_.ident(b)) return npos;
  b = chain_start(ts_, b);
  while (b >= 1 && (ts_.ident(b - 1, "new") || ts_.ident(b - 1, "await"))) --b;
  return b;
}

std::string Scanner::assigned_key(size_t b, size_t open) const {
  if (b == npos || b == 0) return "";
  if (b + 1 == open && ts_.ident(b)) {  // Shader lit("a.vert", ...), or : lit("a.vert", ...)
    const Token& prev = ts_.at(b - 1);
    const bool declares = (prev.kind == TokenKind::Identifier && !one_of(prev.text, kNotTypes)) ||
                          ts_.punct(b - 1, ">") || ts_.punct(b - 1, "*") || ts_.punct(b - 1, "&");
    const bool initializer = body_ != npos && (ts_.punct(b - 1, ":") || ts_.punct(b - 1, ","));
    if (declares || initializer) return ts_.at(b).text;
  }
  // A field initializer: Scene { lit: link("a.vert", ...) }, { lit: await load(...) }.
  if (ts_.punct(b - 1, ":") && b >= 2 && ts_.ident(b - 2)) return ts_.at(b - 2).text;
  if (!ts_.punct(b - 1, "=") || b < 2 || !ts_.ident(b - 2)) return "";
  return chain_key(ts_, {chain_start(ts_, b - 2), b - 1});
}

void Scanner::program_path(size_t i) {
  const std::string& path = ts_.at(i).text;
  if (fn_) {
    if (fn_->shader_paths.empty()) fn_->first_path = ts_.where(i);
    fn_->shader_paths.push_back(path);
  }
  size_t open = npos;  // the innermost call (or brace initializer) around the path
  for (size_t k = i; k-- > 0 && i - k < 512;) {
    if (ts_.punct(k, ")") || ts_.punct(k, "]") || ts_.punct(k, "}")) {
      if (ts_.partner(k) >= k) return;
      k = ts_.partner(k);
    } else if (ts_.punct(k, ";")) {
      return;
    } else if (ts_.punct(k, "(") || ts_.punct(k, "{")) {
      open = k;
      break;
    }
  }
  if (open == npos || open == 0) return;
  auto it = build_at_.find(open);
  if (it == build_at_.end()) {
    const std::string key = assigned_key(callee_start(open - 1), open);
    size_t index = npos;
    if (!key.empty()) {
      out_.programs.push_back({key, fn_ ? fn_->name : "", {}, ts_.where(i)});
      index = out_.programs.size() - 1;
    }
    it = build_at_.emplace(open, index).first;
  }
  if (it->second != npos) out_.programs[it->second].shaders.push_back(path);
}

std::string Scanner::receiver(size_t i) const {
  if (i < 2 || !(ts_.punct(i - 1, ".") || ts_.punct(i - 1, "->")) || !ts_.ident(i - 2)) return "";
  return chain_key(ts_, {chain_start(ts_, i - 2), i - 1});
}

void Scanner::program_call(size_t i) {
  if (!fn_) return;
  const std::string& id = ts_.at(i).text;
  if (id == "glUseProgram") {
    const auto args = ts_.args(i + 1);
    fn_->current_program = args.empty() ? "" : chain_key(ts_, args.front());
  } else if (one_of(id, kUses) && ts_.punct(i + 2, ")")) {
    if (std::string r = receiver(i); !r.empty()) fn_->current_program = r;
  } else if (id == "glCreateProgram") {
    fn_->created_program = assigned_key(callee_start(i), i + 1);
  }
}

void Scanner::set_program(Lookup& l, size_t i, const LookupSpec& spec,
                          const std::vector<Range>& args) {
  std::string key;
  if (spec.gl || ts_.at(i).text.rfind("glBind", 0) == 0) {
    if (!args.empty()) key = chain_key(ts_, args.front());
  } else {
    key = receiver(i);
    const int p = spec.wrapper ? spec.wrapper->program_param : -1;
    if (key.empty() && p >= 0 && args.size() > static_cast<size_t>(p))
      key = chain_key(ts_, args[static_cast<size_t>(p)]);
  }
  if (key.empty() && fn_) key = fn_->current_program;
  l.program = key;
  const std::string root = key.substr(0, key.find_first_of(".-:"));
  l.program_param = fn_ && root != "self" && fn_->params.count(root);  // a method's self: a member
  l.function = fn_ ? fn_->name : "";
  const std::string prefix = "parameter '";
  if (fn_ && l.name.state == HostName::State::Passthrough && l.name.from.rfind(prefix, 0) == 0) {
    const std::string param =
        l.name.from.substr(prefix.size(), l.name.from.size() - prefix.size() - 1);
    const auto& list = fn_->param_list;
    const auto at = std::find(list.begin(), list.end(), param);
    if (at != list.end()) l.param = static_cast<int>(at - list.begin());
  }
}

void Scanner::leave_function() {
  if (!fn_->created_program.empty() && !fn_->shader_paths.empty()) {
    out_.programs.push_back({fn_->created_program, fn_->name, fn_->shader_paths, fn_->first_path});
  }
  record_wrapper();
  fn_.reset();
}

void Scanner::record_wrapper() {
  const Function& f = *fn_;
  for (size_t k = f.first_lookup; k < out_.lookups.size(); ++k) {
    const Lookup& l = out_.lookups[k];
    if (l.kind != LookupKind::Uniform || l.name.state != HostName::State::Passthrough ||
        l.param < 0 || l.function != f.name)
      continue;
    WrapperDef w;
    w.name = f.name.substr(f.name.rfind(':') == std::string::npos ? 0 : f.name.rfind(':') + 1);
    w.name_param = l.param;
    const auto& list = f.param_list;
    if (l.program_param) {
      const auto at =
          std::find(list.begin(), list.end(), l.program.substr(0, l.program.find_first_of(".-:")));
      if (at != list.end()) w.program_param = static_cast<int>(at - list.begin());
    }
    for (size_t p = static_cast<size_t>(l.param) + 1; p < list.size() && w.value_param < 0; ++p) {
      if (static_cast<int>(p) == w.program_param) continue;
      w.value_param = static_cast<int>(p);
      w.value_type = f.param_types[p];
    }
    w.arity = static_cast<int>(list.size());
    for (size_t s = f.first_set; s < out_.sets.size() && !w.setter; ++s)
      if (out_.sets[s].lookup == static_cast<int>(k)) w.setter = out_.sets[s].setter;
    w.where = f.where;
    out_.wrappers.push_back(std::move(w));
    return;
  }
}

std::optional<GlSetter> Scanner::wrapper_setter(const std::string& name,
                                                const std::vector<Range>& args) {
  std::vector<const WrapperDef*> all, fit;
  for (auto [it, end] = wrappers_.equal_range(name); it != end; ++it) all.push_back(it->second);
  for (const auto* w : all)
    if (w->arity == static_cast<int>(args.size())) fit.push_back(w);
  if (fit.empty()) fit = all;
  if (fit.size() > 1 && fit.front()->value_param >= 0 &&
      static_cast<size_t>(fit.front()->value_param) < args.size()) {
    const std::string type =
        type_of(args[static_cast<size_t>(fit.front()->value_param)], args.front().first);
    std::vector<const WrapperDef*> typed;
    for (const auto* w : fit)
      if (!type.empty() && w->value_type == type) typed.push_back(w);
    if (!typed.empty()) fit = typed;
  }
  std::optional<GlSetter> out;
  for (const auto* w : fit) {
    if (!w->setter) continue;
    if (out && (out->base != w->setter->base || out->components != w->setter->components ||
                out->rows != w->setter->rows))
      return std::nullopt;  // overloads fiatlux cannot tell apart: no type check
    out = w->setter;
  }
  return out;
}

std::string Scanner::type_of(Range r, size_t before) const {
  if (r.second == r.first + 1) {
    const Token& t = ts_.at(r.first);
    if (t.kind == TokenKind::Number) {
      const std::string lower = to_lower(t.text);
      const bool hex = lower.rfind("0x", 0) == 0;
      return !hex && lower.find_first_of(".ef") != std::string::npos ? "float" : "int";
    }
    if (t.is_ident("true") || t.is_ident("false")) return "bool";
    if (t.kind != TokenKind::Identifier) return "";
    // Its declaration before the call: `const glm::vec3& lightPos`, `float shininess = 32.0f;`.
    for (size_t k = before; k-- > 0 && before - k < 4000;) {
      if (!ts_.ident(k, t.text)) continue;
      std::vector<std::string> words;
      for (size_t w = k; w-- > 0;) {
        if (ts_.ident(w)) {
          words.insert(words.begin(), ts_.at(w).text);
        } else if (!ts_.punct(w, "::") && !ts_.punct(w, "&") && !ts_.punct(w, "*") &&
                   !ts_.punct(w, "&&")) {
          break;
        }
      }
      if (!words.empty() && !one_of(words.back(), kNotTypes)) return simple_type(words);
    }
    return "";
  }
  if (ts_.punct(r.second - 1, ")") || ts_.punct(r.second - 1, "}")) {
    const size_t open = ts_.partner(r.second - 1);
    if (open > r.first && open < r.second && ts_.ident(open - 1))
      return simple_type({ts_.at(open - 1).text});  // glm::vec3(...), vec3{...}
  }
  return "";
}

}  // namespace detail

std::string simple_type(const std::vector<std::string>& words) {
  static const std::set<std::string> skip = {"const",  "volatile", "std",  "glm",    "struct",
                                             "class",  "typename", "mut",  "dyn",    "impl",
                                             "signed", "static",   "auto", "inline", "constexpr"};
  std::string last;
  for (const auto& w : words)
    if (!skip.count(w)) last = w;
  const std::string t = to_lower(last);
  static const std::map<std::string, std::string> same = {
      {"float", "float"},   {"double", "float"},       {"glfloat", "float"}, {"gldouble", "float"},
      {"f32", "float"},     {"f64", "float"},          {"number", "float"},  {"int", "int"},
      {"long", "int"},      {"short", "int"},          {"glint", "int"},     {"gluint", "int"},
      {"unsigned", "int"},  {"uint", "int"},           {"i32", "int"},       {"u32", "int"},
      {"size_t", "int"},    {"glsizei", "int"},        {"bool", "bool"},     {"glboolean", "bool"},
      {"string", "string"}, {"string_view", "string"}, {"char", "string"},   {"str", "string"},
      {"qstring", "string"}};
  if (auto it = same.find(t); it != same.end()) return it->second;
  const size_t digit = t.find_first_of("234");
  if (digit != std::string::npos && (t.rfind("vec", 0) == 0 || t.rfind("vector", 0) == 0))
    return "vec" + std::string(1, t[digit]);
  if (digit != std::string::npos && (t.rfind("mat", 0) == 0 || t.rfind("matrix", 0) == 0))
    return "mat" + std::string(1, t[digit]);
  return t;
}

std::vector<HostScan> scan_project(const std::vector<SourceFile>& files, ScanOptions options) {
  std::map<std::string, size_t> known;  // a definition's place → its index in options.wrappers
  std::vector<HostScan> scans;
  for (int round = 0; round < 4; ++round) {
    scans.clear();
    for (const auto& f : files) scans.push_back(scan_host(f, options));
    bool grew = false;
    for (const auto& scan : scans) {
      for (const auto& w : scan.wrappers) {
        const std::string at = w.where.file + ":" + std::to_string(w.where.line) + ":" +
                               std::to_string(w.where.column);
        auto [it, fresh] = known.emplace(at, options.wrappers.size());
        if (fresh) {
          options.wrappers.push_back(w);
          grew = true;
        } else if (!options.wrappers[it->second].setter && w.setter) {
          options.wrappers[it->second].setter = w.setter;  // its inner wrapper is known now
          grew = true;
        }
      }
    }
    if (!grew) break;
  }
  return scans;
}

}  // namespace fiatlux::hostlint
