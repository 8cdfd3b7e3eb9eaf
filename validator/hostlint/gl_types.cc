#include "hostlint/internal/gl_types.h"

#include <cctype>

#include "common/strings.h"

namespace fiatlux::hostlint {
namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool digit_1_4(char c) { return c >= '1' && c <= '4'; }

// A GLSL type by what a glUniform call must match.
struct GlslShape {
  enum class Kind { Vector, Matrix, Sampler, Unknown };
  Kind kind = Kind::Unknown;
  char base = 'f';  // f i u d b
  int n = 1;        // components, or a matrix's columns
  int rows = 0;
};

GlslShape shape_of(const std::string& name) {
  GlslShape g;
  if (name.find("sampler") != std::string::npos || name.find("image") != std::string::npos) {
    g.kind = GlslShape::Kind::Sampler;
    return g;
  }
  static const std::pair<const char*, char> scalars[] = {
      {"float", 'f'}, {"int", 'i'}, {"uint", 'u'}, {"bool", 'b'}, {"double", 'd'}};
  for (auto [s, b] : scalars) {
    if (name == s) {
      g.kind = GlslShape::Kind::Vector;
      g.base = b;
      return g;
    }
  }
  std::string_view v = name;
  char base = 'f';
  if (!v.empty() && std::string_view("iubd").find(v[0]) != std::string_view::npos &&
      (starts_with(v.substr(1), "vec") || (v[0] == 'd' && starts_with(v.substr(1), "mat")))) {
    base = v[0];
    v.remove_prefix(1);
  }
  if (starts_with(v, "vec") && v.size() == 4 && v[3] >= '2' && v[3] <= '4') {
    g.kind = GlslShape::Kind::Vector;
    g.base = base;
    g.n = v[3] - '0';
  } else if (starts_with(v, "mat") && v.size() >= 4 && v[3] >= '2' && v[3] <= '4') {
    g.kind = GlslShape::Kind::Matrix;
    g.base = base;
    g.n = v[3] - '0';
    g.rows = g.n;
    if (v.size() == 6 && v[4] == 'x' && v[5] >= '2' && v[5] <= '4') g.rows = v[5] - '0';
    else if (v.size() != 4) g.kind = GlslShape::Kind::Unknown;
  }
  return g;
}

// "3fv", "Matrix4fv", "Matrix2x3fv", "1ui": the part after glUniform.
std::optional<GlSetter> parse_form(std::string_view s) {
  GlSetter g;
  if (starts_with(s, "Matrix")) {
    s.remove_prefix(6);
    if (s.empty() || s[0] < '2' || s[0] > '4') return std::nullopt;
    g.components = s[0] - '0';
    g.rows = g.components;
    s.remove_prefix(1);
    if (s.size() >= 2 && s[0] == 'x' && s[1] >= '2' && s[1] <= '4') {
      g.rows = s[1] - '0';
      s.remove_prefix(2);
    }
    if (s != "fv" && s != "dv") return std::nullopt;
    g.base = s[0] == 'f' ? GlSetter::Base::Float : GlSetter::Base::Double;
    g.takes_count = true;
    return g;
  }
  if (s.empty() || !digit_1_4(s[0])) return std::nullopt;
  g.components = s[0] - '0';
  s.remove_prefix(1);
  if (!s.empty() && s.back() == 'v') {
    g.takes_count = true;
    s.remove_suffix(1);
  }
  if (s == "f") g.base = GlSetter::Base::Float;
  else if (s == "i") g.base = GlSetter::Base::Int;
  else if (s == "ui") g.base = GlSetter::Base::Uint;
  else if (s == "d") g.base = GlSetter::Base::Double;
  else return std::nullopt;
  return g;
}

}  // namespace

std::optional<GlSetter> parse_gl_uniform(std::string_view call) {
  for (std::string_view suffix : {"ARB", "EXT"})
    if (call.size() > suffix.size() && call.substr(call.size() - suffix.size()) == suffix)
      call.remove_suffix(suffix.size());
  for (std::string_view prefix : {"glProgramUniform", "glUniform"})
    if (starts_with(call, prefix)) return parse_form(call.substr(prefix.size()));
  return std::nullopt;
}

std::optional<GlSetter> parse_typed_setter(std::string_view call) {
  const std::string lower = to_lower(call);
  if (!starts_with(lower, "set")) return std::nullopt;
  std::string_view rest = std::string_view(lower).substr(3);
  if (starts_with(rest, "uniform") && rest.size() > 7) {  // setUniform3f, setUniformMatrix4fv
    std::string form(call.substr(3 + 7));
    if (!form.empty())
      form[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(form[0])));
    return parse_form(form);
  }
  GlSetter g;
  if (rest == "bool" || rest == "int") {
    g.base = GlSetter::Base::Int;
  } else if (rest == "uint" || rest == "unsigned") {
    g.base = GlSetter::Base::Uint;
  } else if (rest == "float") {
    g.base = GlSetter::Base::Float;
  } else if (rest == "double") {
    g.base = GlSetter::Base::Double;
  } else {
    const GlslShape s = shape_of(std::string(rest));
    if (s.kind != GlslShape::Kind::Vector && s.kind != GlslShape::Kind::Matrix) return std::nullopt;
    if (s.base == 'b') return std::nullopt;
    g.base = s.base == 'i'   ? GlSetter::Base::Int
             : s.base == 'u' ? GlSetter::Base::Uint
             : s.base == 'd' ? GlSetter::Base::Double
                             : GlSetter::Base::Float;
    g.components = s.n;
    g.rows = s.rows;
  }
  return g;
}

bool setter_fits(const GlSetter& s, const frontend::TypeInfo& t) {
  if (t.is_struct) return true;
  const GlslShape g = shape_of(t.name);
  using B = GlSetter::Base;
  switch (g.kind) {
    case GlslShape::Kind::Unknown: return true;
    case GlslShape::Kind::Sampler: return s.rows == 0 && s.components == 1 && s.base == B::Int;
    case GlslShape::Kind::Matrix:
      return s.rows == g.rows && s.components == g.n &&
             (s.base == (g.base == 'd' ? B::Double : B::Float));
    case GlslShape::Kind::Vector:
      if (s.rows != 0 || s.components != g.n) return false;
      switch (g.base) {
        case 'b': return s.base != B::Double;
        case 'i': return s.base == B::Int;
        case 'u': return s.base == B::Uint;
        case 'd': return s.base == B::Double;
        default: return s.base == B::Float;
      }
  }
  return true;
}

std::string describe(const GlSetter& s) {
  using B = GlSetter::Base;
  const std::string n = std::to_string(s.components);
  if (s.rows > 0) {
    std::string m = (s.base == B::Double ? "dmat" : "mat") + n;
    if (s.rows != s.components) m += "x" + std::to_string(s.rows);
    return "a " + m;
  }
  switch (s.base) {
    case B::Int: return s.components == 1 ? "an int (or a bool)" : "an ivec" + n;
    case B::Uint: return s.components == 1 ? "a uint" : "a uvec" + n;
    case B::Double: return s.components == 1 ? "a double" : "a dvec" + n;
    case B::Float: break;
  }
  return s.components == 1 ? "a float" : "a vec" + n;
}

std::string gl_call_for(const std::string& glsl_type) {
  const GlslShape g = shape_of(glsl_type);
  const std::string n = std::to_string(g.n);
  switch (g.kind) {
    case GlslShape::Kind::Unknown: return "";
    case GlslShape::Kind::Sampler: return "glUniform1i (the texture unit)";
    case GlslShape::Kind::Matrix: {
      std::string m = n + (g.rows != g.n ? "x" + std::to_string(g.rows) : "");
      return "glUniformMatrix" + m + (g.base == 'd' ? "dv" : "fv");
    }
    case GlslShape::Kind::Vector: break;
  }
  const std::string suffix = g.base == 'b' || g.base == 'i' ? "i"
                             : g.base == 'u'                ? "ui"
                             : g.base == 'd'                ? "d"
                                                            : "f";
  if (g.n == 1) return "glUniform1" + suffix;
  return "glUniform" + n + suffix + "v (or glUniform" + n + suffix + ")";
}

}  // namespace fiatlux::hostlint
