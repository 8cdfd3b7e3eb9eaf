// host-uniform-never-set, and run_host_lint, which runs every host rule.
#include <map>
#include <set>

#include "common/rule_ids.h"
#include "hostlint/internal/preprocess.h"
#include "hostlint/internal/check.h"
#include "hostlint/internal/declarations.h"
#include "hostlint/hostlint.h"
#include "hostlint/internal/match.h"

namespace fiatlux::hostlint {
namespace {

// Whether a lookup of the pair's program (or of an unknown one) can reach `name`: by its name, by
// a pattern, by a name partly built at run time, or, in a file where a name could not be read at
// all, by a string literal of that file (a table of names).
bool looked_up(const std::string& name, const std::vector<HostScan>& scans,
               const ProgramIndex& programs) {
  for (const auto& scan : scans) {
    bool unreadable = false;
    for (const auto& l : scan.lookups) {
      if (l.kind != LookupKind::Uniform || programs.fit(l) == ProgramFit::Other) continue;
      if (l.name.state == HostName::State::Resolved && index_glob(l.name.pattern, name))
        return true;
      if (l.name.state != HostName::State::Unresolved) continue;
      unreadable = unreadable || l.name.pattern.find_first_not_of(kWild) == std::string::npos;
      // A name partly built at run time ("*.pos") may be this one: no warning on a guess.
      if (l.name.pattern.find_first_not_of(kWild) != std::string::npos &&
          loose_glob(l.name.pattern, name))
        return true;
    }
    if (!unreadable) continue;
    std::set<std::string> looked_up_names;  // judged as lookups already, with their program
    for (const auto& l : scan.lookups) looked_up_names.insert(l.name.pattern);
    for (const auto& text : scan.literals)
      if (!looked_up_names.count(text) && (text == name || index_glob(any_index(text), name)))
        return true;
  }
  return false;
}

// How to set it: glUniform3fv(glGetUniformLocation(program, "dirLight.dir"), 1, &v[0]).
std::string example(const lint::ExpectedUniform& e) {
  std::string call = gl_call_for(spec::glsl_type_name(e.type));
  call = call.substr(0, call.find(' '));
  const std::string loc = "glGetUniformLocation(program, \"" + e.name + "\")";
  if (call.rfind("glUniformMatrix", 0) == 0) return call + "(" + loc + ", 1, GL_FALSE, &m[0][0])";
  if (!call.empty() && call.back() == 'v') return call + "(" + loc + ", 1, &v[0])";
  return call + "(" + loc + ", value)";
}

// "the point light's on" → "the point light".
std::string owner(const std::string& role) { return role.substr(0, role.find("'s ")); }

}  // namespace

void check_never_set(const HostContext& context, const std::vector<HostScan>& scans,
                     DiagnosticSink& sink) {
  const auto& expected = context.expected;
  const auto& compiled = context.compiled;
  int unreadable = 0;
  for (const auto& scan : scans)
    for (const auto& l : scan.lookups)
      if (l.kind == LookupKind::Uniform && l.name.state == HostName::State::Unresolved &&
          context.programs.fit(l) != ProgramFit::Other)
        ++unreadable;
  const std::string caveat =
      unreadable == 0 ? ""
                      : "; " + std::to_string(unreadable) + (unreadable == 1 ? " name" : " names") +
                            " in the host code could not be read (see host-name-unresolved): if "
                            "one of them is this, ignore this warning";

  // Group: a light none of whose members is set is one finding, not six.
  auto instance = [](const std::string& n) { return n.substr(0, n.find('.')); };
  auto root = [](const std::string& n) { return n.substr(0, n.find_first_of(".[")); };
  std::map<std::string, int> total, unset;
  std::vector<const lint::ExpectedUniform*> missing;
  for (const auto& e : expected) {
    // A legacy built-in (gl_ModelViewMatrix, gl_LightSource[0].diffuse, gl_FrontMaterial.shininess)
    // is fixed-function state the host sets with glLoadMatrixf, glLightfv or glMaterialfv.
    if (e.name.rfind("gl_", 0) == 0) continue;
    const bool set = looked_up(e.name, scans, context.programs);
    for (const auto& key : std::set<std::string>{instance(e.name), root(e.name)}) {
      ++total[key];
      if (!set) ++unset[key];
    }
    if (!set) missing.push_back(&e);
  }
  auto where = [&](const lint::ExpectedUniform& e, bool whole) {
    const auto* d = compiled.reflection.uniform(e.name);
    if (d && whole && d->instance_where.known()) return d->instance_where;
    if (d && d->where.known()) return d->where;
    return e.spec_where;
  };
  std::set<std::string> reported;
  for (const auto* e : missing) {
    std::string group = root(e->name);
    const char* what = "element";
    if (group == instance(e->name) || unset[group] != total[group]) {
      group = instance(e->name);
      what = "member";
    }
    if (group != e->name && unset[group] == total[group] && total[group] > 1) {
      if (!reported.insert(group).second) continue;
      sink.report(rules::kHostUniformNeverSet, where(*e, true),
                  "no host code sets any " + std::string(what) + " of '" + group + "' (" +
                      owner(e->role) + "): its " + std::to_string(total[group]) +
                      " uniforms read as zero",
                  "set them after linking, for example " + example(*e) +
                      ", or pass the file that does to --host" + caveat);
      continue;
    }
    sink.report(rules::kHostUniformNeverSet, where(*e, false),
                "no host code sets '" + e->name + "' (" + e->role + "): it reads as zero",
                "set it after linking, for example " + example(*e) +
                    ", or pass the file that does to --host" + caveat);
  }
}

void run_host_lint(const spec::Spec& spec, const frontend::CompileResult& compiled,
                   const std::vector<SourceFile>& host, DiagnosticSink& sink) {
  run_host_lint(spec, compiled, host, sink, HostLintOptions{});
}

void run_host_lint(const spec::Spec& spec, const frontend::CompileResult& compiled,
                   const std::vector<SourceFile>& host, DiagnosticSink& sink,
                   const HostLintOptions& options) {
  const auto expected = lint::expected_uniforms(spec);
  const auto scans = scan_project(host, ScanOptions{spec.host.uniform_setters, {}});
  const ProgramIndex programs(scans, options);
  // A pair that does not compile: its names as its declarations give them.
  frontend::CompileResult readable;
  const SourceFile vs{options.vertex, options.vertex_text};
  const SourceFile fs{options.fragment, options.fragment_text};
  // Only when each stage that fails still declares uniforms: a stage with nothing readable would
  // make every name of it look undeclared.
  const bool names_only =
      !compiled.ok() && !fs.text.empty() &&
      (compiled.vertex_ok || !declared_names(vs, SourceFile{}).uniforms.empty()) &&
      (compiled.fragment_ok || !declared_names(SourceFile{}, fs).uniforms.empty());
  if (names_only) {
    readable.vertex_ok = readable.fragment_ok = readable.linked = true;
    readable.reflection = declared_names(vs, fs);
  }
  const HostContext context{names_only ? readable : compiled,
                            expected,
                            programs,
                            options.others,
                            names_only,
                            &options.driver_active};
  FileChecker checker(context, sink);
  for (const auto& scan : scans) {
    checker.run(scan);
    if (const auto& at = scan.over_budget)
      sink.report(rules::kHostMacroBudget, *at,
                  "expanding macro '" + scan.over_budget_macro +
                      "' here passes the host "
                      "scanner's budget (" +
                      std::to_string(kMaxHostExpansionTokens) + " tokens from macro bodies, or " +
                      std::to_string(kMaxHostMacroDepth) +
                      " levels deep): no macro is expanded from here on, so uniform names built "
                      "from one are not checked",
                  "docs/LIMITS.md: define the names as plain string literals, or pass fewer "
                  "files with such macros to --host");
  }
  check_never_set(context, scans, sink);
}

}  // namespace fiatlux::hostlint
