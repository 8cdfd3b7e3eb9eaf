// host-name-undeclared, host-name-inactive, host-uniform-type, host-name-unresolved and
// host-lookup-per-frame: each file's lookups against the compiled pair. host-uniform-never-set
// (check_never_set.cc) runs over all files together.
#include "hostlint/internal/check.h"

#include <algorithm>
#include <map>
#include <set>

#include "common/rule_ids.h"
#include "common/strings.h"
#include "hostlint/internal/match.h"
#include "lint/rules.h"

namespace fiatlux::hostlint {
namespace {

const std::string kOtherProgram =
    "if it belongs to another shader program, this is expected (name that program's pair with "
    "--host-pair VERT,FRAG, or build it from its shader files where fiatlux can see it); ";

std::string quoted(const std::string& pattern) { return "'" + display_name(pattern) + "'"; }

std::string with_article(const std::string& type) {
  const bool vowel = !type.empty() && (type[0] == 'i' || type[0] == 'a' || type[0] == 'e');
  return (vowel ? "an " : "a ") + type;
}

// What a lookup that finds nothing means, said for the call that made it.
std::string consequence(const Lookup& l) {
  if (l.via == "uniform!") return "glium finds no uniform of that name and the value goes nowhere";
  if (l.via == "ShaderMaterial.uniforms")
    return "three.js finds no uniform of that name and the value goes nowhere";
  if (l.via == "program[]") return "moderngl raises a KeyError for it";
  if (l.kind == LookupKind::Attribute) {
    return l.gl_lookup ? l.via + " returns -1 and the attribute gets no data"
                       : l.via + " binds nothing";
  }
  if (l.gl_lookup) return l.via + " returns -1 and the value is never set";
  return l.via + " gets location -1 and sets nothing";
}

std::string or_list(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + quoted(names[i]);
  return s;
}

}  // namespace

void FileChecker::run(const HostScan& scan) {
  if (compiled_.ok()) {
    std::vector<Judge> judged;
    for (const auto& l : scan.lookups) {
      judged.push_back(l.name.state == HostName::State::Resolved ? judge(l) : Judge::No);
      if (judged.back() == Judge::No) continue;
      if (l.kind == LookupKind::Uniform) {
        uniform(l, judged.back() == Judge::Own);
      } else {
        attribute(l, judged.back() == Judge::Own);
      }
    }
    for (const auto& s : scan.sets) {
      if (s.lookup < 0 || context_.names_only) continue;
      const Lookup& l = scan.lookups[static_cast<size_t>(s.lookup)];
      if (l.kind == LookupKind::Uniform && judged[static_cast<size_t>(s.lookup)] != Judge::No)
        type(s, l);
    }
  }
  unresolved(scan);
  per_frame(scan);
}

FileChecker::Judge FileChecker::judge(const Lookup& l) const {
  switch (context_.programs.fit(l)) {
    case ProgramFit::Own: return Judge::Own;
    case ProgramFit::Other: return Judge::No;
    case ProgramFit::Unknown: break;
  }
  for (const auto& other : context_.others) {  // a name of another pair: its lookup, most likely
    const auto& r = other.compiled.reflection;
    if (l.kind == LookupKind::Uniform && !match_uniforms(r, l.name.pattern).empty())
      return Judge::No;
    for (const auto& a : r.attributes)
      if (l.kind == LookupKind::Attribute && index_glob(l.name.pattern, a.name)) return Judge::No;
  }
  return Judge::ByName;
}

void FileChecker::unresolved(const HostScan& scan) {
  for (const auto& l : scan.lookups) {
    if (l.name.state != HostName::State::Unresolved) continue;
    if (context_.programs.fit(l) == ProgramFit::Other) continue;
    std::string msg =
        "fiatlux cannot check the name " + l.via + " is given: it is built at run time";
    if (!l.name.from.empty()) msg += " from " + l.name.from;
    if (l.name.pattern.find_first_not_of(kWild) != std::string::npos)
      msg += " (" + quoted(l.name.pattern) + ")";
    sink_.report(rules::kHostNameUnresolved, l.where, msg,
                 "build names from string literals and an index, such as \"pointLights[\" + "
                 "std::to_string(i) + \"].pos\", so that they can be checked; or check this one by "
                 "hand against the shaders");
  }
}

void FileChecker::uniform(const Lookup& l, bool own) {
  const auto matches = match_uniforms(compiled_.reflection, l.name.pattern);
  if (matches.empty()) return undeclared(l, own);
  bool used = false;
  for (const auto& m : matches) {
    if (m.uniform->live && driver_keeps(*m.uniform)) return;
    used = used || m.uniform->live;
  }
  if (used) {  // glslang keeps it, the driver does not
    sink_.report(rules::kHostNameInactive, l.where,
                 quoted(l.name.pattern) + " is used in the shaders, but the GL driver optimises " +
                     "it out of the linked program: " + consequence(l),
                 "its value cannot change the output (it is multiplied by zero, or feeds only "
                 "what the driver proves unused): check the lighting term that reads it");
    return;
  }
  sink_.report(rules::kHostNameInactive, l.where,
               quoted(l.name.pattern) + " is declared but unused, so the compiler optimises it " +
                   "out: " + consequence(l),
               "use it in the lighting (the term that needs it is probably missing); until then "
               "the value the host sets goes nowhere");
}

void FileChecker::attribute(const Lookup& l, bool own) {
  std::vector<std::string> names;
  for (const auto& a : compiled_.reflection.attributes) {
    if (index_glob(l.name.pattern, a.name)) return;
    names.push_back(a.name);
  }
  auto near = closest_names(display_name(l.name.pattern), names, 2);
  if (near.empty() && !own) {
    sink_.report(rules::kHostNameUndeclared.at(Severity::Warning), l.where,
                 "the vertex shader declares no input " + quoted(l.name.pattern) +
                     ", nor one like it: " + consequence(l),
                 kOtherProgram + "otherwise use the name of an 'in' variable of the vertex shader");
    return;
  }
  sink_.report(
      rules::kHostNameUndeclared, l.where,
      "the vertex shader declares no input " + quoted(l.name.pattern) + ": " + consequence(l),
      near.empty() ? "use the name of an 'in' variable of the vertex shader"
                   : "did you mean " + or_list(near) + "?");
}

bool FileChecker::driver_keeps(const frontend::DeclaredUniform& u) const {
  const auto* active = context_.driver_active;
  if (!active || !*active) return true;
  return (*active)->count(u.name) || (*active)->count(u.name + "[0]");
}

// A struct or an array of structs: GL gives locations to the members only.
bool FileChecker::whole_struct(const Lookup& l) {
  const std::string& p = l.name.pattern;
  std::vector<std::string> members;
  bool array = false;
  for (const auto& u : compiled_.reflection.uniforms) {
    for (size_t k = 1; k < u.name.size() && members.size() < 3; ++k) {
      if ((u.name[k] == '.' || u.name[k] == '[') && index_glob(p, u.name.substr(0, k))) {
        if (members.empty()) array = u.name[k] == '[';
        members.push_back(u.name);
        break;
      }
    }
  }
  if (members.empty()) return false;
  sink_.report(rules::kHostNameUndeclared, l.where,
               quoted(p) + " is " + (array ? "an array of structs" : "a struct") +
                   ", which has no location: " + consequence(l),
               "look up each member by its full name: " + or_list(members));
  return true;
}

bool FileChecker::past_end(const Lookup& l) {
  const std::string& p = l.name.pattern;
  const std::string any = any_index(p);
  if (any == p) return false;
  const auto elements = match_uniforms(compiled_.reflection, any);
  if (elements.empty()) return false;
  const auto* first = elements.front().uniform;
  const std::string range =
      elements.front().element >= 0
          ? quoted(first->name) + " with " + std::to_string(first->type.array_size) + " elements"
          : quoted(first->name) + " to " + quoted(elements.back().uniform->name);
  sink_.report(rules::kHostNameUndeclared, l.where,
               quoted(p) + " is past the end of its array (the shaders declare " + range +
                   "): " + consequence(l),
               "array indices run from 0 to the size - 1: check the index or the loop bound");
  return true;
}

std::string FileChecker::nearest(const std::string& p) const {
  const bool pattern = p.find(kWild) != std::string::npos;
  std::vector<std::string> shown_candidates;
  for (const auto& u : compiled_.reflection.uniforms) {
    const std::string c = display_name(pattern ? any_index(u.name) : u.name);
    if (std::find(shown_candidates.begin(), shown_candidates.end(), c) == shown_candidates.end())
      shown_candidates.push_back(c);
  }
  const std::string shown = display_name(p);
  // An abbreviation of one declared name ("pointLight.atten" of "pointLight.attenuation").
  std::vector<std::string> longer;
  for (const auto& c : shown_candidates)
    if (c.size() > shown.size() && c.compare(0, shown.size(), shown) == 0) longer.push_back(c);
  if (longer.size() == 1 && shown.size() - shown.find_last_of(".]") > 3)
    return "did you mean " + quoted(longer.front()) + "?";
  auto near = closest_names(shown, shown_candidates, 2);
  if (near.size() > 1 && edit_distance_icase(near[1], shown) > edit_distance_icase(near[0], shown))
    near.resize(1);       // one clearly best: name only that one
  if (near.size() > 1) {  // a tie: a name the lookup extends ("dir" for "direction") wins
    auto prefix_of = [&](const std::string& c) {
      const std::string a = to_lower(c), b = to_lower(shown);
      return a.compare(0, b.size(), b) == 0 || b.compare(0, a.size(), a) == 0;
    };
    if (prefix_of(near[0]) != prefix_of(near[1])) near = {prefix_of(near[0]) ? near[0] : near[1]};
  }
  if (near.empty()) {
    for (const auto& c : shown_candidates)
      if (near.size() < 2 && lint::near_name(shown, c)) near.push_back(c);
  }
  if (near.empty()) return "";
  std::string hint = "did you mean " + or_list(near) + "?";
  if (to_lower(near.front()) == to_lower(shown)) hint += " (GLSL names are case-sensitive)";
  return hint;
}

void FileChecker::undeclared(const Lookup& l, bool own) {
  if (whole_struct(l) || past_end(l)) return;
  const std::string& p = l.name.pattern;
  std::string hint = nearest(p);
  for (const auto& e : expected_) {
    if (!index_glob(p, e.name)) continue;
    hint += std::string(hint.empty() ? "" : "; ") + quoted(e.name) + " is the spec's name for " +
            e.role + ": the shaders must declare it (see the shader diagnostics)";
    break;
  }
  // Nothing like it in the shaders or the spec, and no program known: most likely another
  // shader program's uniform.
  const auto root = [](const std::string& n) { return n.substr(0, n.find_first_of(".[")); };
  const std::string shown = display_name(p);
  bool related = own || !hint.empty();
  for (const auto& u : compiled_.reflection.uniforms)
    related = related || root(u.name) == root(shown);
  for (const auto& e : expected_) related = related || root(e.name) == root(shown);
  if (!related) {
    sink_.report(
        rules::kHostNameUndeclared.at(Severity::Warning), l.where,
        "the shaders declare no uniform " + quoted(p) + ", nor one like it: " + consequence(l),
        kOtherProgram + "otherwise declare it in the shader");
    return;
  }
  if (hint.empty()) hint = "use a name the shaders declare, or declare this one in the shader";
  sink_.report(rules::kHostNameUndeclared, l.where,
               "the shaders declare no uniform " + quoted(p) + ": " + consequence(l), hint);
}

void FileChecker::type(const UniformSet& s, const Lookup& l) {
  const auto matches = match_uniforms(compiled_.reflection, l.name.pattern);
  if (matches.empty()) return;  // host-name-undeclared says why
  const auto& t = matches.front().uniform->type;
  const std::string element_type =
      frontend::TypeInfo{t.name, t.is_struct, t.is_integer, t.has_bool, t.is_double, 0}.str();
  if (!setter_fits(s.setter, t)) {
    const std::string call = gl_call_for(t.name);
    sink_.report(
        rules::kHostUniformType, s.where,
        s.via + " sets " + describe(s.setter) + ", but " + quoted(l.name.pattern) + " is " +
            with_article(element_type) +
            ": the call fails with GL_INVALID_OPERATION and the uniform keeps its old value",
        call.empty() ? "use the glUniform call for its type" : "use " + call);
    return;
  }
  if (!s.setter.takes_count || !s.count || *s.count <= 1) return;
  const int element = std::max(matches.front().element, 0);
  if (t.array_size == 0) {
    sink_.report(rules::kHostUniformType, s.where,
                 s.via + " is given a count of " + std::to_string(*s.count) + ", but " +
                     quoted(l.name.pattern) + " is one " + element_type +
                     ", not an array: the call fails with GL_INVALID_OPERATION",
                 "pass 1 as the count");
  } else if (t.array_size > 0 && *s.count > t.array_size - element) {
    const int left = t.array_size - element;
    sink_.report(rules::kHostUniformType, s.where,
                 s.via + " is given a count of " + std::to_string(*s.count) + ", but " +
                     quoted(l.name.pattern) + " has " + std::to_string(left) +
                     (left == 1 ? " element" : " elements") +
                     " from there: the values past the end are dropped",
                 "pass at most " + std::to_string(left) + " (the array's size is " +
                     std::to_string(t.array_size) + ")");
  }
}

void FileChecker::per_frame(const HostScan& scan) {
  std::map<int, std::vector<const Lookup*>> by_frame;
  for (const auto& l : scan.lookups)
    if (l.gl_lookup && l.frame >= 0) by_frame[l.frame].push_back(&l);
  for (const auto& [frame, lookups] : by_frame) {
    std::string names;
    for (size_t i = 0; i < lookups.size() && i < 3; ++i)
      names += (i ? ", " : "") + quoted(lookups[i]->name.pattern);
    if (lookups.size() > 3) names += ", ...";
    const size_t n = lookups.size();
    sink_.report(
        rules::kHostLookupPerFrame, lookups.front()->where,
        scan.frames[static_cast<size_t>(frame)].what + " and looks up " + std::to_string(n) +
            (n == 1 ? " location" : " locations") + " each time: " + names,
        "the slides' advice: look each location up once after linking (in a constructor or "
        "an init function), keep the GLint, and call only glUniform* every frame");
  }
}

}  // namespace fiatlux::hostlint
