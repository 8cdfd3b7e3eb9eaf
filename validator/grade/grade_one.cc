// The child's side of the protocol (docs/GRADING.md): one JSON object per line on stdout.
//   {"record":"lint","lint":{...}}          what lint found, before anything is rendered
//   {"record":"file","name":N,"content":C}  one per requested format
//   {"record":"report","report":{...}}      report.json's object
//   {"record":"done"}                       the result is complete
//   {"record":"oom"}                        operator new failed under the address-space cap
// The parent keeps the lint record when the render that follows hangs or crashes.
#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <new>

#include "grade/alloc_watch.h"
#include "grade/grade.h"
#include "grade/result.h"
#include "grade/submission_files.h"
#include "report/lint_report.h"
#include "spec/scenes.h"

namespace fiatlux::grade {
namespace {

void write_fd1(const char* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(1, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) ::_exit(6);  // the parent is gone
    data += w;
    n -= static_cast<size_t>(w);
  }
}

void emit(const nlohmann::json& record) {
  const std::string line =
      record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  write_fd1(line.data(), line.size());
}

constexpr const char kOomLine[] = "{\"record\":\"oom\"}\n";
constexpr int kOomExit = 4;

// No allocation here: the heap is what ran out.
[[noreturn]] void out_of_memory() {
  write_fd1(kOomLine, sizeof kOomLine - 1);
  ::_exit(kOomExit);
}

void emit_result(const check::CheckResult& result, const std::vector<std::string>& formats,
                 const report::ReportContext& context) {
  // The measured cost varies from run to run: it goes into report.json's timings, and the graded
  // files (text, PrairieLearn, ...) show only what is the same every time (docs/GRADING.md).
  const check::CheckResult shown = without_measured_cost(result);
  for (auto& [name, content] : render_formats(shown, formats, context))
    emit({{"record", "file"}, {"name", name}, {"content", content}});
  emit({{"record", "report"}, {"report", make_report(result, context.points, context.scoring)}});
  emit({{"record", "done"}});
}

}  // namespace

int run_grade_one(const GradeOneOptions& opts) {
  std::set_new_handler(out_of_memory);
  if (!kAddressSanitizer) install_crash_handlers(kOomLine, kOomExit);  // ASan reports its own
  auto spec = spec::load_spec(opts.spec);
  if (spec && !opts.scene.empty()) spec = spec::select_scene(*spec, opts.scene);
  if (!spec) {
    std::cerr << "fiatlux grade-one: " << spec.error().format() << "\n";
    return 3;
  }
  auto kind = gl::parse_backend_kind(opts.backend);
  auto quality = check::parse_quality(opts.quality);
  if (!kind || !quality) {
    std::cerr << "fiatlux grade-one: " << (!kind ? kind.error() : quality.error()).format() << "\n";
    return 2;
  }
  if (::chdir(opts.submission.c_str()) != 0) {
    std::cerr << "fiatlux grade-one: cannot enter the submission folder\n";
    return 2;
  }
  // Names relative to the submission: reports read "shader.frag:3:7", wherever the class lives.
  // No link is followed and nothing but the submission's own plain files is read.
  auto vs = load_submission_file(".", spec->vertex_file, "vertex shader");
  auto fs = vs ? load_submission_file(".", spec->fragment_file, "fragment shader") : vs;
  if (!vs || !fs) {
    const Error& e = !vs ? vs.error() : fs.error();
    emit_result(error_result(unrendered_template(*spec), e.message, {}), opts.formats,
                report_context(*spec, nullptr, nullptr, opts.version));
    return 0;
  }
  auto lint = lint::run_lint(*spec, *vs, *fs);
  emit({{"record", "lint"}, {"lint", report::lint_json(lint.diagnostics)}});

  check::CheckOptions copt;
  copt.backend = *kind;
  copt.quality = *quality;
  copt.keep_samples = formats_need_samples(opts.formats);
  copt.parallel = !opts.serial;
  copt.lint = &lint;
  copt.driver_second_opinion = !over_expansion_budget(lint.diagnostics);
  const auto result = check::run_check(*spec, *vs, *fs, copt);
  emit_result(result, opts.formats, report_context(*spec, &*vs, &*fs, opts.version));
  // Everything went out through write(2). Skip the GL driver's teardown: it is the parent's
  // business when this process ends, and a teardown that hung would run into the deadline.
  ::_exit(0);
}

}  // namespace fiatlux::grade
