// The host lint (`fiatlux lint --host`): the host side of a submission (C++, Rust, JavaScript /
// TypeScript, Python) checked against its shaders and the spec. A scanner reads every uniform and
// attribute name the host code looks up (glGetUniformLocation, glGetAttribLocation,
// glBindAttribLocation, the project's wrappers found by their bodies and the spec's, each
// language's own forms), names built in loops included, and ties each lookup to the shader
// program it belongs to; the rules report a name the pair does not declare or optimises out, a
// required uniform no lookup of its program sets, a glUniform* call of the wrong size or type, and
// lookups repeated every frame. Findings go into the same DiagnosticSink as the shader lint's, at
// the host file's line and column.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/expected.h"
#include "common/source.h"
#include "frontend/frontend.h"
#include "lint/lint.h"
#include "spec/spec.h"

namespace fiatlux::hostlint {

// The host sources named by `paths`: files as given; folders walked recursively for C++ (.cpp .cc
// .cxx .h .hpp), Rust (.rs), JavaScript / TypeScript (.js .mjs .cjs .jsx .ts .tsx .mts) and Python
// (.py) (hidden folders, CMakeFiles, node_modules, target and __pycache__ skipped), sorted; each
// file once. Files go through load_text_file with a 4 MiB limit (an empty file is fine). A missing
// or unreadable path, or a folder without host sources, is an Error naming it.
Expected<std::vector<SourceFile>> load_host_sources(const std::vector<std::string>& paths);

// Checks the host code against the compiled pair and the spec. The shader-dependent rules
// (undeclared, inactive, type) run only when the pair compiled and linked: otherwise the declared
// set is incomplete. Diagnostics are appended unsorted; the caller sorts the sink.
void run_host_lint(const spec::Spec& spec, const frontend::CompileResult& compiled,
                   const std::vector<SourceFile>& host, DiagnosticSink& sink);

// Another shader pair of the project (`--host-pair VERT,FRAG`), compiled: the lookups of its
// program are not judged against the linted pair, and a name it declares is never an error there.
struct OtherPair {
  std::string vertex, fragment;  // paths
  frontend::CompileResult compiled;
};

// What ties the host's lookups to programs: the linted pair's shader paths (a program the host
// builds from these files is the pair's own) and the project's other pairs.
struct HostLintOptions {
  std::string vertex, fragment;
  std::vector<OtherPair> others;
  // The pair's texts: when it does not compile, the names are read from its declarations.
  std::string vertex_text, fragment_text;
  // The uniforms the GL driver keeps active in the linked pair ("dirLight.on", "weights[0]"),
  // when a driver was asked: a name glslang counts as used but the driver drops is
  // host-name-inactive too. Empty: no driver was asked.
  std::optional<std::set<std::string>> driver_active;
};

void run_host_lint(const spec::Spec& spec, const frontend::CompileResult& compiled,
                   const std::vector<SourceFile>& host, DiagnosticSink& sink,
                   const HostLintOptions& options);

// The host rules, by stable id (the shader lint's are lint::rule_catalog()).
const std::vector<lint::RuleInfo>& rule_catalog();
const lint::RuleInfo* find_rule(const std::string& id);

}  // namespace fiatlux::hostlint
