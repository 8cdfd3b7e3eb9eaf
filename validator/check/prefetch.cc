#include "check/internal/prefetch.h"

#include <chrono>

namespace fiatlux::check {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

Prefetch::Prefetch(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                   const CheckOptions& options, const Plan& plan,
                   std::optional<gl::BackendKind> capture_kind)
    : lint_done_(lint_promise_.get_future()) {
  auto work = [this, &spec, &vertex, &fragment, &options, &plan, capture_kind]() {
    Beside b;
    auto t0 = Clock::now();
    bool clean = false;
    try {
      Linted l{options.lint ? *options.lint : lint::run_lint(spec, vertex, fragment), 0.0};
      l.ms = ms_since(t0);
      clean = l.lint.stopping() == 0;
      lint_promise_.set_value(std::move(l));
    } catch (...) {
      lint_promise_.set_exception(std::current_exception());  // rethrown by lint()
      return b;
    }
    if (!clean) return b;
    if (!plan.captured.empty() && capture_kind)
      b.captures = std::make_unique<harness::CaptureJob>(*capture_kind, plan.captured);
    for (const auto& probe : plan.catalogue) b.exact.push_back(predict_exact(probe, plan.settings));
    t0 = Clock::now();
    if (options.cost) count_spirv(vertex, fragment, b.cost);
    b.cost_ms = ms_since(t0);
    return b;
  };
  const auto policy =
      options.parallel ? std::launch::async | std::launch::deferred : std::launch::deferred;
  work_ = std::async(policy, std::move(work));
  overlapped_ = work_.wait_for(std::chrono::seconds(0)) != std::future_status::deferred;
}

Linted Prefetch::lint() {
  if (!overlapped_) work_.wait();  // deferred: run it all now, on this thread
  return lint_done_.get();
}

Beside& Prefetch::side() {
  if (!side_) side_ = work_.get();
  return *side_;
}

}  // namespace fiatlux::check
