#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <optional>
#include <utility>
#include <vector>

#include "check/check.h"
#include "cli/internal/commands.h"
#include "report/atomic_write.h"
#include "report/check_report.h"
#include "report/formats.h"
#include "common/strings.h"
#include "grade/result.h"
#include "grade/sandbox.h"

namespace fiatlux::cli {

void add_check_command(CLI::App& app, CheckCommandOptions& opts) {
  auto* cmd = app.add_subcommand(
      "check",
      "Lint, then render probe scenes with the shader pair in a headless GL driver and check "
      "every lighting term against a double-precision reference, naming the mistake when a term "
      "fails.");
  add_pair_options(*cmd, opts.pair);
  cmd->add_option("--json", opts.json_file, "Also write the result as JSON to FILE (- for stdout)");
  cmd->add_option("--gradescope", opts.gradescope_file,
                  "Also write Gradescope's results.json to FILE: a test per term, points from the "
                  "spec's \"points\"");
  cmd->add_option("--prairielearn", opts.prairielearn_file,
                  "Also write PrairieLearn's external-grader results.json to FILE (with renders)");
  cmd->add_option("--junit", opts.junit_file,
                  "Also write JUnit XML to FILE: a testcase per term, for CI test reports");
  cmd->add_option("--html", opts.html_file,
                  "Also write a self-contained HTML report to FILE: terms, renders, plots, lint");
  cmd->add_option("--backend", opts.backend,
                  "GL backend: auto (EGL, then OSMesa), egl, egl-device (a GPU), osmesa")
      ->check(CLI::IsMember({"auto", "egl", "egl-device", "osmesa"}));
  cmd->add_option("--quality", opts.quality,
                  "quick (point probes, 16x16), standard (default: every probe, 32x32, mesh "
                  "probes) or thorough (64x64, the extreme probes)")
      ->check(CLI::IsMember({"quick", "standard", "thorough"}));
  cmd->add_option("--grid", opts.grid, "Samples per side of each probe (default: the quality's)")
      ->check(CLI::Range(4, 256));
  cmd->add_flag("--no-diagnose", opts.no_diagnose, "Do not try to name the mistake");
  cmd->add_flag("--serial", opts.serial,
                "Everything on one thread: no second thread or GL context beside the check's "
                "(slower on an idle machine; the same result)");
  cmd->footer(
      "Exit status: 0 every term passes, 1 a term fails (or the shaders do not compile), 2 bad "
      "usage or unreadable input, 3 an internal error (no GL driver, or a bug in fiatlux).");
}

namespace {

// Each output flag's format (report/formats.h) and FILE.
using Outputs = std::vector<std::pair<const report::ReportFormat*, const std::string*>>;

// Prints the summary (unless an output goes to stdout), writes every output FILE, and gives the
// exit status.
int finish_check(const check::CheckResult& result, bool crashed, const Outputs& outputs,
                 bool to_stdout, const report::ReportContext& context) {
  if (!to_stdout) std::cout << report::check_text(result, {stdout_is_terminal()}, context);
  for (const auto& [format, file] : outputs) {
    if (file->empty()) continue;
    if (auto written = report::write_file_atomic(*file, format->write(result, context)); !written)
      return report_error(written.error());
  }
  if (result.verdict == check::Verdict::Error) {
    std::cerr << "fiatlux: error: " << visible_text(result.error) << "\n  hint: "
              << (crashed ? "the compiler or the GL driver crashed on these shaders: "
                            "simplify the code changed last, or try --backend osmesa"
                          : "fiatlux check needs a GL driver: install Mesa (make deps) "
                            "or try --backend osmesa")
              << "\n";
    return static_cast<int>(kExitInternal);
  }
  return static_cast<int>(result.verdict == check::Verdict::Pass ? kExitOk : kExitFail);
}

// The compiler and the GL driver run in a child process: a crash there (a stack overflow in
// Mesa on a 60000-term expression, a driver bug) becomes verdict "error" and exit status 3 with
// a message, never a signal. The child reports its exit status on a pipe once every output is
// written, so a crash in the driver's teardown after that changes nothing. `finish(result,
// crashed)` reports a result.
template <typename Finish>
int check_in_child(const spec::Spec& spec, const SourceFile& vs, const SourceFile& fs,
                   check::CheckOptions copt, Finish finish) {
  std::cout.flush();
  std::cerr.flush();
  int done[2];
  if (::pipe2(done, O_CLOEXEC) != 0) return finish(check::run_check(spec, vs, fs, copt), false);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(done[0]);
    ::close(done[1]);
    return finish(check::run_check(spec, vs, fs, copt), false);
  }
  if (child == 0) {
    ::close(done[0]);
    // A shader over the macro budget is not handed to the driver's preprocessor either. Only a
    // pair with a #define can be: the others keep the lint on the check's second thread.
    std::optional<lint::LintResult> lint;
    if (vs.text.find("#define") != std::string::npos ||
        fs.text.find("#define") != std::string::npos) {
      lint = lint::run_lint(spec, vs, fs);
      copt.lint = &*lint;
      copt.driver_second_opinion = !grade::over_expansion_budget(lint->diagnostics);
    }
    const int code = finish(check::run_check(spec, vs, fs, copt), false);
    std::cout.flush();
    std::cerr.flush();
    const unsigned char byte = static_cast<unsigned char>(code);
    while (::write(done[1], &byte, 1) < 0 && errno == EINTR) {
    }
    ::close(done[1]);
    return code;
  }
  ::close(done[1]);
  unsigned char byte = 0;
  ssize_t n;
  while ((n = ::read(done[0], &byte, 1)) < 0 && errno == EINTR) {
  }
  ::close(done[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (n == 1) return byte;  // every output was written
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  // Every term the spec calls for, failed with the reason, exactly as a grade child's crash.
  const std::string why = "the check crashed (" +
                          grade::signal_name(WIFSIGNALED(status) ? WTERMSIG(status) : 0) +
                          ") in the compiler or the GL driver";
  return finish(grade::error_result(grade::unrendered_template(spec), why, {}, true), true);
}

}  // namespace

int run_check_command(const CheckCommandOptions& opts) {
  auto pair = load_pair(opts.pair);
  if (!pair) return report_error(pair.error());
  const auto& spec = pair->spec;
  const auto& vs = pair->vertex;
  const auto& fs = pair->fragment;
  auto kind = gl::parse_backend_kind(opts.backend);
  if (!kind) return report_error(kind.error());

  check::CheckOptions copt;
  copt.backend = *kind;
  copt.grid = opts.grid;
  copt.quality = *check::parse_quality(opts.quality);
  copt.diagnose = !opts.no_diagnose;
  copt.parallel = !opts.serial;

  // Every output FILE; at most one may be "-" (stdout), and then the text summary is not printed.
  const Outputs outputs = {{report::find_format("json"), &opts.json_file},
                           {report::find_format("gradescope"), &opts.gradescope_file},
                           {report::find_format("prairielearn"), &opts.prairielearn_file},
                           {report::find_format("junit"), &opts.junit_file},
                           {report::find_format("html"), &opts.html_file}};
  int to_stdout = 0;
  for (const auto& [format, file] : outputs) {
    to_stdout += *file == "-";
    if (!file->empty() && format->needs_samples) copt.keep_samples = true;
  }
  if (to_stdout > 1)
    return report_error(make_error(ErrorKind::Usage, "only one output can go to stdout ('-')", {},
                                   "give the others a file name"));

  report::ReportContext context;
  context.spec_name = spec.name;
  context.vertex_path = vs.path;
  context.fragment_path = fs.path;
  context.vertex = &vs;
  context.fragment = &fs;
  context.points = spec.points;
  context.scoring = spec.scoring;
  context.version = FIATLUX_VERSION;
  set_driver_environment(check::driver_policy(copt.quality));
  return check_in_child(spec, vs, fs, copt, [&](const check::CheckResult& result, bool crashed) {
    return finish_check(result, crashed, outputs, to_stdout > 0, context);
  });
}

}  // namespace fiatlux::cli
