// uniform-missing, uniform-misspelled, uniform-type, uniform-array-size, uniform-unknown,
// uniform-unused: the declared uniforms against the spec's.
#include <algorithm>
#include <map>
#include <set>

#include "common/strings.h"
#include "lint/rules.h"

namespace fiatlux::lint {
namespace {

using frontend::DeclaredUniform;

// "pointLights[2].pos" → "pointLights"; "dirLight.on" → "dirLight"; "model" → "model".
std::string root_name(const std::string& name) {
  auto end = name.find_first_of(".[");
  return name.substr(0, end);
}

// The highest element index + 1 of `base[...]` among declared names, or 0.
int declared_array_extent(const frontend::Reflection& r, const std::string& base, Location* at) {
  int extent = 0;
  for (const auto& u : r.uniforms) {
    if (u.name.rfind(base + "[", 0) != 0) continue;
    int index = std::atoi(u.name.c_str() + base.size() + 1);
    if (index + 1 > extent) extent = index + 1;
    if (at && !at->known()) *at = u.instance_where.known() ? u.instance_where : u.where;
  }
  return extent;
}

class UniformRule : public Rule {
 public:
  const char* name() const override { return "uniforms"; }

  void run(const LintInput& in, DiagnosticSink& sink) const override {
    const auto& refl = in.compiled.reflection;
    const auto expected = expected_uniforms(in.spec);
    std::set<std::string> expected_names;
    for (const auto& e : expected) expected_names.insert(e.name);

    std::set<std::string> skip = array_size_checks(in, expected, sink);
    std::set<std::string> accounted;  // declared names the spec explains (matched or misspelled)

    std::set<std::string> reported_struct;
    for (const auto& e : expected) {
      if (skip.count(e.name)) continue;
      if (auto s = missing_struct(in, e, expected, sink); !s.empty()) {
        if (reported_struct.insert(s).second) continue;
        continue;
      }
      if (const auto* d = refl.uniform(e.name)) {
        accounted.insert(d->name);
        check_declared(e, *d, sink);
        continue;
      }
      const DeclaredUniform* near = nullptr;
      for (const auto& d : refl.uniforms) {
        if (expected_names.count(d.name) || accounted.count(d.name)) continue;
        if (near_name(e.name, d.name)) {
          near = &d;
          break;
        }
      }
      if (near) {
        accounted.insert(near->name);
        sink.error("uniform-misspelled", near->where,
                   "'" + near->name + "' is not the spec's name: the host looks up '" + e.name +
                       "' (" + e.role + "), gets -1, and never sets it",
                   "did you mean '" + e.name + "'? rename it to match the spec exactly");
        continue;
      }
      sink.error("uniform-missing", where_missing(in, e.name),
                 (in.spec.scene.empty() ? "the spec requires" : "scene '" + in.spec.scene + "' needs") +
                     " uniform '" + std::string(glsl_name(e.type)) + " " + e.name +
                     "' (" + e.role + "), which the shaders do not declare",
                 "declare it in the shader that computes the lighting; the host sets it by this "
                 "exact name");
    }

    for (const auto& d : refl.uniforms) {
      if (accounted.count(d.name) || skip.count(d.name) || !d.live) continue;
      if (expected_names.count(d.name)) continue;
      // A uniform of a light the selected scene leaves out belongs to another stage: not unknown.
      const auto& later = in.spec.out_of_scene;
      if (std::find(later.begin(), later.end(), root_name(d.name)) != later.end()) continue;
      std::vector<std::string> all(expected_names.begin(), expected_names.end());
      std::string hint = "set it from the host, or make it a constant or a local variable";
      for (const auto& e : all) {
        if (near_name(e, d.name)) {
          hint = "did you mean '" + e + "'?";
          break;
        }
      }
      sink.warning("uniform-unknown", d.where,
                   "uniform '" + d.name + "' is used but the spec does not know it: the host "
                   "never sets it, so it reads as zero",
                   hint);
    }
  }

 private:
  static void check_declared(const ExpectedUniform& e, const DeclaredUniform& d,
                             DiagnosticSink& sink) {
    const std::string want = glsl_name(e.type);
    if (d.type.name != want || d.type.array_size != 0) {
      sink.error("uniform-type", d.where,
                 "'" + d.name + "' is declared " + d.type.str() + " but the spec (" + e.role +
                     ") makes it " + want,
                 "declare it as '" + want + "'; the host sets it with the call for a " + want);
      return;
    }
    if (!d.live) {
      sink.warning("uniform-unused", d.where,
                   "'" + d.name + "' (" + e.role + ") is declared but never reaches the output: "
                   "glGetUniformLocation can return -1 for it and the host's glUniform call then "
                   "does nothing",
                   "use it where the model needs it; a term that should use it is probably "
                   "missing, or its result is overwritten");
    }
  }

  // When no member of e's struct instance is declared at all (the whole light or material is
  // missing), reports it once for the struct and returns the struct's name; else "".
  static std::string missing_struct(const LintInput& in, const ExpectedUniform& e,
                                    const std::vector<ExpectedUniform>& expected,
                                    DiagnosticSink& sink) {
    const std::string root = root_name(e.name);
    if (root == e.name) return "";
    const auto& refl = in.compiled.reflection;
    std::set<std::string> expected_roots;
    for (const auto& other : expected) expected_roots.insert(root_name(other.name));
    for (const auto& d : refl.uniforms) {
      const std::string droot = root_name(d.name);
      if (droot == root) return "";
      // A near name is this struct misspelled, unless it is another struct the spec expects.
      if (!expected_roots.count(droot) && near_name(root, droot)) return "";
    }
    // Report once: only for the first expected member of this struct.
    for (const auto& other : expected) {
      if (root_name(other.name) != root) continue;
      if (&other != &e) return root;
      break;
    }
    std::string members;
    for (const auto& other : expected) {
      if (root_name(other.name) != root) continue;
      auto dot = other.name.rfind('.');
      members += (members.empty() ? "" : "; ") + std::string(glsl_name(other.type)) + " " +
                 other.name.substr(dot + 1);
    }
    auto role = e.role.substr(0, e.role.rfind(' '));  // "the point light's"
    if (role.size() > 2 && role.substr(role.size() - 2) == "'s") role.resize(role.size() - 2);
    const std::string who = in.spec.scene.empty() ? "the spec requires"
                                                  : "scene '" + in.spec.scene + "' needs";
    sink.error("uniform-missing", where_missing(in, e.name),
               who + " uniform struct '" + root + "' (" + role +
                   "), which the shaders do not declare",
               "declare 'uniform struct { " + members + "; } " + root +
                   ";' with exactly these member names");
    return root;
  }

  // Checks each light array's size; returns the expected names to skip because their element
  // is out of the declared range (reported once as uniform-array-size, not per member).
  static std::set<std::string> array_size_checks(const LintInput& in,
                                                 const std::vector<ExpectedUniform>& expected,
                                                 DiagnosticSink& sink) {
    std::set<std::string> skip;
    const auto& refl = in.compiled.reflection;
    for (const auto& light : in.spec.lights) {
      const auto& u = light.uniform;
      Location at;
      const int extent = declared_array_extent(refl, u.name, &at);
      const int want = u.array_size.value_or(0);
      if (want == 0 && extent > 0) {
        sink.error("uniform-array-size", at,
                   "'" + u.name + "' is declared as an array, but the spec has a single " +
                       spec::light_kind_name(light.kind) + " light",
                   "declare 'uniform <struct> " + u.name + ";' without [ ]");
        for (const auto& d : refl.uniforms)
          if (root_name(d.name) == u.name) skip.insert(d.name);
        for (const auto& e : expected)
          if (root_name(e.name) == u.name) skip.insert(e.name);
      } else if (want > 0 && extent > 0 && extent != want) {
        sink.error("uniform-array-size", at,
                   "'" + u.name + "' has " + std::to_string(extent) + " elements but the spec "
                   "sets " + std::to_string(want),
                   "declare it as '" + u.name + "[" + std::to_string(want) + "]'");
        for (const auto& e : expected) {
          if (e.name.rfind(u.name + "[", 0) != 0) continue;
          if (std::atoi(e.name.c_str() + u.name.size() + 1) >= extent) skip.insert(e.name);
        }
      }
    }
    return skip;
  }

  // Where a missing uniform belongs: beside its struct's other members when any are declared,
  // else at the top of the fragment shader.
  static Location where_missing(const LintInput& in, const std::string& name) {
    auto dot = name.rfind('.');
    if (dot != std::string::npos) {
      const std::string parent = name.substr(0, dot + 1);
      for (const auto& d : in.compiled.reflection.uniforms)
        if (d.name.rfind(parent, 0) == 0)
          return d.instance_where.known() ? d.instance_where : d.where;
    }
    const auto v = frontend::find_version(in.fragment);
    return v.number ? v.where : Location{in.fragment.path, 1, 1};
  }
};

}  // namespace

std::unique_ptr<Rule> make_uniform_rule() { return std::make_unique<UniformRule>(); }

}  // namespace fiatlux::lint
