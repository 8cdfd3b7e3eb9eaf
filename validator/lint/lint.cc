#include "lint/lint.h"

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
    return r;
  }();
  return rules;
}

std::vector<ExpectedUniform> expected_uniforms(const spec::Spec& spec) {
  std::vector<ExpectedUniform> out;
  for (const auto& t : spec.transforms)
    out.push_back({t.name, t.type,
                   t.semantic == "eye" ? "the camera position" : "the " + t.semantic + " matrix",
                   t.where});
  for (const auto& m : spec.material.members)
    out.push_back({spec.material.name + "." + m.name, m.type, "the material's " + m.semantic,
                   m.where});
  for (const auto& light : spec.lights) {
    const auto& u = light.uniform;
    const std::string kind = spec::light_kind_name(light.kind);
    const int n = u.array_size.value_or(0);
    for (int i = 0; i < std::max(n, 1); ++i) {
      const std::string base = n > 0 ? u.name + "[" + std::to_string(i) + "]" : u.name;
      for (const auto& m : u.members)
        out.push_back({base + "." + m.name, m.type, "the " + kind + " light's " + m.semantic,
                       m.where});
    }
    if (u.count)
      out.push_back({u.count->name, u.count->type, "the number of " + kind + " lights",
                     u.count->where});
  }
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
