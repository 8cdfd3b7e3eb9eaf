// Reads a fragment shader's statements for the conventions names cannot tell (source_hints.h).
#include "draft/internal/source_hints.h"

#include "draft/internal/expression.h"

#include <algorithm>
#include <cctype>
#include <memory>
#include <set>

namespace fiatlux::draft {
namespace {

bool in(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Scan {
 public:
  Scan(const HintNames& names, SourceHints& out) : n_(names), out_(out) {}

  bool is_atten(const Node& l) const {
    if (l.comps.size() >= 2 && in(n_.attenuation, l.comps.back())) return true;
    return l.comps.size() == 1 &&
           (atten_vars_.count(l.comps[0]) || lower(l.comps[0]).find("atten") != std::string::npos);
  }
  bool is_cone(const Node& l) const {
    if (l.comps.size() >= 2 && in(n_.cone, l.comps.back())) return true;
    return l.comps.size() == 1 && cone_vars_.count(l.comps[0]);
  }
  bool is_ambient(const Node& l) const {
    if (l.comps.size() >= 2) return in(n_.ambient, l.comps.back());
    return in(n_.ambient, l.comps[0]) || ambient_vars_.count(l.comps[0]) ||
           lower(l.comps[0]).find("ambient") != std::string::npos;
  }
  template <typename Pred>
  bool mentions(const Node& n, Pred pred) const {
    if (n.kind == Node::Leaf) return pred(n);
    for (const auto& k : n.kids)
      if (mentions(*k, pred)) return true;
    return false;
  }
  // The same, but not through a user function's arguments (what it returns is not its input).
  template <typename Pred>
  bool carries(const Node& n, Pred pred) const {
    if (n.kind == Node::Leaf) return pred(n);
    if (n.kind == Node::Call && !passes_through(n.comps[0])) return false;
    for (const auto& k : n.kids)
      if (carries(*k, pred)) return true;
    return false;
  }
  static bool passes_through(const std::string& f) {
    static const std::set<std::string> fs = {"vec3", "vec4", "max", "min", "clamp", "?:", "mix"};
    return fs.count(f) > 0;
  }
  static bool has_call(const Node& n, const std::string& f) {
    if (n.kind == Node::Call && n.comps[0] == f) return true;
    for (const auto& k : n.kids)
      if (has_call(*k, f)) return true;
    return false;
  }

  // Walks an expression that contributes to the colour: ambient leaves under a product with an
  // attenuation or a spot factor; the directional light's sign; the cutoff's context.
  void visit(const Node& n, bool by_atten, bool by_cone, bool negated,
             const std::string& cutoff_ctx) {
    switch (n.kind) {
      case Node::Leaf: leaf(n, by_atten, by_cone, negated, cutoff_ctx); return;
      case Node::Num: return;
      case Node::Neg: visit(*n.kids[0], by_atten, by_cone, true, cutoff_ctx); return;
      case Node::Call: {
        const std::string& f = n.comps[0];
        const bool through = passes_through(f);
        std::string ctx = cutoff_ctx;
        if (f == "radians") ctx = "degrees";
        else if ((f == "cos" || f == "acos") && ctx.empty()) ctx = "radians";
        for (const auto& k : n.kids)
          visit(*k, through && by_atten, through && by_cone, f == "normalize" && negated, ctx);
        if (f == "dot")
          for (const auto& k : n.kids)
            if ((k->kind == Node::Leaf && k->comps.size() == 1 && half_vars_.count(k->comps[0])) ||
                is_half(*k))
              note_blinn(true, n.line, "dot() of a half vector");
        if (f == "reflect") note_blinn(false, n.line, "reflect()");
        return;
      }
      case Node::Bin: {
        const Node& a = *n.kids[0];
        const Node& b = *n.kids[1];
        if (n.op == "*" || n.op == "/") {
          const auto att = [&](const Node& l) { return is_atten(l); };
          const auto cone = [&](const Node& l) { return is_cone(l); };
          visit(a, by_atten || carries(b, att), by_cone || carries(b, cone), false, cutoff_ctx);
          visit(b, by_atten || carries(a, att), by_cone || carries(a, cone), false, cutoff_ctx);
          return;
        }
        if (n.op == "<" || n.op == ">" || n.op == "<=" || n.op == ">=") {
          auto side_ctx = [&](const Node& other) -> std::string {
            if (has_call(other, "degrees")) return "degrees";
            if (has_call(other, "acos")) return "radians";
            return cutoff_ctx;
          };
          visit(a, by_atten, by_cone, false, side_ctx(b));
          visit(b, by_atten, by_cone, false, side_ctx(a));
          return;
        }
        visit(a, by_atten, by_cone, false, cutoff_ctx);
        visit(b, by_atten, by_cone, false, cutoff_ctx);
        return;
      }
      case Node::Other: return;
    }
  }
  static bool is_half(const Node& n) {
    return n.kind == Node::Call && n.comps[0] == "normalize" && n.kids.size() == 1 &&
           n.kids[0]->kind == Node::Bin && n.kids[0]->op == "+";
  }

  void leaf(const Node& l, bool by_atten, bool by_cone, bool negated,
            const std::string& cutoff_ctx) {
    if (is_ambient(l)) {
      saw_ambient_ = true;
      if (by_atten && !ambient_att_line_) ambient_att_line_ = l.line;
      if ((by_cone || guard_depth_ > 0) && !ambient_cone_line_) ambient_cone_line_ = l.line;
    }
    if (is_atten(l)) saw_atten_ = true;
    if (is_cone(l)) saw_cone_ = true;
    if (!n_.direction.empty() && l.comps.size() >= 2 && l.comps.back() == n_.direction &&
        !in(n_.other_lights, l.comps[0])) {
      auto& bucket = l.comps[0] == n_.directional ? dir_named_ : dir_other_;
      bucket.push_back({negated, l.line});
    }
    if (l.comps.size() >= 2 && in(n_.cutoff, l.comps.back()))
      cutoff_uses_.push_back({cutoff_ctx.empty() ? "cosine" : cutoff_ctx, l.line});
  }
  void note_blinn(bool blinn, int line, const std::string& what) {
    if (blinn && !blinn_line_) blinn_line_ = line, blinn_what_ = what;
    if (!blinn && !reflect_line_) reflect_line_ = line;
  }

  // One statement: tokens [b, e).
  void statement(const std::vector<Token>& t, size_t b, size_t e, bool guarded) {
    if (b >= e) return;
    guard_depth_ += guarded;
    size_t start = b;
    if (t[b].text == "return") start = b + 1;
    // An assignment: the last top-level '=' (or compound) before the expression.
    size_t op = e;
    int depth = 0;
    for (size_t i = start; i < e; ++i) {
      const std::string& s = t[i].text;
      if (s == "(" || s == "[") ++depth;
      if (s == ")" || s == "]") --depth;
      if (depth == 0 && (s == "=" || s == "+=" || s == "-=" || s == "*=" || s == "/=")) {
        op = i;
        break;
      }
    }
    std::string lhs;
    if (op != e) {
      for (size_t i = op; i > start; --i)
        if (t[i - 1].ident) {
          // "x.y = ..." assigns a member: the name is the first of the path.
          size_t k = i - 1;
          while (k >= start + 2 && t[k - 1].text == "." && t[k - 2].ident) k -= 2;
          lhs = t[k].text;
          break;
        }
      start = op + 1;
    }
    NodeP n = parse_expression(t, start, e);
    if (n) {
      const std::string o = op != e ? t[op].text : "";
      bool att = false, cone = false;
      if ((o == "*=" || o == "/=") && !lhs.empty()) {
        const auto pa = [&](const Node& l) { return is_atten(l); };
        const auto pc = [&](const Node& l) { return is_cone(l); };
        Node self;
        self.kind = Node::Leaf;
        self.comps = {lhs};
        self.line = t[b].line;
        att = carries(*n, pa);
        cone = carries(*n, pc);
        leaf(self, att, cone, false, "");
      }
      visit(*n, false, false, false, "");
      if (!lhs.empty() && (o == "=" || o == "+=" || o == "-=")) {
        const auto pa = [&](const Node& l) { return is_atten(l); };
        const auto pc = [&](const Node& l) { return is_cone(l); };
        const auto pam = [&](const Node& l) { return is_ambient(l); };
        if (mentions(*n, pa)) atten_vars_.insert(lhs);
        if (mentions(*n, pc)) cone_vars_.insert(lhs);
        if (carries(*n, pam) && lhs.find("result") == std::string::npos &&
            lhs.find("color") == std::string::npos && lhs.find("Color") == std::string::npos)
          ambient_vars_.insert(lhs);
        if (is_half(*n)) half_vars_.insert(lhs);
      }
    }
    guard_depth_ -= guarded;
  }

  void run(const std::vector<Token>& t) {
    std::vector<bool> block_guard;  // one per open brace: inside a cone test's if
    bool pending_guard = false;     // an if (cone) without braces: its next statement
    size_t b = 0;
    for (size_t i = 0; i < t.size(); ++i) {
      const std::string& s = t[i].text;
      if ((s == "if" || s == "while" || s == "for") && i + 1 < t.size() && t[i + 1].text == "(") {
        // The condition (or the for's header), to its matching parenthesis.
        size_t k = i + 1;
        int depth = 0;
        for (; k < t.size(); ++k) {
          if (t[k].text == "(") ++depth;
          if (t[k].text == ")" && --depth == 0) break;
        }
        if (k >= t.size()) return;
        bool guard = false;
        if (s == "if") {
          NodeP cond = parse_expression(t, i + 2, k);
          if (cond) {
            visit(*cond, false, false, false, "");
            const auto pc = [&](const Node& l) {
              return is_cone(l) || (l.comps.size() >= 2 && in(n_.cutoff, l.comps.back()));
            };
            guard = mentions(*cond, pc);
          }
        }
        pending_guard = guard;
        i = k;
        b = k + 1;
        continue;
      }
      if (s == "else") {
        b = i + 1;
        continue;
      }
      if (s == "{") {
        block_guard.push_back(pending_guard);
        guard_depth_ += pending_guard;
        pending_guard = false;
        b = i + 1;
        continue;
      }
      if (s == "}") {
        if (!block_guard.empty()) {
          guard_depth_ -= block_guard.back();
          block_guard.pop_back();
        }
        b = i + 1;
        continue;
      }
      if (s == ";") {
        statement(t, b, i, pending_guard);
        pending_guard = false;
        b = i + 1;
      }
    }
  }

  void conclude() {
    auto at = [](int line) { return "line " + std::to_string(line) + " of the fragment shader "; };
    if (ambient_att_line_) {
      out_.ambient_attenuated = true;
      out_.evidence["ambient_attenuated"] =
          at(ambient_att_line_) + "multiplies an ambient colour by the attenuation";
    } else if (saw_ambient_ && saw_atten_) {
      out_.ambient_attenuated = false;
      out_.evidence["ambient_attenuated"] =
          "the fragment shader multiplies no ambient colour by the attenuation";
    }
    if (ambient_cone_line_) {
      out_.ambient_cut_by_cone = true;
      out_.evidence["ambient_cut_by_cone"] =
          at(ambient_cone_line_) +
          "multiplies an ambient colour by the spot factor (or adds it inside the cone test)";
    } else if (saw_ambient_ && saw_cone_) {
      out_.ambient_cut_by_cone = false;
      out_.evidence["ambient_cut_by_cone"] =
          "the fragment shader multiplies no ambient colour by the spot factor, nor adds one "
          "inside the cone test";
    }
    const auto& dir = !dir_named_.empty() ? dir_named_ : dir_other_;
    if (!dir.empty()) {
      auto neg = std::find_if(dir.begin(), dir.end(), [](const auto& u) { return u.first; });
      out_.dir_toward_scene = neg != dir.end();
      out_.evidence["directional_dir"] = at(neg != dir.end() ? neg->second : dir.front().second) +
                                         (neg != dir.end() ? "negates" : "uses, unnegated,") +
                                         " the directional light's '" + n_.direction + "'";
    }
    if (!cutoff_uses_.empty()) {
      std::string pick;
      int line = 0;
      for (const char* want : {"degrees", "radians", "cosine"})
        for (const auto& [ctx, l] : cutoff_uses_)
          if (pick.empty() && ctx == want) pick = ctx, line = l;
      out_.cutoff_units = pick;
      out_.evidence["cutoff_units"] =
          at(line) + (pick == "degrees" ? "converts the cutoff by radians()"
                      : pick == "radians"
                          ? "uses the cutoff as an angle (under cos(), or against acos())"
                          : "uses the cutoff as a cosine (no cos(), acos() or radians())");
    }
    if (blinn_line_) {
      out_.blinn_phong = true;
      out_.evidence["specular"] = at(blinn_line_) + "takes the " + blinn_what_;
    } else if (reflect_line_) {
      out_.blinn_phong = false;
      out_.evidence["specular"] = at(reflect_line_) + "reflects with reflect()";
    }
  }

 private:
  const HintNames& n_;
  SourceHints& out_;
  std::set<std::string> atten_vars_, cone_vars_, ambient_vars_, half_vars_;
  int guard_depth_ = 0;
  bool saw_ambient_ = false, saw_atten_ = false, saw_cone_ = false;
  int ambient_att_line_ = 0, ambient_cone_line_ = 0, blinn_line_ = 0, reflect_line_ = 0;
  std::string blinn_what_;
  std::vector<std::pair<bool, int>> dir_named_, dir_other_;
  std::vector<std::pair<std::string, int>> cutoff_uses_;
};

}  // namespace

SourceHints read_source_hints(const std::string& fragment_source, const HintNames& names) {
  SourceHints out;
  Scan scan(names, out);
  scan.run(tokenize(fragment_source));
  scan.conclude();
  return out;
}

}  // namespace fiatlux::draft
