// The host lint (`fiatlux lint --host`): the C++ side of a submission checked against its shaders
// and the spec. A scanner reads every uniform and attribute name the host code looks up
// (glGetUniformLocation, glGetAttribLocation, glBindAttribLocation, the spec's wrapper functions
// such as setVec3), names built in loops included, and the rules report a name the shaders do not
// declare or optimise out, a required uniform no host code sets, a glUniform* call of the wrong
// size or type, and lookups repeated every frame. Findings go into the same DiagnosticSink as the
// shader lint's, at the host file's line and column.
#pragma once

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/expected.h"
#include "common/source.h"
#include "frontend/frontend.h"
#include "lint/lint.h"
#include "spec/spec.h"

namespace fiatlux::hostlint {

// The C++ sources named by `paths`: files as given; folders walked recursively for .cpp .cc .cxx .h
// .hpp (hidden folders and CMakeFiles skipped), sorted; each file once. Files go through
// load_text_file with a 4 MiB limit (an empty file is fine). A missing or unreadable path, or a
// folder without C++ sources, is an Error naming it.
Expected<std::vector<SourceFile>> load_host_sources(const std::vector<std::string>& paths);

// Checks the host code against the compiled pair and the spec. The shader-dependent rules
// (undeclared, inactive, type) run only when the pair compiled and linked: otherwise the declared
// set is incomplete. Diagnostics are appended unsorted; the caller sorts the sink.
void run_host_lint(const spec::Spec& spec, const frontend::CompileResult& compiled,
                   const std::vector<SourceFile>& host, DiagnosticSink& sink);

// The host rules, by stable id (the shader lint's are lint::rule_catalog()).
const std::vector<lint::RuleInfo>& rule_catalog();
const lint::RuleInfo* find_rule(const std::string& id);

}  // namespace fiatlux::hostlint
