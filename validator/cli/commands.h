// The CLI's subcommands. Each returns the process exit code:
// 0 pass, 1 the student's shader fails (errors found), 2 bad usage or unreadable input,
// 3 an internal error of fiatlux.
#pragma once

#include <string>

#include "common/expected.h"

namespace CLI {
class App;
}

namespace fiatlux::cli {

enum ExitCode { kExitPass = 0, kExitFail = 1, kExitUsage = 2, kExitInternal = 3 };

// Options shared by the subcommands that read a shader pair.
struct PairOptions {
  std::string spec;  // defaults to the bundled specs/cse167.json
  std::string vertex;
  std::string fragment;
};

void add_pair_options(CLI::App& cmd, PairOptions& opts);
std::string default_spec_path();

// Prints an Error to stderr and returns the exit code its kind calls for.
int report_error(const Error& e);
bool stdout_is_terminal();

struct LintOptions {
  PairOptions pair;
  std::string format = "text";
};
void add_lint_command(CLI::App& app, LintOptions& opts);
int run_lint_command(const LintOptions& opts);

}  // namespace fiatlux::cli

namespace fiatlux::cli {

struct CheckCommandOptions {
  PairOptions pair;
  std::string json_file;  // --json FILE ("-" for stdout)
  std::string backend = "auto";
  int grid = 32;
  bool no_diagnose = false;
};
void add_check_command(CLI::App& app, CheckCommandOptions& opts);
int run_check_command(const CheckCommandOptions& opts);

}  // namespace fiatlux::cli
