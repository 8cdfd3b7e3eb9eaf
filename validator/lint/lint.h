// The static check: compiles the pair with glslang, then runs every lint rule against the spec.
// Needs no GL, so it runs anywhere (CI, a student's laptop) before anything is rendered.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/source.h"
#include "frontend/frontend.h"
#include "spec/spec.h"

namespace fiatlux::lint {

// What every rule sees.
struct LintInput {
  const spec::Spec& spec;
  const SourceFile& vertex;
  const SourceFile& fragment;
  const frontend::CompileResult& compiled;
};

// Every diagnostic a lint can emit, by stable id (for --help, SARIF rule tables and docs).
struct RuleInfo {
  const char* id;
  Severity severity;  // the default severity
  const char* summary;
  const char* description;
};
const std::vector<RuleInfo>& rule_catalog();
const RuleInfo* find_rule(const std::string& id);

// One family of checks: a small unit with a name, found through the registry in rules.cc.
class Rule {
 public:
  virtual ~Rule() = default;
  virtual const char* name() const = 0;
  // True when the rule needs a pair that compiled and linked.
  virtual bool needs_link() const { return true; }
  virtual void run(const LintInput& in, DiagnosticSink& sink) const = 0;
};
const std::vector<std::unique_ptr<Rule>>& all_rules();

struct LintResult {
  DiagnosticSink diagnostics;  // sorted by file, line, column
  frontend::CompileResult compiled;
  int errors() const { return diagnostics.errors(); }
  int warnings() const { return diagnostics.warnings(); }
};

LintResult run_lint(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment);

// The uniforms a spec expects, flattened GL-style ("dirLight.on", "pointLights[1].pos").
struct ExpectedUniform {
  std::string name;
  spec::GlslType type;
  std::string role;  // "the directional light's direction", for messages
  Location spec_where;
};
std::vector<ExpectedUniform> expected_uniforms(const spec::Spec& spec);

}  // namespace fiatlux::lint
