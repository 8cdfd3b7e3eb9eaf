#include "lint/lint.h"

#include <algorithm>

#include "common/rule_ids.h"
#include "common/strings.h"
#include "lint/rules.h"

namespace fiatlux::lint {

const char* glsl_name(spec::GlslType t) { return spec::glsl_type_name(t); }

namespace {
std::vector<std::string> split_dots(const std::string& s) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    size_t dot = s.find('.', start);
    parts.push_back(s.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}
}  // namespace

bool near_name(const std::string& wanted, const std::string& declared) {
  auto a = split_dots(wanted), b = split_dots(declared);
  if (a.size() != b.size()) return false;
  int total = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    int d = edit_distance_icase(a[i], b[i]);
    if (d > std::max<int>(1, static_cast<int>(a[i].size()) / 3)) return false;
    total += d;
  }
  return total <= 3;
}

const std::vector<std::unique_ptr<Rule>>& all_rules() {
  static const auto rules = [] {
    std::vector<std::unique_ptr<Rule>> r;
    r.push_back(make_version_rule());
    r.push_back(make_uniform_rule());
    r.push_back(make_attribute_rule());
    r.push_back(make_interface_rule());
    r.push_back(make_precision_rule());
    return r;
  }();
  return rules;
}

std::vector<std::string> terms_fed_by(const std::string& semantic, const std::string& light) {
  using V = std::vector<std::string>;
  // Every lit term: a transform or a light's geometry changes them all.
  const V lit = {"ambient",  "diffuse", "specular",      "attenuation", "spot",
                 "on_flags", "sum",     "interpolation", "elements"};
  if (semantic == "model" || semantic == "view" || semantic == "projection" ||
      semantic == "modelview" || semantic == "mvp" || semantic == "view_projection" ||
      semantic == "normal_matrix" || semantic == "view_normal_matrix") {
    V all = lit;
    all.push_back("normal_transform");
    all.push_back("position");
    return all;
  }
  if (semantic == "eye") return {"specular", "sum", "interpolation", "elements"};
  if (semantic == "on") return {"on_flags", "sum", "elements"};
  if (semantic == "count") return {"elements", "sum"};
  V t;
  if (semantic == "ambient") t = {"ambient"};
  else if (semantic == "diffuse") t = {"diffuse"};
  else if (semantic == "specular" || semantic == "shininess") t = {"specular"};
  else if (semantic == "attenuation" || semantic == "constant" || semantic == "linear" ||
           semantic == "quadratic")
    t = {"attenuation"};
  else if (semantic == "cutoff" || semantic == "outer_cutoff" || semantic == "exponent")
    t = {"spot"};
  else if (semantic == "position" || semantic == "direction")
    t = {"diffuse", "specular", "attenuation", "spot"};
  else return lit;
  // A light's (or the material's) colours also show in the sum of every light and the arrays.
  for (const char* also : {"sum", "interpolation", "elements"}) t.push_back(also);
  if (light == "spot" && semantic != "cutoff" && semantic != "outer_cutoff" &&
      semantic != "exponent")
    t.push_back("spot");
  if (light != "directional" && light != "" && semantic != "direction") t.push_back("attenuation");
  return t;
}

bool stops_check(const Diagnostic& d) {
  if (d.severity != Severity::Error) return false;
  return d.rule == rules::kCompileError.id || d.rule == rules::kLinkError.id ||
         d.rule == rules::kFragmentOutput.id ||
         (d.rule == rules::kAttributeMissing.id && d.subject == "position");
}

int LintResult::stopping() const {
  int n = 0;
  for (const auto& d : diagnostics.items()) n += stops_check(d) ? 1 : 0;
  // A pair glslang could not compile or link stops the check even without a located message.
  if (n == 0 && !compiled.ok()) n = 1;
  return n;
}

namespace {

std::string transform_role(const std::string& semantic) {
  if (semantic == "eye") return "the camera position";
  if (semantic == "mvp") return "the model-view-projection matrix";
  if (semantic == "view_projection") return "the view-projection matrix";
  if (semantic == "normal_matrix") return "the model's normal matrix";
  if (semantic == "view_normal_matrix") return "the modelview's normal matrix";
  return "the " + semantic + " matrix";
}

// Adds one spec uniform; a name already there (colours sharing one uniform, a "times" shared by
// several colours) is one uniform feeding both: its roles and terms are merged.
void add_expected(std::vector<ExpectedUniform>& out, std::string name, const spec::Field& f,
                  spec::GlslType type, std::string role, const std::string& semantic,
                  const std::string& light) {
  auto terms = terms_fed_by(semantic, light);
  for (auto& e : out) {
    if (e.name != name) continue;
    const auto word = role.rfind(' ');  // "the point light's specular" → "specular"
    const std::string what = word == std::string::npos ? role : role.substr(word + 1);
    if (e.role.find(what) == std::string::npos) e.role += " and " + what;
    for (const auto& t : terms)
      if (std::find(e.terms.begin(), e.terms.end(), t) == e.terms.end()) e.terms.push_back(t);
    e.required |= f.required;
    return;
  }
  out.push_back(
      {std::move(name), type, std::move(role), f.where, semantic, f.required, std::move(terms)});
}

// A struct's uniforms (of element `index` of an array): its members but the constants, and the
// float "times" uniforms its colours are multiplied by.
void add_struct(std::vector<ExpectedUniform>& out, const spec::StructUniform& u, int index,
                const std::string& owner, const std::string& light) {
  for (const auto& m : u.members) {
    if (m.is_constant()) continue;
    add_expected(out, u.uniform_name(m, index), m, m.type, owner + " " + m.semantic, m.semantic,
                 light);
    if (!m.times.empty())
      add_expected(out, m.times, m, spec::GlslType::Float, owner + " intensity", m.semantic, light);
  }
}

}  // namespace

std::vector<ExpectedUniform> expected_uniforms(const spec::Spec& spec) {
  std::vector<ExpectedUniform> out;
  for (const auto& t : spec.transforms)
    add_expected(out, t.name, t, t.type, transform_role(t.semantic), t.semantic, "");
  add_struct(out, spec.material, -1, "the material's", "");
  for (const auto& light : spec.lights) {
    const auto& u = light.uniform;
    const std::string kind = spec::light_kind_name(light.kind);
    const int n = u.array_size.value_or(0);
    if (u.flat() && n > 0) {  // one array uniform per member: `uniform vec3 lightPos[4]`
      const size_t from = out.size();
      add_struct(out, u, -1, "the " + kind + " lights'", kind);
      for (size_t k = from; k < out.size(); ++k)
        if (out[k].semantic != "count") out[k].array_size = n;
    } else {
      for (int i = 0; i < std::max(n, 1); ++i)
        add_struct(out, u, n > 0 ? i : -1, "the " + kind + " light's", kind);
    }
    if (u.count)
      add_expected(out, u.count->name, *u.count, u.count->type, "the number of " + kind + " lights",
                   "count", kind);
    if (u.selector) {  // the int member saying which kind the shared struct holds
      spec::Field f;
      f.semantic = "selector";
      f.name = u.selector->name;
      f.type = spec::GlslType::Int;
      f.where = u.selector->where;
      add_expected(out, u.name + "." + f.name, f, f.type, "the light's kind selector", "selector",
                   kind);
    }
  }
  if (spec.global_ambient)
    add_expected(out, spec.global_ambient->name, *spec.global_ambient, spec.global_ambient->type,
                 "the scene's global ambient colour", "ambient", "");
  return out;
}

LintResult run_lint(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment) {
  LintResult result;
  result.compiled = frontend::compile(vertex, fragment, result.diagnostics);
  LintInput in{spec, vertex, fragment, result.compiled};
  for (const auto& rule : all_rules()) {
    if (rule->needs_link() && !result.compiled.ok()) continue;
    rule->run(in, result.diagnostics);
  }
  result.diagnostics.sort();
  return result;
}

}  // namespace fiatlux::lint
