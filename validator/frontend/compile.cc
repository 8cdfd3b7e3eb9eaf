#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <cctype>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <vector>

#include "common/rule_ids.h"
#include "frontend/frontend.h"
#include "frontend/info_log.h"
#include "frontend/internal/reflect.h"

namespace fiatlux::frontend {
namespace {

// The GLSL preprocessor's budget, checked before glslang sees the text (docs/LIMITS.md): glslang
// expands macros without a bound, so an 800-byte shader of 40 doubling #defines would grow to
// 2^40 tokens (gigabytes, minutes). Tokens a file's macros may expand to, over all their uses,
// and how deeply macros may call macros.
constexpr uint64_t kMaxMacroExpansionTokens = uint64_t{1} << 18;  // 262144
constexpr int kMaxMacroDepth = 64;

struct PpToken {
  std::string text;
  int line = 0, column = 0;
  bool ident = false;
};

struct Macro {
  bool function_like = false;
  std::vector<std::string> params;
  std::vector<PpToken> body;
};

// A pre-scan that measures, without expanding anything, how many tokens each use of a macro
// becomes: object-like macros and function-like calls are measured once per (macro, argument
// sizes) and memoised, so the scan is linear in the text even when the expansion is not.
// It ignores what only changes an expansion's size a little (# and ##, rescanning into the
// tokens after a call): it is a budget, not a preprocessor.
class MacroBudget {
 public:
  explicit MacroBudget(const SourceFile& file) : file_(file) {}

  std::optional<Diagnostic> run() {
    const std::string& t = file_.text;
    int line = 1;
    size_t i = 0;
    while (i < t.size() && !over_) {
      // One logical line (backslash-newline joins), comments dropped.
      std::vector<PpToken> toks;
      bool directive = false, seen = false;
      while (i < t.size()) {
        const char c = t[i];
        if (c == '\\' && i + 1 < t.size() && t[i + 1] == '\n') {
          i += 2;
          ++line;
          col_base_ = i;
          continue;
        }
        if (c == '\n') {
          ++i;
          ++line;
          col_base_ = i;
          break;
        }
        if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
          while (i < t.size() && t[i] != '\n') ++i;
          continue;
        }
        if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
          i += 2;
          while (i + 1 < t.size() && !(t[i] == '*' && t[i + 1] == '/')) {
            if (t[i] == '\n') {
              ++line;
              col_base_ = i + 1;
            }
            ++i;
          }
          i = std::min(t.size(), i + 2);
          continue;
        }
        if (std::isspace(static_cast<unsigned char>(c))) {
          ++i;
          continue;
        }
        PpToken tok;
        tok.line = line;
        tok.column = static_cast<int>(i - col_base_) + 1;
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
          size_t e = i;
          while (e < t.size() && (std::isalnum(static_cast<unsigned char>(t[e])) || t[e] == '_'))
            ++e;
          tok.text = t.substr(i, e - i);
          tok.ident = true;
          i = e;
        } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
          size_t e = i + 1;
          while (e < t.size() && (std::isalnum(static_cast<unsigned char>(t[e])) || t[e] == '.'))
            ++e;
          tok.text = t.substr(i, e - i);
          i = e;
        } else {
          tok.text = std::string(1, c);
          ++i;
        }
        if (!seen && tok.text == "#") directive = true;
        seen = true;
        toks.push_back(std::move(tok));
      }
      if (directive) this->directive(toks);
      else use(toks, 0, toks.size());
    }
    return error_;
  }

 private:
  void directive(const std::vector<PpToken>& toks) {
    if (toks.size() < 2 || !toks[1].ident) return;
    const std::string& name = toks[1].text;
    if (name == "if" || name == "elif") return use(toks, 2, toks.size());
    if (toks.size() < 3 || !toks[2].ident) return;
    if (name == "undef") {
      macros_.erase(toks[2].text);
      memo_.clear();
      return;
    }
    if (name != "define") return;
    Macro m;
    size_t b = 3;
    // Function-like: "(" right after the name, no space between.
    if (b < toks.size() && toks[b].text == "(" && toks[b].line == toks[2].line &&
        toks[b].column == toks[2].column + static_cast<int>(toks[2].text.size())) {
      m.function_like = true;
      for (++b; b < toks.size() && toks[b].text != ")"; ++b)
        if (toks[b].ident) m.params.push_back(toks[b].text);
      ++b;
    }
    for (; b < toks.size(); ++b) m.body.push_back(toks[b]);
    macros_[toks[2].text] = std::move(m);
    memo_.clear();
  }

  // Tokens of ordinary text: every macro use in it counts against the budget.
  void use(const std::vector<PpToken>& toks, size_t b, size_t e) {
    if (macros_.empty()) return;
    measure(toks, b, e, {}, 0, &toks);
  }

  static uint64_t add(uint64_t a, uint64_t b) {
    return std::min<uint64_t>(a + b, kMaxMacroExpansionTokens + 1);
  }

  // The end of the parenthesised argument list opening at `open`, and the arguments' ranges.
  static size_t arguments(const std::vector<PpToken>& t, size_t open, size_t e,
                          std::vector<std::pair<size_t, size_t>>& args) {
    int depth = 0;
    size_t start = open + 1;
    for (size_t k = open; k < e; ++k) {
      if (t[k].text == "(") {
        ++depth;
      } else if (t[k].text == ")") {
        if (--depth == 0) {
          args.emplace_back(start, k);
          return k + 1;
        }
      } else if (t[k].text == "," && depth == 1) {
        args.emplace_back(start, k);
        start = k + 1;
      }
    }
    return std::string::npos;
  }

  // How many tokens t[b, e) becomes. `bound`: the sizes of the enclosing macro's parameters.
  // `top` is the source line being scanned (for the position of an error), else null.
  uint64_t measure(const std::vector<PpToken>& t, size_t b, size_t e,
                   const std::map<std::string, uint64_t>& bound, int depth,
                   const std::vector<PpToken>* top) {
    uint64_t total = 0;
    for (size_t k = b; k < e && !over_; ++k) {
      const PpToken& tok = t[k];
      if (top) use_at_ = &tok;
      if (!tok.ident) {
        total = add(total, 1);
        continue;
      }
      if (auto p = bound.find(tok.text); p != bound.end()) {
        total = add(total, p->second);
        continue;
      }
      auto m = macros_.find(tok.text);
      if (m == macros_.end() || active_.count(tok.text)) {
        total = add(total, 1);
        continue;
      }
      if (depth + 1 > kMaxMacroDepth) {
        fail("macros nest more than " + std::to_string(kMaxMacroDepth) + " deep (at '" + tok.text +
             "')");
        return total;
      }
      std::string key = tok.text;
      std::map<std::string, uint64_t> args;
      if (m->second.function_like) {
        if (k + 1 >= e || t[k + 1].text != "(") {  // the name alone is not a call
          total = add(total, 1);
          continue;
        }
        std::vector<std::pair<size_t, size_t>> ranges;
        const size_t after = arguments(t, k + 1, e, ranges);
        if (after == std::string::npos) {
          total = add(total, 1);
          continue;
        }
        for (size_t a = 0; a < ranges.size(); ++a) {
          const uint64_t size =
              measure(t, ranges[a].first, ranges[a].second, bound, depth, nullptr);
          if (a < m->second.params.size()) args[m->second.params[a]] = size;
          key += "\x01" + std::to_string(size);
        }
        k = after - 1;
      }
      uint64_t size;
      if (auto hit = memo_.find(key); hit != memo_.end()) {
        size = hit->second;
      } else {
        active_.insert(tok.text);
        size = measure(m->second.body, 0, m->second.body.size(), args, depth + 1, nullptr);
        active_.erase(tok.text);
        memo_[key] = size;
      }
      total = add(total, size);
      if (top) {
        spent_ = add(spent_, size);
        if (spent_ > kMaxMacroExpansionTokens) {
          fail("the macros expand to more than " + std::to_string(kMaxMacroExpansionTokens) +
               " tokens (at '" + tok.text + "')");
          return total;
        }
      }
    }
    return total;
  }

  void fail(const std::string& what) {
    if (over_) return;
    over_ = true;
    Diagnostic d;
    d.severity = rules::kCompileError.severity;
    d.rule = rules::kCompileError.id;
    d.where = Location{file_.path, use_at_ ? use_at_->line : 1, use_at_ ? use_at_->column : 1};
    d.message = what + ": over fiatlux's preprocessor budget, so the shader is not compiled";
    d.hint =
        "a macro that uses another twice doubles with every level: write the expression "
        "out, or use a function (docs/LIMITS.md)";
    error_ = std::move(d);
  }

  const SourceFile& file_;
  size_t col_base_ = 0;
  std::map<std::string, Macro> macros_;
  std::map<std::string, uint64_t> memo_;
  std::set<std::string> active_;
  uint64_t spent_ = 0;
  bool over_ = false;
  const PpToken* use_at_ = nullptr;
  std::optional<Diagnostic> error_;
};

void init_glslang_once() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::unique_ptr<glslang::TShader> compile_stage(const SourceFile& file, EShLanguage lang, bool& ok,
                                                DiagnosticSink& sink) {
  auto shader = std::make_unique<glslang::TShader>(lang);
  if (auto over = MacroBudget(file).run()) {
    sink.report(std::move(*over));
    ok = false;
    return shader;  // never parsed: no intermediate
  }
  const char* text = file.text.c_str();
  const int length = static_cast<int>(file.text.size());
  const char* name = file.path.c_str();
  shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
  // The host's defines, as glslangValidator -D gives them: a preamble after the #version line,
  // which leaves every line of the file at its number.
  const std::string preamble = define_lines(file);
  if (!preamble.empty()) shader->setPreamble(preamble.c_str());
  // Plain desktop GLSL as a GL driver sees it: no client API, no SPIR-V target. (With
  // EShClientOpenGL glslang demands Vulkan-style layouts on every uniform.)
  shader->setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientNone, 0);
  shader->setEnvClient(glslang::EShClientNone, glslang::EShTargetClientVersion(0));
  shader->setEnvTarget(glslang::EShTargetNone, glslang::EShTargetLanguageVersion(0));
  ok = shader->parse(GetDefaultResources(), 110, false, EShMsgDefault);
  remap_info_log(shader->getInfoLog(), file, rules::kCompileError, rules::kCompileWarning, sink);
  return shader;
}

}  // namespace

const char* stage_name(Stage s) { return s == Stage::Vertex ? "vertex" : "fragment"; }

std::string TypeInfo::str() const {
  if (array_size > 0) return name + "[" + std::to_string(array_size) + "]";
  if (array_size < 0) return name + "[]";
  return name;
}

const DeclaredUniform* Reflection::uniform(const std::string& n) const {
  for (const auto& u : uniforms)
    if (u.name == n) return &u;
  return nullptr;
}

const InterfaceVar* Reflection::attribute(const std::string& n) const {
  for (const auto& a : attributes)
    if (a.name == n) return &a;
  return nullptr;
}

CompileResult compile(const SourceFile& vertex, const SourceFile& fragment, DiagnosticSink& sink) {
  init_glslang_once();
  CompileResult result;
  auto vs = compile_stage(vertex, EShLangVertex, result.vertex_ok, sink);
  auto fs = compile_stage(fragment, EShLangFragment, result.fragment_ok, sink);

  auto version = find_version(vertex);
  result.reflection.version = version.number > 0 ? version.number : 110;
  result.reflection.version_given = version.number != 0;
  result.reflection.profile = version.profile;
  result.reflection.version_where = version.where;

  if (result.vertex_ok && vs->getIntermediate())
    reflect_stage(*vs->getIntermediate(), Stage::Vertex, vertex, result.reflection);
  if (result.fragment_ok && fs->getIntermediate())
    reflect_stage(*fs->getIntermediate(), Stage::Fragment, fragment, result.reflection);
  if (!result.vertex_ok || !result.fragment_ok) return result;

  glslang::TProgram program;
  program.addShader(vs.get());
  program.addShader(fs.get());
  result.linked = program.link(EShMsgDefault);
  // Link messages name no line; file them under the fragment shader, the consumer of the
  // interface, unless the message names the vertex stage.
  std::string log = program.getInfoLog();
  const bool vertex_msg =
      log.find("vertex") != std::string::npos && log.find("fragment") == std::string::npos;
  remap_info_log(log, vertex_msg ? vertex : fragment, rules::kLinkError, rules::kLinkWarning, sink);
  if (!result.linked) return result;
  // Reflect every uniform of every stage as used only by the stages that really use it.
  if (program.buildReflection(EShReflectionAllBlockVariables | EShReflectionBasicArraySuffix))
    mark_live_uniforms(program, result.reflection);
  return result;
}

}  // namespace fiatlux::frontend
