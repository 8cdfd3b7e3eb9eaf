#include "hostlint/internal/declarations.h"

#include <array>
#include <map>
#include <set>

#include "hostlint/internal/preprocess.h"
#include "hostlint/internal/token_stream.h"

namespace fiatlux::hostlint {
namespace {

struct Decl {
  std::string type, name;
  int array = 0;
  Location where;
};
using Structs = std::map<std::string, std::vector<Decl>>;

const std::set<std::string>& qualifiers() {
  static const std::set<std::string> q = {"const",   "highp",     "mediump",       "lowp",
                                          "flat",    "smooth",    "noperspective", "centroid",
                                          "precise", "invariant", "readonly",      "writeonly"};
  return q;
}

int array_size(const TokenStream& ts, size_t& k) {
  if (!ts.punct(k, "[")) return 0;
  const size_t close = ts.partner(k);
  int n = -1;
  if (close == k + 2 && ts.at(k + 1).kind == TokenKind::Number)
    n = std::max(1, std::atoi(ts.at(k + 1).text.c_str()));
  k = close + 1;
  return n;
}

// `T a, b[4]` in [b, e), qualifiers and layout(...) skipped; `a, b[4]` when the type is given.
std::vector<Decl> declarators(const TokenStream& ts, size_t b, size_t e, std::string type = "") {
  std::vector<Decl> out;
  for (size_t k = b; k < e; ++k) {
    if (ts.ident(k, "layout") && ts.punct(k + 1, "(")) {
      k = ts.partner(k + 1);
    } else if (ts.ident(k) && !qualifiers().count(ts.at(k).text) && type.empty()) {
      type = ts.at(k).text;
      size_t after = k + 1;
      if (array_size(ts, after) != 0) k = after - 1;  // float[4] x
    } else if (ts.ident(k) && !type.empty()) {
      Decl d{type, ts.at(k).text, 0, ts.where(k)};
      size_t after = k + 1;
      d.array = array_size(ts, after);
      out.push_back(d);
      k = after;
      while (k < e && !ts.punct(k, ",")) k = ts.is_open(k) ? ts.partner(k) + 1 : k + 1;
    }
  }
  return out;
}

std::vector<Decl> members(const TokenStream& ts, size_t open) {
  std::vector<Decl> out;
  const size_t close = ts.partner(open);
  for (size_t b = open + 1, k = b; k < close && k < ts.size(); ++k) {
    if (!ts.punct(k, ";")) continue;
    for (const auto& d : declarators(ts, b, k)) out.push_back(d);
    b = k + 1;
  }
  return out;
}

void flatten(const Decl& d, const std::string& prefix, const Structs& structs, Location instance,
             int depth, frontend::Reflection& r) {
  if (r.uniforms.size() >= 4096) return;  // a shader's worth; nested arrays of structs end here
  const std::string name = prefix + d.name;
  auto s = structs.find(d.type);
  if (s == structs.end() || depth > 4) {
    frontend::DeclaredUniform u;
    u.name = name;
    u.type.name = d.type;
    u.type.array_size = d.array;
    u.where = d.where;
    u.instance_where = instance;
    u.live = true;
    u.is_sampler = d.type.find("sampler") != std::string::npos;
    r.uniforms.push_back(u);
    return;
  }
  const int n = d.array == 0 ? 1 : std::min(std::max(d.array, 1), 64);
  for (int i = 0; i < n; ++i) {
    const std::string element = d.array == 0 ? name : name + "[" + std::to_string(i) + "]";
    for (const auto& m : s->second) flatten(m, element + ".", structs, instance, depth + 1, r);
  }
}

void read_stage(const SourceFile& f, bool vertex, Structs& structs, frontend::Reflection& r) {
  const TokenStream ts(f.path, preprocess(tokenize(f.text)));
  for (size_t b = 0, k = 0; k < ts.size(); ++k) {
    if (ts.punct(k, "{")) {
      if (ts.ident(k - 2, "struct") && ts.ident(k - 1)) structs[ts.at(k - 1).text] = members(ts, k);
      const bool body = ts.punct(k - 1, ")");  // a function's
      if (ts.partner(k) >= ts.size()) break;
      k = ts.partner(k);
      if (body) b = k + 1;
      continue;
    }
    if (!ts.punct(k, ";")) continue;
    const size_t start = b;
    b = k + 1;
    size_t first = start;
    while (ts.ident(first, "layout") && ts.punct(first + 1, "(")) first = ts.partner(first + 1) + 1;
    const bool uniform = ts.ident(first, "uniform");
    const bool input = vertex && (ts.ident(first, "in") || ts.ident(first, "attribute"));
    if (!uniform && !input) continue;
    size_t from = first + 1;
    if (ts.ident(from, "struct") && ts.ident(from + 1) && ts.punct(from + 2, "{")) {
      const std::string type = ts.at(from + 1).text;
      from = ts.partner(from + 2) + 1;
      for (const auto& d : declarators(ts, from, k, type)) flatten(d, "", structs, d.where, 0, r);
      continue;
    }
    if (ts.ident(from) && ts.punct(from + 1, "{")) continue;  // a block: not read here
    for (const auto& d : declarators(ts, from, k)) {
      if (uniform) {
        flatten(d, "", structs, d.where, 0, r);
      } else {
        frontend::InterfaceVar v;
        v.name = d.name;
        v.type.name = d.type;
        v.where = d.where;
        r.attributes.push_back(v);
      }
    }
  }
}

}  // namespace

frontend::Reflection declared_names(const SourceFile& vertex, const SourceFile& fragment) {
  frontend::Reflection r;
  Structs vs_structs, fs_structs;
  read_stage(vertex, true, vs_structs, r);
  read_stage(fragment, false, fs_structs, r);
  // A uniform both stages declare is one uniform.
  std::set<std::string> seen;
  std::vector<frontend::DeclaredUniform> unique;
  for (auto& u : r.uniforms)
    if (seen.insert(u.name).second) unique.push_back(std::move(u));
  r.uniforms = std::move(unique);
  return r;
}

}  // namespace fiatlux::hostlint
