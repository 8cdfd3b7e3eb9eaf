// The host rules' internals, shared by check.cc (per file) and check_never_set.cc (all files).
#pragma once

#include <vector>

#include "common/diagnostics.h"
#include "frontend/frontend.h"
#include "hostlint/scanner.h"
#include "lint/lint.h"
#include "spec/spec.h"

namespace fiatlux::hostlint {

// host-name-undeclared, host-name-inactive, host-uniform-type, host-name-unresolved,
// host-lookup-per-frame for one file's scan.
class FileChecker {
 public:
  FileChecker(const frontend::CompileResult& compiled,
              const std::vector<lint::ExpectedUniform>& expected, DiagnosticSink& sink)
      : compiled_(compiled), expected_(expected), sink_(sink) {}
  void run(const HostScan& scan);

 private:
  void uniform(const Lookup& l);
  void attribute(const Lookup& l);
  void undeclared(const Lookup& l);
  void type(const UniformSet& s, const Lookup& l);
  void per_frame(const HostScan& scan);

  const frontend::CompileResult& compiled_;
  const std::vector<lint::ExpectedUniform>& expected_;
  DiagnosticSink& sink_;
};

// host-uniform-never-set: the spec's uniforms that no lookup of any file names.
void check_never_set(const std::vector<lint::ExpectedUniform>& expected,
                     const frontend::CompileResult& compiled, const std::vector<HostScan>& scans,
                     DiagnosticSink& sink);

}  // namespace fiatlux::hostlint
