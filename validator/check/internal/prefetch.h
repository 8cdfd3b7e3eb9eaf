// What a check does beside the driver's work, on a second thread (CheckOptions::parallel): the lint
// while the GL context is made; then, when the lint lets the check render, the mesh probes'
// capture pass in a context of its own (harness/capture.h, whose JIT compile then overlaps the
// student's), the exact model's prediction for every point sample and the SPIR-V count. None of it
// depends on the student's program running, so the result is the same on one thread; only the time
// differs. Internal to check/.
#pragma once

#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "check/check.h"
#include "check/internal/check_steps.h"
#include "harness/capture.h"

namespace fiatlux::check {

struct Linted {
  lint::LintResult lint;
  double ms = 0.0;
};

struct Beside {
  std::unique_ptr<harness::CaptureJob> captures;  // none: the caller draws the captures itself
  std::vector<std::vector<Prediction>> exact;     // per catalogue probe
  ShaderCost cost;
  double cost_ms = 0.0;
};

class Prefetch {
 public:
  // Starts the work, on a thread of its own when options.parallel and one can be had, else on
  // the caller's thread at the first ask. `capture_kind`: the backend kind the captures are drawn
  // on beside (none: the caller draws them). Every reference must outlive the Prefetch.
  Prefetch(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
           const CheckOptions& options, const Plan& plan,
           std::optional<gl::BackendKind> capture_kind);
  Prefetch(const Prefetch&) = delete;
  Prefetch& operator=(const Prefetch&) = delete;

  bool overlapped() const { return overlapped_; }  // the work runs on a thread of its own
  Linted lint();                                   // waits for the lint; once
  Beside& side();  // waits for the rest (nothing when the lint stops the check); idempotent

 private:
  // Declared before the work, which sets it: a worker that starts late still finds it.
  std::promise<Linted> lint_promise_;
  std::future<Linted> lint_done_;
  std::future<Beside> work_;
  bool overlapped_ = false;
  std::optional<Beside> side_;
};

}  // namespace fiatlux::check
