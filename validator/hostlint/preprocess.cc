#include "hostlint/internal/preprocess.h"

#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace fiatlux::hostlint {
namespace {

// One #if ... #endif group.
struct Group {
  bool parent_active = true;
  bool active = true;  // the current branch's code is kept
  bool known = true;   // every condition so far could be evaluated
  bool taken = false;  // a known-true branch has been seen
};

class Preprocessor {
 public:
  explicit Preprocessor(const std::vector<Token>& in) : in_(in) {}

  std::optional<Token> over_budget;

  std::vector<Token> run() {
    for (size_t i = 0; i < in_.size();) {
      const Token& t = in_[i];
      if (t.is_punct("#") && t.starts_line) {
        size_t end = i + 1;
        while (end < in_.size() && in_[end].logical_line == t.logical_line) ++end;
        directive(i + 1, end);
        i = end;
        continue;
      }
      if (active()) emit(t, t, 0);
      ++i;
    }
    return std::move(out_);
  }

 private:
  bool active() const { return groups_.empty() || groups_.back().active; }

  // Appends `t`, expanding it if it names an object-like macro; `use` is where it appears.
  void emit(const Token& t, const Token& use, int depth) {
    auto it = t.kind == TokenKind::Identifier ? macros_.find(t.text) : macros_.end();
    if (it != macros_.end() && !expanding_.count(t.text) && !over_budget &&
        (depth > kMaxHostMacroDepth || expanded_ + it->second.size() > kMaxHostExpansionTokens)) {
      over_budget = use;  // from here on nothing is expanded
      over_budget->text = t.text;
    }
    if (it == macros_.end() || expanding_.count(t.text) || over_budget) {
      Token copy = t;
      if (depth > 0) {
        copy.line = use.line;
        copy.column = use.column;
        copy.logical_line = use.logical_line;
        copy.starts_line = false;
      }
      out_.push_back(std::move(copy));
      return;
    }
    expanding_.insert(t.text);
    expanded_ += it->second.size();
    const std::vector<Token> body = it->second;  // a copy: the table may not change, but be safe
    for (const auto& b : body) emit(b, use, depth + 1);
    expanding_.erase(t.text);
  }

  // 1 or 0 when the condition is certain, nothing when it depends on the build.
  std::optional<bool> evaluate(size_t b, size_t e) const {
    bool negate = false;
    if (b < e && in_[b].is_punct("!")) {
      negate = true;
      ++b;
    }
    std::optional<bool> v;
    if (e - b == 1 && in_[b].kind == TokenKind::Number) {
      char* end = nullptr;
      const unsigned long long n = std::strtoull(in_[b].text.c_str(), &end, 0);
      if (end && (*end == '\0' || *end == 'u' || *end == 'U' || *end == 'l' || *end == 'L'))
        v = n != 0;
    } else if (e - b == 1 && in_[b].kind == TokenKind::Identifier) {
      const auto& id = in_[b].text;
      if (id == "true" || id == "false") {
        v = id == "true";
      } else if (auto m = macros_.find(id); m != macros_.end() && m->second.size() == 1 &&
                                            m->second[0].kind == TokenKind::Number) {
        v = m->second[0].text != "0";
      }
    } else if (b < e && in_[b].is_ident("defined")) {
      size_t n = b + 1;
      if (n < e && in_[n].is_punct("(")) ++n;
      if (n < e && macros_.count(in_[n].text)) v = true;  // defined here; undefined: unknown
    }
    if (v && negate) v = !*v;
    return v;
  }

  void open(std::optional<bool> cond) {
    Group g;
    g.parent_active = active();
    if (!g.parent_active) {
      g.active = false;
      g.taken = true;
    } else if (cond) {
      g.active = *cond;
      g.taken = *cond;
    } else {
      g.known = false;
    }
    groups_.push_back(g);
  }

  void elif (std::optional<bool> cond) {
    if (groups_.empty()) return;
    Group& g = groups_.back();
    if (!g.parent_active) return;
    if (g.known && g.taken) {
      g.active = false;
    } else if (g.known) {
      g.active = cond.value_or(true);
      g.taken = cond.value_or(false);
      g.known = cond.has_value();
    } else {
      g.active = cond.value_or(true);  // an earlier branch is uncertain: keep this one unless off
    }
  }

  void directive(size_t b, size_t e) {
    if (b >= e || in_[b].kind != TokenKind::Identifier) return;  // "#", "# 12 file"
    const std::string& name = in_[b].text;
    if (name == "if") return open(evaluate(b + 1, e));
    if (name == "ifdef" || name == "ifndef") {
      std::optional<bool> defined;
      if (b + 1 < e && macros_.count(in_[b + 1].text)) defined = true;
      if (name == "ifndef" && defined) defined = false;
      return open(defined);
    }
    if (name == "elif") return elif (evaluate(b + 1, e));
    if (name == "elifdef" || name == "elifndef") return elif (std::nullopt);
    if (name == "else") return elif (std::optional<bool>(true));
    if (name == "endif") {
      if (!groups_.empty()) groups_.pop_back();
      return;
    }
    if (!active() || b + 1 >= e || in_[b + 1].kind != TokenKind::Identifier) return;
    const Token& macro = in_[b + 1];
    if (name == "undef") {
      macros_.erase(macro.text);
    } else if (name == "define") {
      const bool function_like =
          b + 2 < e && in_[b + 2].is_punct("(") && in_[b + 2].line == macro.line &&
          in_[b + 2].column == macro.column + static_cast<int>(macro.text.size());
      if (function_like) {
        macros_.erase(macro.text);  // not expanded; an earlier object-like one no longer applies
      } else {
        macros_[macro.text] = std::vector<Token>(in_.begin() + static_cast<std::ptrdiff_t>(b + 2),
                                                 in_.begin() + static_cast<std::ptrdiff_t>(e));
      }
    }
  }

  const std::vector<Token>& in_;
  std::vector<Token> out_;
  std::vector<Group> groups_;
  std::map<std::string, std::vector<Token>> macros_;
  std::set<std::string> expanding_;
  size_t expanded_ = 0;  // tokens taken from macro bodies so far
};

}  // namespace

Preprocessed preprocess_file(const std::vector<Token>& tokens) {
  Preprocessor p(tokens);
  Preprocessed out;
  out.tokens = p.run();
  out.over_budget = p.over_budget;
  return out;
}

std::vector<Token> preprocess(const std::vector<Token>& tokens) {
  return preprocess_file(tokens).tokens;
}

}  // namespace fiatlux::hostlint
