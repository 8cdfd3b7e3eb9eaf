// Synthetic check results for the report tests: no GL, every field chosen.
#pragma once

#include <string>

#include "check/check.h"
#include "common/rule_ids.h"
#include "report/context.h"

namespace fiatlux::report::testing {

inline check::TermResult term(const std::string& id, check::TermStatus status, int failed = 0) {
  check::TermResult t;
  t.id = id;
  t.status = status;
  if (status == check::TermStatus::Skipped) {
    t.skipped_reason = "the spec has no point light";
    return t;
  }
  t.fit.samples = t.fit.decidable = 1024;
  t.fit.failed = failed;
  t.fit.max_abs_error = failed ? 0.25 : 3e-8;
  t.probes = {id + ".probe"};
  if (failed) {
    check::SampleEval w;
    w.probe = id + ".probe";
    w.pixel = 17;
    w.expected = {0.5, 0.25, 0.125};
    w.got = {0.75, 0.25, 0.125};
    w.bound = {1e-6, 1e-6, 1e-6};
    w.ratio = 250000;
    t.fit.worst = w;
  }
  return t;
}

// Diffuse fails (diffuse_unclamped), attenuation is skipped, the rest pass.
inline check::CheckResult failing_result() {
  check::CheckResult r;
  r.verdict = check::Verdict::Fail;
  r.renderer.backend = "stub";
  r.renderer.renderer = "stub renderer";
  r.terms = {
      term("ambient", check::TermStatus::Pass), term("diffuse", check::TermStatus::Fail, 312),
      term("specular", check::TermStatus::Pass), term("attenuation", check::TermStatus::Skipped),
      term("position", check::TermStatus::Pass)};
  check::Diagnosis d;
  d.mistakes = {"diffuse_unclamped"};
  d.explanation = "light from behind subtracts: n·l is not clamped";
  d.hint = "write max(dot(n, l), 0.0)";
  r.terms[1].diagnosis = d;
  r.mistakes = {"diffuse_unclamped"};
  r.lint.diagnostics.report(rules::kUniformUnknown, {"dir/shader.frag", 7, 14},
                            "uniform 'gamma' is not in the spec <& \"quoted\">",
                            "remove it, or ask for it to be added");
  r.timings.total_ms = 1234.4;
  r.timings.lint_ms = 10;
  return r;
}

// The pair does not compile: lint stopped everything; every term failed unrendered.
inline check::CheckResult compile_error_result() {
  check::CheckResult r;
  r.verdict = check::Verdict::Fail;
  r.lint.diagnostics.report(rules::kCompileError, {"dir/shader.frag", 50, 5},
                            "syntax error, unexpected VEC3", "fix this line");
  for (const char* id : {"ambient", "diffuse", "specular", "position"}) {
    check::TermResult t;
    t.id = id;
    t.status = check::TermStatus::Fail;
    t.notes = {"not rendered: the shaders have lint errors"};
    r.terms.push_back(t);
  }
  r.notes = {"lint found errors: nothing was rendered"};
  return r;
}

inline ReportContext context() {
  ReportContext c;
  c.spec_name = "cse167";
  c.vertex_path = "dir/shader.vert";
  c.fragment_path = "dir/shader.frag";
  c.version = "0.1.0";
  return c;
}

}  // namespace fiatlux::report::testing
