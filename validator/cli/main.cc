// fiatlux: validates and autogrades Phong-lighting GLSL shaders. A thin front over the library.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "cli/internal/commands.h"

int main(int argc, char** argv) {
  using namespace fiatlux;
  using namespace fiatlux::cli;
  CLI::App app{"fiatlux: validates and autogrades Phong-lighting GLSL shaders, term by term"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fiatlux " FIATLUX_VERSION);
  LintOptions lint;
  add_lint_command(app, lint);
  CheckCommandOptions check;
  add_check_command(app, check);
  GradeCommandOptions grade;
  add_grade_command(app, grade);
  GradeOneCommandOptions grade_one;
  add_grade_one_command(app, grade_one);
  MergeCommandOptions merge;
  add_merge_command(app, merge);
  SpecCommandOptions spec;
  add_spec_command(app, spec);
  ExplainCommandOptions explain;
  add_explain_command(app, explain);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    if (app.got_subcommand("lint")) return run_lint_command(lint);
    if (app.got_subcommand("check")) return run_check_command(check);
    if (app.got_subcommand("grade")) return run_grade_command(grade);
    if (app.got_subcommand("grade-one")) return run_grade_one_command(grade_one);
    if (app.got_subcommand("merge")) return run_merge_command(merge);
    if (app.got_subcommand("spec")) return run_spec_command(spec);
    if (app.got_subcommand("explain")) return run_explain_command(explain);
  } catch (const std::exception& e) {
    std::cerr << "fiatlux: internal error: " << e.what()
              << "\n  this is a bug in fiatlux, not in the shaders; please report it with the "
                 "input files\n";
    return kExitInternal;
  }
  return kExitUsage;
}
