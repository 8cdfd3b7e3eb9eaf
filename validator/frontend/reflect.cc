#include "frontend/internal/reflect.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <string_view>
#include <set>

#include "common/limits.h"

namespace fiatlux::frontend {
namespace {

using glslang::TType;

bool type_has(const TType& t, bool (*pred)(glslang::TBasicType)) {
  if (t.isStruct()) {
    for (const auto& member : *t.getStruct())
      if (type_has(*member.type, pred)) return true;
    return false;
  }
  return pred(t.getBasicType());
}

bool is_int_basic(glslang::TBasicType b) {
  return b == glslang::EbtInt || b == glslang::EbtUint || b == glslang::EbtInt64 ||
         b == glslang::EbtUint64 || b == glslang::EbtInt16 || b == glslang::EbtUint16 ||
         b == glslang::EbtInt8 || b == glslang::EbtUint8;
}
bool is_bool_basic(glslang::TBasicType b) { return b == glslang::EbtBool; }
bool is_double_basic(glslang::TBasicType b) { return b == glslang::EbtDouble; }

std::string basic_type_name(const TType& t) {
  if (t.isStruct()) return t.getTypeName().c_str();
  std::string prefix;
  std::string scalar;
  switch (t.getBasicType()) {
    case glslang::EbtFloat: scalar = "float"; break;
    case glslang::EbtDouble:
      scalar = "double";
      prefix = "d";
      break;
    case glslang::EbtInt:
      scalar = "int";
      prefix = "i";
      break;
    case glslang::EbtUint:
      scalar = "uint";
      prefix = "u";
      break;
    case glslang::EbtBool:
      scalar = "bool";
      prefix = "b";
      break;
    case glslang::EbtSampler: return t.getSampler().getString().c_str();
    default: return t.getBasicTypeString().c_str();
  }
  if (t.isMatrix()) {
    std::string m = prefix + "mat" + std::to_string(t.getMatrixCols());
    if (t.getMatrixCols() != t.getMatrixRows()) m += "x" + std::to_string(t.getMatrixRows());
    return m;
  }
  if (t.isVector()) return prefix + "vec" + std::to_string(t.getVectorSize());
  return scalar;
}

TypeInfo type_info(const TType& t) {
  TypeInfo info;
  info.name = basic_type_name(t);
  info.is_struct = t.isStruct();
  info.is_integer = type_has(t, is_int_basic);
  info.has_bool = type_has(t, is_bool_basic);
  info.is_double = type_has(t, is_double_basic);
  if (t.isArray()) info.array_size = t.isSizedArray() ? t.getOuterArraySize() : -1;
  return info;
}

Location loc_of(const glslang::TSourceLoc& loc, const SourceFile& file) {
  return Location{file.path, loc.line, loc.column > 0 ? loc.column : 1};
}

void add_uniform(Reflection& out, DeclaredUniform u, Stage stage) {
  for (auto& existing : out.uniforms) {
    if (existing.name == u.name) {
      if (std::find(existing.stages.begin(), existing.stages.end(), stage) == existing.stages.end())
        existing.stages.push_back(stage);
      return;
    }
  }
  u.stages = {stage};
  out.uniforms.push_back(std::move(u));
}

// Flattens a uniform of type `t` named `name` into GL-style leaves. Nesting is bounded by GLSL
// itself (structs cannot recurse); arrays of structs are expanded element by element, capped so a
// hostile `uniform S s[100000];` cannot blow up the report.
void flatten(const TType& t, const std::string& name, const Location& where, Stage stage,
             Reflection& out, int depth) {
  constexpr int kMaxExpandedElements = limits::kMaxExpandedArrayElements;  // common/limits.h
  if (depth > 8) return;
  if (t.isStruct() && t.isArray()) {
    const int n = t.isSizedArray() ? std::min(t.getOuterArraySize(), kMaxExpandedElements) : 1;
    TType element(t, 0);  // dereference the outer array
    for (int i = 0; i < n; ++i)
      flatten(element, name + "[" + std::to_string(i) + "]", where, stage, out, depth + 1);
    return;
  }
  if (t.isStruct()) {
    for (const auto& member : *t.getStruct()) {
      const TType& mt = *member.type;
      Location mloc = where;
      if (member.loc.line > 0)
        mloc = Location{where.file, member.loc.line, member.loc.column > 0 ? member.loc.column : 1};
      flatten(mt, name + "." + mt.getFieldName().c_str(), mloc, stage, out, depth + 1);
    }
    return;
  }
  DeclaredUniform u;
  u.name = name;
  u.type = type_info(t);
  u.where = where;
  u.is_sampler = t.getBasicType() == glslang::EbtSampler;
  add_uniform(out, std::move(u), stage);
}

// glslang keeps no position for stage inputs and outputs in the linker objects: find the
// declaration in the text ("in"/"out"/"uniform" ... name, on one line, or "} name"). The text is
// read once per file and keyword into an index of every name so declared (first occurrence), so a
// shader of N uniforms costs N lookups, not N passes over its lines.
class DeclarationIndex {
 public:
  DeclarationIndex(const SourceFile& file, const std::string& keyword) : file_(file.path) {
    int line = 0;
    size_t start = 0;
    while (start <= file.text.size()) {
      ++line;
      size_t end = file.text.find('\n', start);
      index_line(std::string_view(file.text).substr(
                     start, end == std::string::npos ? std::string::npos : end - start),
                 keyword, line);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  Location find(const std::string& name) const {
    auto it = first_.find(name);
    return it == first_.end() ? Location{file_, 1, 1} : it->second;
  }

 private:
  static bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
  void add(std::string_view name, int line, size_t col) {
    first_.emplace(std::string(name), Location{file_, line, static_cast<int>(col) + 1});
  }
  // Every identifier after a whole-word `keyword` up to the next ; = ( ) { or }, and the one after
  // a closing brace ("} fragDirLight;").
  void index_line(std::string_view l, const std::string& keyword, int line) {
    bool after_keyword = false;
    for (size_t i = 0; i < l.size();) {
      const char c = l[i];
      if (word_char(c)) {
        size_t j = i;
        while (j < l.size() && word_char(l[j])) ++j;
        const std::string_view w = l.substr(i, j - i);
        if (w == keyword) after_keyword = true;
        else if (after_keyword && !std::isdigit(static_cast<unsigned char>(w[0]))) add(w, line, i);
        i = j;
        continue;
      }
      if (c == '}') {
        size_t j = i + 1;
        while (j < l.size() && std::isspace(static_cast<unsigned char>(l[j]))) ++j;
        size_t k = j;
        while (k < l.size() && word_char(l[k])) ++k;
        if (k > j) add(l.substr(j, k - j), line, j);
      }
      if (c == ';' || c == '=' || c == '(' || c == ')' || c == '{' || c == '}')
        after_keyword = false;
      ++i;
    }
  }

  std::string file_;
  std::map<std::string, Location> first_;
};

InterfaceVar interface_var(const glslang::TIntermSymbol& sym, const SourceFile& file,
                           const DeclarationIndex& declared) {
  InterfaceVar v;
  v.name = sym.getName().c_str();
  v.type = type_info(sym.getType());
  const auto& q = sym.getType().getQualifier();
  v.flat = q.flat;
  v.location = q.hasLocation() ? static_cast<int>(q.layoutLocation) : -1;
  if (sym.getType().getBasicType() == glslang::EbtBlock)
    v.block = sym.getType().getTypeName().c_str();
  v.where = sym.getLoc().line > 0 ? loc_of(sym.getLoc(), file) : declared.find(v.name);
  return v;
}

}  // namespace

void reflect_stage(const glslang::TIntermediate& intermediate, Stage stage, const SourceFile& file,
                   Reflection& out) {
  auto* root = intermediate.getTreeRoot();
  if (!root || !root->getAsAggregate()) return;
  // Built on first use: most symbols carry their own position.
  std::optional<DeclarationIndex> uniforms, inputs, outputs;
  auto index = [&](std::optional<DeclarationIndex>& idx,
                   const char* keyword) -> const DeclarationIndex& {
    if (!idx) idx.emplace(file, keyword);
    return *idx;
  };
  for (auto* node : root->getAsAggregate()->getSequence()) {
    auto* agg = node->getAsAggregate();
    if (!agg || agg->getOp() != glslang::EOpLinkerObjects) continue;
    for (auto* obj : agg->getSequence()) {
      auto* sym = obj->getAsSymbolNode();
      if (!sym) continue;
      const std::string name = sym->getName().c_str();
      if (name.rfind("gl_", 0) == 0) continue;  // built-ins
      const TType& type = sym->getType();
      const auto storage = type.getQualifier().storage;
      if (storage == glslang::EvqUniform) {
        if (type.getBasicType() == glslang::EbtBlock) {
          // A uniform block: its members are "Block.member", as GL names them for a block with
          // an instance name (the host's backend finds a nameless block's plain "member" too).
          std::string block = type.getTypeName().c_str();
          if (std::find(out.uniform_blocks.begin(), out.uniform_blocks.end(), block) ==
              out.uniform_blocks.end())
            out.uniform_blocks.push_back(block);
          for (const auto& member : *type.getStruct())
            flatten(*member.type, block + "." + member.type->getFieldName().c_str(),
                    loc_of(member.loc, file), stage, out, 1);
        } else {
          Location at = sym->getLoc().line > 0 ? loc_of(sym->getLoc(), file)
                                               : index(uniforms, "uniform").find(name);
          const size_t first = out.uniforms.size();
          flatten(type, name, at, stage, out, 0);
          const bool init = !sym->getConstArray().empty() || sym->getConstSubtree() != nullptr;
          for (size_t i = first; i < out.uniforms.size(); ++i) {
            out.uniforms[i].instance_where = at;
            out.uniforms[i].initialized |= init;
          }
        }
      } else if (storage == glslang::EvqVaryingIn) {
        (stage == Stage::Vertex ? out.attributes : out.fragment_inputs)
            .push_back(interface_var(*sym, file, index(inputs, "in")));
      } else if (storage == glslang::EvqVaryingOut) {
        (stage == Stage::Vertex ? out.vertex_outputs : out.fragment_outputs)
            .push_back(interface_var(*sym, file, index(outputs, "out")));
      }
    }
  }
}

void mark_live_uniforms(glslang::TProgram& program, Reflection& out) {
  std::set<std::string> live;
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    std::string name = program.getUniform(i).name;
    out.live_uniforms.push_back(name);
    live.insert(name);
    // A member of a block without an instance name is named plainly ("view"); fiatlux names
    // every block member "Block.member" (the block's name, as GL does for a named instance).
    const int block = program.getUniformBlockIndex(i);
    if (block >= 0 && block < program.getNumUniformBlocks()) {
      const std::string b = program.getUniformBlockName(block);
      if (name.rfind(b + ".", 0) != 0) live.insert(b + "." + name);
    }
    // Arrays of basic types may be named "weights" or "weights[0]".
    auto bracket = name.rfind('[');
    if (bracket != std::string::npos && name.back() == ']') live.insert(name.substr(0, bracket));
  }
  for (auto& u : out.uniforms) u.live = live.count(u.name) > 0 || live.count(u.name + "[0]") > 0;
}

}  // namespace fiatlux::frontend
