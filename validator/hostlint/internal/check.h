// The host rules' internals, shared by check.cc (per file) and check_never_set.cc (all files).
#pragma once

#include <vector>

#include "common/diagnostics.h"
#include "frontend/frontend.h"
#include "hostlint/hostlint.h"
#include "hostlint/internal/programs.h"
#include "hostlint/internal/scanner.h"
#include "lint/lint.h"
#include "spec/spec.h"

namespace fiatlux::hostlint {

// What the per-file rules judge a lookup against.
struct HostContext {
  const frontend::CompileResult& compiled;
  const std::vector<lint::ExpectedUniform>& expected;
  const ProgramIndex& programs;
  const std::vector<OtherPair>& others;
  // `compiled` is the pair's declarations as read without the compiler (it does not compile):
  // only names are judged, not types.
  bool names_only = false;
  const std::optional<std::set<std::string>>* driver_active = nullptr;  // HostLintOptions'
};

// host-name-undeclared, host-name-inactive, host-uniform-type, host-name-unresolved,
// host-lookup-per-frame for one file's scan. A lookup of another program is not judged; one whose
// program is unknown is judged by its name (only a warning when it is like nothing the pair or
// the spec declares, and nothing when another --host-pair pair declares it).
class FileChecker {
 public:
  FileChecker(const HostContext& c, DiagnosticSink& sink)
      : compiled_(c.compiled), expected_(c.expected), context_(c), sink_(sink) {}
  void run(const HostScan& scan);

 private:
  enum class Judge { No, ByName, Own };
  Judge judge(const Lookup& l) const;
  void uniform(const Lookup& l, bool own);
  bool driver_keeps(const frontend::DeclaredUniform& u) const;
  void attribute(const Lookup& l, bool own);
  void undeclared(const Lookup& l, bool own);
  bool whole_struct(const Lookup& l);  // reported: the name is a struct's
  bool past_end(const Lookup& l);      // reported: an index past an array's end
  // "did you mean ...?" with the closest declared names, or "".
  std::string nearest(const std::string& pattern) const;
  void type(const UniformSet& s, const Lookup& l);
  void unresolved(const HostScan& scan);
  void per_frame(const HostScan& scan);

  const frontend::CompileResult& compiled_;
  const std::vector<lint::ExpectedUniform>& expected_;
  const HostContext& context_;
  DiagnosticSink& sink_;
};

// host-uniform-never-set: the spec's uniforms that no lookup of the pair's program (or of an
// unknown one) in any file can reach.
void check_never_set(const HostContext& context, const std::vector<HostScan>& scans,
                     DiagnosticSink& sink);

}  // namespace fiatlux::hostlint
