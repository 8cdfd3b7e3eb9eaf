#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.h"
#include "common/source.h"
#include "lint/lint.h"
#include "report/lint_report.h"
#include "spec/spec.h"

namespace fiatlux::cli {

void add_lint_command(CLI::App& app, LintOptions& opts) {
  auto* cmd = app.add_subcommand(
      "lint",
      "Check a shader pair against the spec without rendering: compile errors, uniform names and "
      "types, the stage interface. Needs no GL.");
  add_pair_options(*cmd, opts.pair);
  cmd->add_option("--format", opts.format, "Output format: text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  cmd->footer(
      "Exit status: 0 no errors (warnings allowed), 1 errors in the shaders, 2 bad usage or "
      "unreadable input.");
}

int run_lint_command(const LintOptions& opts) {
  auto spec = spec::load_spec(opts.pair.spec.empty() ? default_spec_path() : opts.pair.spec);
  if (!spec) return report_error(spec.error());
  auto vs = load_text_file(opts.pair.vertex, "vertex shader");
  if (!vs) return report_error(vs.error());
  auto fs = load_text_file(opts.pair.fragment, "fragment shader");
  if (!fs) return report_error(fs.error());

  auto result = lint::run_lint(*spec, *vs, *fs);
  if (opts.format == "json") {
    std::cout << report::lint_json(result.diagnostics).dump(2) << "\n";
  } else {
    std::cout << report::lint_text(result.diagnostics, {stdout_is_terminal()});
  }
  return result.errors() > 0 ? kExitFail : kExitPass;
}

}  // namespace fiatlux::cli
