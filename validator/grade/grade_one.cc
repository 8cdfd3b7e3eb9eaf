// The child's side of the protocol (grade/internal/protocol.h, docs/GRADING.md): one JSON object per line
// on stdout, and a watchdog thread that ends the child with a "draw_limit" record when the
// student's draws run past --timeout.
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <iostream>
#include <mutex>
#include <new>
#include <thread>

#include "grade/internal/alloc_watch.h"
#include "check/check.h"
#include "common/embedded.h"
#include "grade/grade.h"
#include "grade/internal/protocol.h"
#include "grade/result.h"
#include "grade/internal/submission_files.h"
#include "report/lint_report.h"
#include "spec/scenes.h"

namespace fiatlux::grade {
namespace {

void write_fd1(const char* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(1, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) ::_exit(kExitParentGone);
    data += w;
    n -= static_cast<size_t>(w);
  }
}

// One record at a time: the watchdog's last record must not tear the line the check is writing.
std::mutex& emit_lock() {
  static std::mutex m;
  return m;
}

void emit(const nlohmann::json& record) {
  const std::string line =
      record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::lock_guard<std::mutex> hold(emit_lock());
  write_fd1(line.data(), line.size());
}

constexpr const char kOomLine[] = "{\"record\":\"oom\"}\n";

// No allocation here: the heap is what ran out.
[[noreturn]] void out_of_memory() {
  write_fd1(kOomLine, sizeof kOomLine - 1);
  ::_exit(kExitOutOfMemory);
}

// Watches the student's draw time (gl/draw_clock.h) from a thread of its own: a draw that never
// returns (an endless loop in the shader) is seen while it runs. Past the limit the child writes
// the draw_limit record and ends at once; the GL driver's threads go with it.
class DrawWatchdog {
 public:
  DrawWatchdog(const gl::DrawClock& clock, double limit_s) : clock_(clock), limit_s_(limit_s) {
    if (limit_s_ > 0) thread_ = std::thread([this] { watch(); });
  }
  ~DrawWatchdog() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void watch() {
    while (!stop_) {
      const double spent = clock_.spent_s();
      if (spent > limit_s_) {
        emit(
            {{protocol::kRecord, protocol::kDrawLimit}, {"limit_s", limit_s_}, {"spent_s", spent}});
        ::_exit(kExitDrawLimit);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  const gl::DrawClock& clock_;
  const double limit_s_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

void emit_result(const check::CheckResult& result, const std::vector<std::string>& formats,
                 const report::ReportContext& context) {
  // The measured cost varies from run to run: it goes into report.json's timings, and the graded
  // files (text, PrairieLearn, ...) show only what is the same every time (docs/GRADING.md).
  const check::CheckResult shown = without_measured_cost(result);
  for (auto& [name, content] : render_formats(shown, formats, context))
    emit({{protocol::kRecord, protocol::kFile}, {"name", name}, {"content", content}});
  emit({{protocol::kRecord, protocol::kReport},
        {"report", make_report(result, context.points, context.scoring)}});
  emit({{protocol::kRecord, protocol::kDone}});
}

}  // namespace

int run_grade_one(const GradeOneOptions& opts) {
  std::set_new_handler(out_of_memory);
  // ASan reports its own crashes.
  if (!kAddressSanitizer) install_crash_handlers(kOomLine, kExitOutOfMemory);
  auto spec = spec::load_spec(opts.spec);
  if (spec && !opts.scene.empty()) spec = spec::select_scene(*spec, opts.scene);
  if (!spec) {
    std::cerr << "fiatlux grade-one: " << spec.error().format() << "\n";
    return kExitInternal;
  }
  auto kind = gl::parse_backend_kind(opts.backend);
  auto quality = check::parse_quality(opts.quality);
  if (!kind || !quality) {
    std::cerr << "fiatlux grade-one: " << (!kind ? kind.error() : quality.error()).format() << "\n";
    return kExitUsage;
  }
  if (::chdir(opts.submission.c_str()) != 0) {
    std::cerr << "fiatlux grade-one: cannot enter the submission folder\n";
    return kExitUsage;
  }
  // Names relative to the submission: reports read "shader.frag:3:7", wherever the class lives.
  // No link is followed and nothing but the submission's own plain files is read.
  Expected<SourceFile> vs = make_error(ErrorKind::Internal, ""), fs = vs;
  if (spec->vertex_file == spec->fragment_file) {
    // One file holding both stages (the spec's "files": {"both": ...}): split as `check` does.
    auto one = load_submission_file(".", spec->vertex_file, "shader file");
    auto stages = one ? stages_of_file(*one, spec->extract) : Expected<StagePair>(one.error());
    vs = stages ? Expected<SourceFile>(stages->vertex) : Expected<SourceFile>(stages.error());
    fs = stages ? Expected<SourceFile>(stages->fragment) : vs;
  } else {
    vs = load_submission_file(".", spec->vertex_file, "vertex shader");
    fs = vs ? load_submission_file(".", spec->fragment_file, "fragment shader") : vs;
  }
  if (!vs || !fs) {
    const Error& e = !vs ? vs.error() : fs.error();
    emit_result(error_result(unrendered_template(*spec), e.message, {}), opts.formats,
                report_context(*spec, nullptr, nullptr, opts.version));
    return kExitOk;
  }
  for (auto* stage : {&*vs, &*fs})  // the host's macros, as the spec gives them
    stage->defines.insert(stage->defines.end(), spec->defines.begin(), spec->defines.end());
  auto lint = lint::run_lint(*spec, *vs, *fs);
  emit({{protocol::kRecord, protocol::kLint}, {"lint", report::lint_json(lint.diagnostics)}});

  check::CheckOptions copt;
  copt.backend = *kind;
  copt.quality = *quality;
  copt.keep_samples = formats_need_samples(opts.formats);
  copt.parallel = !opts.serial;
  copt.lint = &lint;
  copt.driver_second_opinion = !over_expansion_budget(lint.diagnostics);
  gl::DrawClock draw_clock;
  copt.draw_clock = &draw_clock;
  check::CheckResult result;
  {
    DrawWatchdog watchdog(draw_clock, opts.draw_limit_s);
    result = check::run_check(*spec, *vs, *fs, copt);
  }
  emit_result(result, opts.formats, report_context(*spec, &*vs, &*fs, opts.version));
  // Everything went out through write(2). Skip the GL driver's teardown: it is the parent's
  // business when this process ends, and a teardown that hung would run into the deadline.
  ::_exit(kExitOk);
}

}  // namespace fiatlux::grade
