// uniform-missing, uniform-misspelled, uniform-type, uniform-array-size, uniform-unknown,
// uniform-unused: the declared uniforms against the spec's.
//
// Severities follow what the host can observe (docs/RULES.md): a spec uniform the shaders do not
// declare is harmless to the host (its glGetUniformLocation returns -1 and the write is ignored),
// so it is a warning unless the spec marks it "required"; a used uniform the host never sets reads
// zero, so it is an error; a declared name that stands for a spec name the shaders lack (a
// synonym, a misspelling) is one error at the declaration, naming both.
#include <algorithm>
#include <map>
#include <set>

#include "common/strings.h"
#include "lint/rules.h"

namespace fiatlux::lint {
namespace {

// uniform-missing: an error for a uniform the spec marks required, a warning otherwise.
RuleId missing_rule(bool required) {
  return required ? rules::kUniformMissing : rules::kUniformMissing.at(Severity::Warning);
}

using frontend::DeclaredUniform;

// "pointLights[2].pos" → "pointLights"; "dirLight.on" → "dirLight"; "model" → "model".
std::string root_name(const std::string& name) {
  auto end = name.find_first_of(".[");
  return name.substr(0, end);
}
// Everything up to the last '.', with it ("pointLights[2]."), or "" for a plain uniform.
std::string parent_of(const std::string& name) {
  auto dot = name.rfind('.');
  return dot == std::string::npos ? "" : name.substr(0, dot + 1);
}
std::string leaf_of(const std::string& name) {
  auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// Lower case without '_': "cut_Off" and "cutoff" compare equal.
std::string folded(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != '_') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Names students and starter codes give the same quantity (folded). A spec semantic's own name
// and every name in its group are synonyms of one another.
const std::vector<std::vector<std::string>>& synonym_groups() {
  static const std::vector<std::vector<std::string>> groups = {
      {"dir", "direction", "lightdir", "lightdirection", "dirn", "todir"},
      {"pos", "position", "location", "lightpos", "lightposition", "loc"},
      {"cutoff", "cutoffangle", "angle", "cosCutoff", "coscutoff", "cone", "coneangle",
       "spotcutoff"},
      {"outercutoff", "outer", "outerangle", "outercone"},
      {"atten", "attenuation", "att", "attn", "attenuationconstant", "constantattenuation"},
      {"kd", "diffuse", "diffusecolor", "diffusecolour", "diff", "diffusecoeff"},
      {"ks", "specular", "specularcolor", "specularcolour", "spec", "specularcoeff"},
      {"ka", "ambient", "ambientcolor", "ambientcolour", "amb", "ambientcoeff"},
      {"shine", "shininess", "shiny", "alpha", "specularexponent", "specpower", "power", "ns",
       "phongexponent", "gloss"},
      {"exponent", "exp", "spotexponent", "falloff", "spotexp", "concentration"},
      {"on", "enabled", "enable", "ison", "active", "use", "isactive", "state"},
      {"eye", "eyepos", "eyeposition", "camerapos", "cameraposition", "viewpos", "viewposition",
       "campos", "eyeloc"},
      {"model", "modelmatrix", "modelmat", "world", "worldmatrix"},
      {"view", "viewmatrix", "viewmat"},
      {"projection", "projectionmatrix", "proj", "projmatrix"},
  };
  return groups;
}

bool synonyms(const std::string& a, const std::string& b) {
  const std::string fa = folded(a), fb = folded(b);
  if (fa == fb) return true;
  for (const auto& g : synonym_groups()) {
    bool ia = false, ib = false;
    for (const auto& n : g) {
      const std::string fn = folded(n);
      ia |= fa == fn;
      ib |= fb == fn;
    }
    if (ia && ib) return true;
  }
  return false;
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

// How well declared name `d` stands for spec name `e` (0: not at all). Both must sit in the same
// place (the same struct instance, or both plain uniforms), or be near names as a whole.
double pairing_score(const ExpectedUniform& e, const DeclaredUniform& d, int e_index, int d_index) {
  double score = 0.0;
  if (parent_of(e.name) == parent_of(d.name)) {
    if (synonyms(leaf_of(e.name), leaf_of(d.name))) score = 3.0;
    else if (near_name(e.name, d.name)) score = 2.0;
  } else if (near_name(e.name, d.name)) {
    score = 2.0;
  }
  if (score == 0.0) return 0.0;
  if (d.type.name == glsl_name(e.type) && d.type.array_size == e.array_size) score += 1.0;
  if (e_index >= 0 && e_index == d_index) score += 0.5;
  return score;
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

    // The spec names the shaders lack, and the declared names the spec does not know.
    std::vector<const ExpectedUniform*> missing;
    std::set<std::string> missing_structs;
    for (const auto& e : expected) {
      if (skip.count(e.name)) continue;
      // A legacy built-in (gl_ModelViewMatrix, gl_NormalMatrix, ...) is declared by GLSL itself
      // and fed by the compatibility context's fixed-function state.
      if (e.name.rfind("gl_", 0) == 0) continue;
      if (const auto* d = refl.uniform(e.name)) {
        check_declared(e, *d, sink);
        continue;
      }
      if (auto s = missing_struct(in, e, expected, sink); !s.empty()) {
        missing_structs.insert(s);
        continue;
      }
      missing.push_back(&e);
    }
    std::vector<const DeclaredUniform*> unknown;
    for (const auto& d : refl.uniforms) {
      if (skip.count(d.name) || expected_names.count(d.name)) continue;
      // A uniform of a light the selected scene leaves out belongs to another stage: not unknown.
      const auto& later = in.spec.out_of_scene;
      if (std::find(later.begin(), later.end(), root_name(d.name)) != later.end()) continue;
      // A uniform outside the model that the spec's "set" gives a value.
      const auto& fixed = in.spec.set;
      if (std::any_of(fixed.begin(), fixed.end(), [&](const auto& f) { return f.name == d.name; }))
        continue;
      unknown.push_back(&d);
    }

    // Pairs each missing spec name with the unknown declared name that stands for it (best first).
    std::map<const ExpectedUniform*, const DeclaredUniform*> paired;
    std::set<const DeclaredUniform*> taken;
    for (;;) {
      double best = 0.0;
      const ExpectedUniform* be = nullptr;
      const DeclaredUniform* bd = nullptr;
      for (const auto* e : missing) {
        if (paired.count(e)) continue;
        for (const auto* d : unknown) {
          if (taken.count(d)) continue;
          double s =
              pairing_score(*e, *d, member_index(expected, e->name), declared_index(refl, d->name));
          if (s > best) {
            best = s;
            be = e;
            bd = d;
          }
        }
      }
      if (!be) break;
      paired[be] = bd;
      taken.insert(bd);
    }

    for (const auto* e : missing) {
      if (auto p = paired.find(e); p != paired.end()) {
        const DeclaredUniform& d = *p->second;
        sink.report(rules::kUniformMisspelled, d.where,
                    "'" + leaf_of(d.name) + "' should be '" + leaf_of(e->name) +
                        "': the host sets '" + e->name + "' (" + e->role +
                        "); its lookup of that name returns -1, so '" + d.name + "' is never set",
                    "rename '" + d.name + "' to '" + e->name + "'", e->name);
        continue;
      }
      sink.report(missing_rule(e->required), where_missing(in, e->name),
                  std::string(in.spec.scene.empty() ? "the spec provides"
                                                    : "scene '" + in.spec.scene + "' provides") +
                      " uniform '" + std::string(glsl_name(e->type)) + " " + e->name + "' (" +
                      e->role + "), which the shaders never declare" +
                      (e->required ? " (the spec marks it required)" : ""),
                  e->required ? "declare it; the host sets it by this exact name"
                              : "fine if the shaders do not need it; if a term fails, this "
                                "may be why: the host sets it by this exact name",
                  e->name);
    }

    for (const auto* d : unknown) {
      if (taken.count(d) || !d->live) continue;
      const std::string fixed =
          "if the host gives it a fixed value, add it to the spec's \"set\" "
          "(\"set\": {\"" +
          d->name + "\": VALUE})";
      std::string hint = fixed + "; else make it a constant or a local variable";
      for (const auto& e : expected) {
        if (near_name(e.name, d->name) || (parent_of(e.name) == parent_of(d->name) &&
                                           synonyms(leaf_of(e.name), leaf_of(d->name)))) {
          hint = "did you mean '" + e.name + "'? the host sets that name; " + fixed;
          break;
        }
      }
      if (d->is_sampler || d->initialized) {
        sink.report(rules::kUniformUnknown, d->where,
                    "uniform '" + d->name +
                        "' is used but the spec does not know it: the host "
                        "never sets it, so it keeps " +
                        std::string(d->is_sampler ? "texture unit 0" : "its initial value"),
                    hint, d->name);
        continue;
      }
      sink.report(rules::kUniformUnknown.at(Severity::Error), d->where,
                  "uniform '" + d->name +
                      "' is used but the spec does not know it: the host "
                      "never sets it, so it reads as zero",
                  hint, d->name);
    }
  }

 private:
  // The position of `name` among its struct's members in the spec (-1 for a plain uniform).
  static int member_index(const std::vector<ExpectedUniform>& expected, const std::string& name) {
    const std::string parent = parent_of(name);
    if (parent.empty()) return -1;
    int i = 0;
    for (const auto& e : expected) {
      if (parent_of(e.name) != parent) continue;
      if (e.name == name) return i;
      ++i;
    }
    return -1;
  }
  // The position of `name` among its struct's declared members (-1 for a plain uniform).
  static int declared_index(const frontend::Reflection& r, const std::string& name) {
    const std::string parent = parent_of(name);
    if (parent.empty()) return -1;
    int i = 0;
    for (const auto& u : r.uniforms) {
      if (parent_of(u.name) != parent) continue;
      if (u.name == name) return i;
      ++i;
    }
    return -1;
  }

  static void check_declared(const ExpectedUniform& e, const DeclaredUniform& d,
                             DiagnosticSink& sink) {
    const std::string want = std::string(glsl_name(e.type)) +
                             (e.array_size > 0 ? "[" + std::to_string(e.array_size) + "]" : "");
    if (d.type.name != glsl_name(e.type) || d.type.array_size != e.array_size) {
      sink.report(
          rules::kUniformType, d.where,
          "'" + d.name + "' is declared " + d.type.str() + " but the spec (" + e.role +
              ") makes it " + want,
          e.array_size > 0
              ? "declare it as 'uniform " + std::string(glsl_name(e.type)) + " " + e.name +
                    want.substr(want.find('[')) + ";': one element per light"
              : "declare it as '" + want + "'; the host sets it with the call for a " + want,
          e.name);
      return;
    }
    if (!d.live) {
      sink.report(
          rules::kUniformUnused, d.where,
          "'" + d.name + "' (" + e.role +
              ") is declared but never reaches the output: "
              "glGetUniformLocation can return -1 for it and the host's glUniform call then "
              "does nothing",
          "use it where the model needs it; a term that should use it is probably "
          "missing, or its result is overwritten",
          e.name);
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
    bool required = false;
    for (const auto& other : expected)
      if (root_name(other.name) == root) required |= other.required;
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
    const std::string who =
        in.spec.scene.empty() ? "the spec provides" : "scene '" + in.spec.scene + "' provides";
    sink.report(
        missing_rule(required), where_missing(in, e.name),
        who + " uniform struct '" + root + "' (" + role + "), which the shaders never declare",
        "the host sets it as 'uniform struct { " + members + "; } " + root +
            ";' with exactly these member names",
        root);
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
      if (u.flat()) continue;  // a flat array's members are arrays: check_declared sizes them
      Location at;
      const int extent = declared_array_extent(refl, u.name, &at);
      const int want = u.array_size.value_or(0);
      if (want == 0 && extent > 0) {
        sink.report(rules::kUniformArraySize, at,
                    "'" + u.name + "' is declared as an array, but the spec has a single " +
                        spec::light_kind_name(light.kind) + " light",
                    "declare 'uniform <struct> " + u.name + ";' without [ ]", u.name);
        for (const auto& d : refl.uniforms)
          if (root_name(d.name) == u.name) skip.insert(d.name);
        for (const auto& e : expected)
          if (root_name(e.name) == u.name) skip.insert(e.name);
      } else if (want > 0 && extent > 0 && extent != want) {
        sink.report(rules::kUniformArraySize, at,
                    "'" + u.name + "' has " + std::to_string(extent) +
                        " elements but the spec "
                        "sets " +
                        std::to_string(want),
                    "declare it as '" + u.name + "[" + std::to_string(want) + "]'", u.name);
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
