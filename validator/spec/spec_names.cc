// The spec checked whole for names (spec_sections.h, unique_names): no two quantities bound to one
// uniform where the model forbids it, no "times" factor bound to a uniform of another type, and
// kinds of light sharing one struct only by their selectors.
#include <algorithm>

#include "spec/internal/spec_sections.h"

namespace fiatlux::spec {
namespace {

// Two semantics bound to one name: the host would set one uniform for both, and the check would
// feed one quantity's value where the other is read. Each struct's members, the vertex inputs,
// and every uniform name (transforms, structs, counts, the global ambient) must be distinct;
// only a struct's colours (ambient, diffuse, specular) may share one uniform, with one "times",
// and floats may share a vec3 uniform, each its own component.
bool colour(const Field& f) {
  return f.semantic == "ambient" || f.semantic == "diffuse" || f.semantic == "specular";
}
Status unique_members(const std::vector<Field>& fields, const std::string& owner) {
  for (size_t i = 0; i < fields.size(); ++i)
    for (size_t k = 0; k < i; ++k) {
      if (fields[i].is_constant() || fields[i].name != fields[k].name) continue;
      const bool shared = colour(fields[i]) && colour(fields[k]);
      if (shared && fields[i].times == fields[k].times) continue;
      // The components of one vec3 (k_c, k_l, k_q in `vec3 attenuation`), each its own.
      const int ci = fields[i].component, ck = fields[k].component;
      if (ci >= 0 && ck >= 0 && ci != ck) continue;
      return make_error(ErrorKind::Input,
                        owner + " binds \"" + fields[k].semantic + "\" and \"" +
                            fields[i].semantic + "\" to the same name \"" + fields[i].name +
                            "\" (also at " + fields[k].where.str() + ")",
                        fields[i].where,
                        shared ? "colours sharing one uniform must share its \"times\" too"
                               : "give each its own name: only the colours (ambient, diffuse, "
                                 "specular) may share one uniform");
    }
  return ok_status();
}

// A "times" uniform is a float of its own: naming one of the struct's own uniforms (a flat
// member, or the struct itself) would bind a colour's float factor to a uniform of another type.
Status times_apart(const StructUniform& u, const std::string& owner) {
  for (const auto& m : u.members) {
    if (m.times.empty()) continue;
    if (!u.flat() && m.times == u.name)
      return make_error(ErrorKind::Input,
                        owner + "'s \"" + m.semantic + "\" is multiplied by \"" + m.times +
                            "\", the struct uniform itself",
                        m.where, "name a float uniform of its own in \"times\"");
    for (const auto& other : u.members)
      if (u.flat() && !other.is_constant() && other.name == m.times)
        return make_error(ErrorKind::Input,
                          owner + "'s \"" + m.semantic + "\" is multiplied by \"" + m.times +
                              "\", the " + glsl_type_name(other.type) + " uniform of \"" +
                              other.semantic + "\" (at " + other.where.str() + ")",
                          m.where,
                          "a \"times\" uniform is a float of its own: give it a name no member "
                          "uses");
  }
  return ok_status();
}

// The top-level uniform names a struct contributes: its instance name, or, flat, each member's
// (a shared colour once), and each "times" uniform once.
void struct_names(const StructUniform& u, std::vector<std::pair<std::string, Location>>& names) {
  std::vector<std::string> seen;
  auto once = [&](const std::string& n, const Location& at) {
    if (std::find(seen.begin(), seen.end(), n) != seen.end()) return;
    seen.push_back(n);
    names.emplace_back(n, at);
  };
  if (!u.flat() && !u.selector) names.emplace_back(u.name, u.where);
  for (const auto& m : u.members) {
    if (m.is_constant()) continue;
    if (u.flat()) once(m.name, m.where);
    if (!m.times.empty()) once(m.times, m.where);
  }
}

// Kinds sharing one struct (`uniform Light light;`): each says its kind with the same selector
// member and a value of its own, and none is an array (one struct holds one light).
Status shared_structs(const Spec& spec) {
  const auto& ls = spec.lights;
  for (size_t i = 0; i < ls.size(); ++i)
    for (size_t k = 0; k < i; ++k) {
      const auto &a = ls[k].uniform, &b = ls[i].uniform;
      // Neither says its kind: one name used twice, which the checks below report.
      if (a.flat() || a.name != b.name || (!a.selector && !b.selector)) continue;
      const std::string who = std::string("the ") + light_kind_name(ls[i].kind) +
                              " light shares the struct \"" + b.name + "\" with the " +
                              light_kind_name(ls[k].kind) + " light";
      if (!a.selector || !b.selector)
        return make_error(
            ErrorKind::Input,
            who + " but " + (b.selector ? "the other has" : "has") + " no \"selector\"", b.where,
            "give each kind sharing it \"selector\": {\"name\": \"type\", "
            "\"value\": N}, the int member and the value that selects it");
      if (a.selector->name != b.selector->name || a.selector->value == b.selector->value)
        return make_error(ErrorKind::Input,
                          who +
                              ": their selectors must name the same member with different "
                              "values",
                          b.selector->where, "");
      if (a.array_size || b.array_size)
        return make_error(ErrorKind::Input, who + ": a struct shared by kinds cannot be an array",
                          b.where, "give each kind an array of its own");
    }
  return ok_status();
}

}  // namespace

Status unique_names(const Spec& spec) {
  if (auto s = shared_structs(spec); !s) return s;
  if (auto s = unique_members(spec.attributes, "\"attributes\""); !s) return s;
  if (auto s = unique_members(spec.material.members, "the material"); !s) return s;
  for (const auto& l : spec.lights)
    if (auto s = unique_members(l.uniform.members,
                                std::string("the ") + light_kind_name(l.kind) + " light");
        !s)
      return s;
  if (auto s = times_apart(spec.material, "the material"); !s) return s;
  for (const auto& l : spec.lights)
    if (auto s = times_apart(l.uniform, std::string("the ") + light_kind_name(l.kind) + " light");
        !s)
      return s;
  std::vector<std::pair<std::string, Location>> names;
  if (spec.global_ambient)
    names.emplace_back(spec.global_ambient->name, spec.global_ambient->where);
  for (const auto& f : spec.transforms) names.emplace_back(f.name, f.where);
  struct_names(spec.material, names);
  std::vector<std::string> selected;  // structs kinds share by their selectors: named once
  for (const auto& l : spec.lights) {
    if (l.uniform.selector &&
        std::find(selected.begin(), selected.end(), l.uniform.name) == selected.end()) {
      selected.push_back(l.uniform.name);
      names.emplace_back(l.uniform.name, l.uniform.where);
    }
    struct_names(l.uniform, names);
    if (l.uniform.count) names.emplace_back(l.uniform.count->name, l.uniform.count->where);
  }
  const size_t model_names = names.size();
  for (const auto& scene : spec.scenes)  // a scene's "set" may override the spec's, no more
    for (const auto& f : scene.set)
      for (size_t k = 0; k < model_names; ++k)
        if (names[k].first == f.name)
          return make_error(ErrorKind::Input,
                            "\"set\" gives a value to \"" + f.name +
                                "\", a uniform of the model (at " + names[k].second.str() + ")",
                            f.where, "the probes set the model's uniforms; remove it from \"set\"");
  for (const auto& f : spec.set) names.emplace_back(f.name, f.where);
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      if (names[i].first == names[k].first) {
        return make_error(ErrorKind::Input,
                          "uniform name \"" + names[i].first + "\" is used twice (also at " +
                              names[k].second.str() + ")",
                          names[i].second, "give each uniform its own name");
      }
    }
  }
  return ok_status();
}

}  // namespace fiatlux::spec
