#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.h"
#include "common/source.h"
#include "hostlint/hostlint.h"
#include "lint/lint.h"
#include "report/lint_report.h"
#include "report/sarif.h"
#include "spec/spec.h"

namespace fiatlux::cli {

void add_lint_command(CLI::App& app, LintOptions& opts) {
  auto* cmd = app.add_subcommand(
      "lint",
      "Check a shader pair against the spec without rendering: compile errors, uniform names and "
      "types, the stage interface. Needs no GL.");
  add_pair_options(*cmd, opts.pair);
  cmd->add_option("--format", opts.format,
                  "Output format: text (default), json, sarif (SARIF 2.1.0, for code scanning) or "
                  "github (GitHub Actions annotations)")
      ->check(CLI::IsMember({"text", "json", "sarif", "github"}));
  cmd->add_option("--host", opts.host,
                  "C++ sources (files, or folders walked for .cpp .cc .cxx .h .hpp) whose uniform "
                  "and attribute lookups are checked against the shaders and the spec");
  cmd->footer(
      "Exit status: 0 no errors (warnings allowed), 1 errors in the shaders (or, with --host, in "
      "the host code's lookups), 2 bad usage or unreadable input.");
}

int run_lint_command(const LintOptions& opts) {
  auto pair = load_pair(opts.pair);
  if (!pair) return report_error(pair.error());
  const auto* spec = &pair->spec;
  const auto* vs = &pair->vertex;
  const auto* fs = &pair->fragment;

  std::vector<SourceFile> host;
  if (!opts.host.empty()) {
    auto loaded = hostlint::load_host_sources(opts.host);
    if (!loaded) return report_error(loaded.error());
    host = std::move(*loaded);
  }

  auto result = lint::run_lint(*spec, *vs, *fs);
  if (!opts.host.empty()) {
    hostlint::run_host_lint(*spec, result.compiled, host, result.diagnostics);
    result.diagnostics.sort();
  }
  if (opts.format == "json") {
    std::cout << report::lint_json(result.diagnostics).dump(2) << "\n";
  } else if (opts.format == "sarif") {
    report::SarifOptions so{FIATLUX_VERSION, lint::rule_catalog(), fs->path};
    if (!opts.host.empty())
      so.rules.insert(so.rules.end(), hostlint::rule_catalog().begin(), hostlint::rule_catalog().end());
    std::cout << report::sarif_json(result.diagnostics, so).dump(2) << "\n";
  } else if (opts.format == "github") {
    std::cout << report::github_annotations(result.diagnostics);
  } else {
    std::cout << report::lint_text(result.diagnostics, {stdout_is_terminal()});
  }
  return result.errors() > 0 ? kExitFail : kExitPass;
}

}  // namespace fiatlux::cli
