// The CLI's subcommands. Each returns the process exit code (common/exit_code.h): kExitOk pass,
// kExitFail the student's shader fails (errors found), kExitUsage bad usage or unreadable input,
// kExitInternal an internal error of fiatlux.
#pragma once

#include <string>
#include <vector>

#include "common/exit_code.h"
#include "common/expected.h"
#include "common/source.h"
#include "gl/environment.h"
#include "spec/spec.h"

namespace CLI {
class App;
}

namespace fiatlux::cli {

// Options shared by the subcommands that read a shader pair.
struct PairOptions {
  std::string spec;   // defaults to the bundled specs/cse167.json
  std::string scene;  // a scene of the spec (spec/scenes.h); empty: the whole spec
  std::string vertex;
  std::string fragment;
  std::vector<std::string> defines;  // --define NAME=VALUE, over the spec's "defines"
  std::string extract;               // --extract js|html: the stages inside a script or page
};

void add_pair_options(CLI::App& cmd, PairOptions& opts);
// The fragment shader may be left out (one file holding both stages), so an option taking any
// number of values written before the shaders (`lint --host a.cpp VERT FRAG`) takes the vertex
// shader too: when the one shader left is not a combined file, its last value is given back as
// the vertex shader.
void reclaim_positional(std::vector<std::string>& greedy, PairOptions& pair);
// The spec the options name (the bundled default when none), restricted to --scene if given.
Expected<spec::Spec> load_pair_spec(const PairOptions& opts);

// The spec and both shaders, each read safely (common/source.h); the first failure is returned.
struct LoadedPair {
  spec::Spec spec;
  SourceFile vertex, fragment;
};
Expected<LoadedPair> load_pair(const PairOptions& opts);
std::string default_spec_path();

// Prints an Error to stderr and returns the exit code its kind calls for.
int report_error(const Error& e);
bool stdout_is_terminal();
// Sets the driver environment (gl/environment.h) the way `policy` asks, where the user chose
// nothing: called by each command before it makes a GL context, while one thread runs.
void set_driver_environment(const gl::DriverPolicy& policy);

struct LintOptions {
  PairOptions pair;
  std::string format = "text";
  std::vector<std::string> host;        // --host: C++ files or folders to cross-check (lint --host)
  std::vector<std::string> host_pairs;  // --host-pair VERT,FRAG: the project's other programs
};
void add_lint_command(CLI::App& app, LintOptions& opts);
int run_lint_command(const LintOptions& opts);

}  // namespace fiatlux::cli

namespace fiatlux::cli {

struct CheckCommandOptions {
  PairOptions pair;
  std::string json_file;  // --json FILE ("-" for stdout)
  // Report files (report/): --gradescope, --prairielearn, --junit, --html ("-" for stdout).
  std::string gradescope_file, prairielearn_file, junit_file, html_file;
  std::string backend = "auto";
  std::string quality = "standard";
  int grid = 0;
  bool no_diagnose = false;
  bool serial = false;  // check::CheckOptions::parallel off
};
void add_check_command(CLI::App& app, CheckCommandOptions& opts);
int run_check_command(const CheckCommandOptions& opts);

// `grade`, `merge` and the hidden `grade-one` (grade_command.cc; validator/grade does the work).
struct GradeCommandOptions {
  std::string spec, submissions, out, shard, backend = "auto", quality = "standard", scene;
  int jobs = 0, memory_mb = 2048;
  double timeout_s = 10, wall_limit_s = 0;
  std::vector<std::string> formats;
  bool force = false, retry_errors = false, quiet = false;
};
void add_grade_command(CLI::App& app, GradeCommandOptions& opts);
int run_grade_command(const GradeCommandOptions& opts);
struct GradeOneCommandOptions {
  std::string spec, submission, backend = "auto", quality = "standard", version, scene;
  std::vector<std::string> formats;
  bool serial = false;
  double draw_limit_s = 0;
};
void add_grade_one_command(CLI::App& app, GradeOneCommandOptions& opts);
int run_grade_one_command(const GradeOneCommandOptions& opts);
struct MergeCommandOptions {
  std::vector<std::string> inputs;
  std::string out;
};
void add_merge_command(CLI::App& app, MergeCommandOptions& opts);
int run_merge_command(const MergeCommandOptions& opts);

// `explain OUT/NAME/report.json [TERM]` (explain_command.cc; grade/explain.h does the work).
struct ExplainCommandOptions {
  std::string report, term;
};
void add_explain_command(CLI::App& app, ExplainCommandOptions& opts);
int run_explain_command(const ExplainCommandOptions& opts);

// `spec init --from VERT FRAG` (spec_command.cc; validator/draft does the mapping).
struct SpecCommandOptions {
  std::vector<std::string> from;  // VERT FRAG
  std::string like, out, name, backend = "auto", quality = "standard";
  bool no_check = false;
};
void add_spec_command(CLI::App& app, SpecCommandOptions& opts);
int run_spec_command(const SpecCommandOptions& opts);

}  // namespace fiatlux::cli
