#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

#include "check/check.h"
#include "cli/commands.h"
#include "report/check_report.h"

namespace fiatlux::cli {

void add_check_command(CLI::App& app, CheckCommandOptions& opts) {
  auto* cmd = app.add_subcommand(
      "check",
      "Lint, then render probe scenes with the shader pair in a headless GL driver and check "
      "every lighting term against a double-precision reference, naming the mistake when a term "
      "fails.");
  add_pair_options(*cmd, opts.pair);
  cmd->add_option("--json", opts.json_file, "Also write the result as JSON to FILE (- for stdout)");
  cmd->add_option("--backend", opts.backend,
                  "GL backend: auto (EGL, then OSMesa), egl, egl-device (a GPU), osmesa")
      ->check(CLI::IsMember({"auto", "egl", "egl-device", "osmesa"}));
  cmd->add_option("--grid", opts.grid, "Samples per side of each probe (default 32)")
      ->check(CLI::Range(4, 256));
  cmd->add_flag("--no-diagnose", opts.no_diagnose, "Do not try to name the mistake");
  cmd->footer(
      "Exit status: 0 every term passes, 1 a term fails (or the shaders do not compile), 2 bad "
      "usage or unreadable input, 3 an internal error (no GL driver, or a bug in fiatlux).");
}

int run_check_command(const CheckCommandOptions& opts) {
  auto spec = spec::load_spec(opts.pair.spec.empty() ? default_spec_path() : opts.pair.spec);
  if (!spec) return report_error(spec.error());
  auto vs = load_text_file(opts.pair.vertex, "vertex shader");
  if (!vs) return report_error(vs.error());
  auto fs = load_text_file(opts.pair.fragment, "fragment shader");
  if (!fs) return report_error(fs.error());
  auto kind = gl::parse_backend_kind(opts.backend);
  if (!kind) return report_error(kind.error());

  check::CheckOptions copt;
  copt.backend = *kind;
  copt.grid = opts.grid;
  copt.diagnose = !opts.no_diagnose;
  auto result = check::run_check(*spec, *vs, *fs, copt);

  const bool json_to_stdout = opts.json_file == "-";
  if (!json_to_stdout) std::cout << report::check_text(result, {stdout_is_terminal()});
  if (!opts.json_file.empty()) {
    const std::string text = report::check_json(result).dump(2) + "\n";
    if (json_to_stdout) {
      std::cout << text;
    } else {
      std::ofstream out(opts.json_file);
      if (!out || !(out << text)) {
        std::cerr << "fiatlux: error: cannot write '" << opts.json_file << "'\n";
        return kExitUsage;
      }
    }
  }
  if (result.verdict == "error") {
    std::cerr << "fiatlux: error: " << result.error
              << "\n  hint: fiatlux check needs a GL driver: install Mesa (make deps) or try "
                 "--backend osmesa\n";
    return kExitInternal;
  }
  return result.verdict == "pass" ? kExitPass : kExitFail;
}

}  // namespace fiatlux::cli
