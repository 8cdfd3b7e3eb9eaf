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
// The one catalogue entry type, for the shader lint's rules and the host lint's.
struct RuleInfo {
  constexpr RuleInfo(const RuleId& rule, const char* summary_text, const char* description_text)
      : id(rule.id),
        severity(rule.severity),
        summary(summary_text),
        description(description_text) {}
  const char* id;
  Severity severity;  // the default severity: the rule's constant's (common/rule_ids.h)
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
  // The findings that stop a check before rendering (stops_check below); 0 lets it render.
  int stopping() const;
};

LintResult run_lint(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment);

// The uniforms a spec expects, flattened GL-style ("dirLight.on", "pointLights[1].pos").
struct ExpectedUniform {
  std::string name;
  spec::GlslType type;
  std::string role;  // "the directional light's direction", for messages
  Location spec_where;
  std::string semantic;            // the spec's semantic: "direction", "eye", "count", ...
  bool required = false;           // the spec's "required": missing is an error, not a warning
  std::vector<std::string> terms;  // the check's term ids whose output this uniform feeds
  int array_size = 0;  // > 0: a flat light array's member, `uniform vec3 lightPos[4]`
};
std::vector<ExpectedUniform> expected_uniforms(const spec::Spec& spec);

// The term ids (check/score.cc's) a spec uniform of `semantic` feeds: a diagnostic about it may
// explain a failure of one of them. `light` is empty for transforms and the material.
std::vector<std::string> terms_fed_by(const std::string& semantic, const std::string& light);

// The lint findings a check stops at: the pair does not compile or link, or its interface is one
// the harness cannot feed (no fragment output, no position input at the spec's name or location).
// Every other finding is a warning or an error for `fiatlux lint`, and evidence for the check only
// through the output it causes.
bool stops_check(const Diagnostic& d);

}  // namespace fiatlux::lint
