// The scanner's class, shared by scanner.cc (structure: functions, scopes, loops) and
// scanner_calls.cc (calls, lookups, assignments). Internal to the hostlint library.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "hostlint/internal/preprocess.h"
#include "hostlint/internal/scanner.h"

namespace fiatlux::hostlint::detail {

constexpr size_t npos = static_cast<size_t>(-1);

template <size_t N>
bool one_of(const std::string& s, const std::array<std::string_view, N>& list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

struct Function {
  std::string name;
  std::set<std::string> params;
  std::vector<std::string> param_list;   // in order: the function's own, not a lambda's
  std::vector<std::string> param_types;  // simple_type of each
  size_t first_lookup = 0;               // out_.lookups and out_.sets made in its body start here
  size_t first_set = 0;
  std::string current_program;            // the last glUseProgram(x) / x.use()
  std::string created_program;            // x of x = glCreateProgram()
  std::vector<std::string> shader_paths;  // every shader file named in its body
  Location first_path;
  Location where;                           // its name
  std::map<std::string, StrValue> strings;  // string variables
  std::map<std::string, int> locations;     // location variables → Lookup
  std::set<std::string> assigned;           // every variable assigned here, to anything
  int frame = -1;
};

struct Scope {
  bool function_body = false;
  int frame = -1;
  std::string class_name;  // a class or struct body
};

struct LookupSpec {
  LookupKind kind;
  int arg;  // the name's argument; -1: the first string argument (wrappers)
  bool gl;
  const WrapperDef* wrapper = nullptr;  // a wrapper found by its body (its first overload)
};

bool is_shader_path(const std::string& s);

// A file's tokens: C++ preprocessed (#define, #if 0), another language as lexer.h reads it.
inline Preprocessed host_tokens(const SourceFile& f) {
  const HostLanguage lang = language_of(f.path);
  if (lang == HostLanguage::Cpp) return preprocess_file(tokenize(f.text));
  return Preprocessed{tokenize_script(lang, f.text), std::nullopt};
}
class Scanner : public NameEnv {
 public:
  Scanner(const SourceFile& f, const ScanOptions& o) : Scanner(f, o, host_tokens(f)) {}
  Scanner(const SourceFile& f, const ScanOptions& o, Preprocessed pre)
      : ts_(f.path, std::move(pre.tokens)), opts_(o) {
    for (const auto& w : o.wrappers) wrappers_.emplace(w.name, &w);
    if (pre.over_budget) {
      out_.over_budget = Location{f.path, pre.over_budget->line, pre.over_budget->column};
      out_.over_budget_macro = pre.over_budget->text;
    }
  }

  HostScan run();
  const StrValue* string_var(const std::string& key) const override {
    if (fn_) {
      if (auto it = fn_->strings.find(key); it != fn_->strings.end()) return &it->second;
      if (fn_->params.count(key)) return nullptr;
    }
    auto it = file_strings_.find(key);
    return it == file_strings_.end() ? nullptr : &it->second;
  }
  bool is_param(const std::string& key) const override { return fn_ && fn_->params.count(key); }

 private:
  std::map<std::string, StrValue>& strings() { return fn_ ? fn_->strings : file_strings_; }
  std::map<std::string, int>& locations() { return fn_ ? fn_->locations : file_locations_; }
  int current_frame() const { return scopes_.empty() ? -1 : scopes_.back().frame; }

  size_t step(size_t i);
  void identifier(size_t i);
  void store_string(const std::string& key, const StrValue& v);
  // Where the body of a function defined at i begins, or npos when i does not define one.
  size_t function_body(size_t i) const;
  void add_params(size_t open, Function& f, bool own) const;
  void enter_function(size_t i);
  void leave_function();
  // A shader file's path at i: the program its call builds (scanner_programs.cc).
  void program_path(size_t i);
  // The variable a call whose callee starts at `callee` is assigned to or declares, or "".
  std::string assigned_key(size_t callee, size_t open) const;
  // The first token of the callee chain (`std::make_unique<Shader>`, `new Shader`) ending at c.
  size_t callee_start(size_t c) const;
  std::string receiver(size_t i) const;  // `lit` of `lit.setVec3(`, or ""
  void program_call(size_t i);           // glUseProgram, x.use(), glCreateProgram
  void set_program(Lookup& l, size_t i, const LookupSpec& spec, const std::vector<Range>& args);
  // The setter of a found wrapper's overload that fits the call's value argument.
  std::optional<GlSetter> wrapper_setter(const std::string& name, const std::vector<Range>& args);
  std::string type_of(Range r, size_t before) const;  // an argument's type, simplified, or ""
  void record_wrapper();
  void open_brace(size_t i);
  // A call in the braces at `open` that draws or ends a frame, or "".
  std::string frame_call_in(size_t open) const;
  bool is_call_site(size_t i) const;
  std::optional<LookupSpec> lookup_spec(const std::string& id) const;
  // The Lookup made by the call at i (made once), or -1 when i is not a lookup call.
  int lookup_for(size_t i);
  // A lookup call whose value is the whole of r (casts and parentheses aside), or npos.
  size_t lookup_call_in(Range r) const;
  void call(size_t i);
  void gl_set(size_t i, const GlSetter& g, bool program_form);
  // snprintf(buf, n, "pointLights[%d].pos", i), strcpy(buf, "..."), strcat(buf, "..."): a string
  // variable filled by a C call.
  void copy_into(size_t i);
  void assignment(size_t i);
  TokenStream ts_;
  const ScanOptions& opts_;
  HostScan out_;
  std::optional<Function> fn_;
  std::vector<Scope> scopes_;
  size_t body_ = npos;                    // the { of the function being entered
  std::map<size_t, size_t> loop_bodies_;  // a loop body's { → its for / while / do
  std::map<size_t, int> lookup_at_;       // a lookup call's token → its Lookup
  std::map<size_t, size_t> build_at_;     // a call's ( → its ProgramBuild (npos: not one)
  std::set<std::string> literals_;
  std::multimap<std::string, const WrapperDef*> wrappers_;  // opts_.wrappers by name
  std::map<std::string, StrValue> file_strings_;
  std::map<std::string, int> file_locations_;
  std::map<std::string, std::vector<int>> all_locations_;  // every function's, for members
  std::vector<std::pair<size_t, std::string>> pending_;    // sets whose location is a member
};

}  // namespace fiatlux::hostlint::detail
