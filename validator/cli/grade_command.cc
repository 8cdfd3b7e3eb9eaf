// `fiatlux grade`, `fiatlux merge` and the hidden `fiatlux grade-one` (the child each submission is
// graded in). The work is in validator/grade; docs/GRADING.md is the manual.
#include <CLI/CLI.hpp>

#include "check/check.h"
#include "cli/internal/commands.h"
#include "grade/grade.h"

namespace fiatlux::cli {

void add_grade_command(CLI::App& app, GradeCommandOptions& opts) {
  auto* cmd = app.add_subcommand(
      "grade",
      "Grade every submission folder under --submissions, each in its own child process with a "
      "timeout and memory cap; write OUT/<name>/report.json and OUT/summary.{csv,json}. A rerun "
      "skips what is graded.");
  cmd->add_option("--spec", opts.spec,
                  "The light-model spec (JSON). Default: the bundled cse167.json");
  cmd->add_option("--submissions", opts.submissions,
                  "A folder holding one folder per student (the shader pair inside)")
      ->required();
  cmd->add_option("--out", opts.out, "Where results go (created)")->required();
  cmd->add_option("--jobs,-j", opts.jobs, "Submissions graded at once (default: the CPUs)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--timeout", opts.timeout_s,
                  "Seconds the GL driver may spend on the student's shaders (building and drawing "
                  "them: rasteriser or GPU time, measured in the child; default 10). Past it the "
                  "submission fails: its shader "
                  "did not finish")
      ->check(CLI::Range(0.1, 86400.0));
  cmd->add_option("--wall-limit", opts.wall_limit_s,
                  "Wall-clock safety limit for all of one submission's grading (default 6 x "
                  "--timeout). Past it the result is an error, regraded once alone after the "
                  "batch")
      ->check(CLI::Range(0.0, 864000.0));
  cmd->add_option("--memory", opts.memory_mb,
                  "Address-space cap per submission in MB, 0 for none (default 2048)")
      ->check(CLI::Range(0, 1 << 20));
  cmd->add_option("--format", opts.formats,
                  "Formats to write besides report.json: text, gradescope, prairielearn, junit, "
                  "html (comma-separated or repeated)")
      ->delimiter(',');
  cmd->add_flag("--force", opts.force, "Regrade submissions that already have a result");
  cmd->add_flag("--retry-errors", opts.retry_errors,
                "Regrade submissions whose result is an error (timed out, crashed, ...)");
  cmd->add_option("--shard", opts.shard,
                  "Grade only slice I of N (0 ≤ I < N), by a stable hash of the name; see merge");
  cmd->add_option("--backend", opts.backend, "GL backend: auto, egl, egl-device, osmesa")
      ->check(CLI::IsMember({"auto", "egl", "egl-device", "osmesa"}));
  cmd->add_option("--quality", opts.quality, "quick, standard (default) or thorough (see check)")
      ->check(CLI::IsMember({"quick", "standard", "thorough"}));
  cmd->add_option("--scene", opts.scene,
                  "A scene of the spec (a stage of the assignment): lint, check and score only "
                  "its lights and terms");
  cmd->add_flag("--quiet,-q", opts.quiet, "No progress and no closing table");
  cmd->footer(
      "Exit status: 0 every selected submission has a result (whatever it scored), 2 bad usage "
      "(or another grader on the same --out), 3 the grader's own failure (the out folder takes "
      "no file, no temporary folder, no GL driver, ...: those submissions stay pending, rerun to "
      "grade them), 128+N stopped by signal N (rerun to finish).");
}

void add_grade_one_command(CLI::App& app, GradeOneCommandOptions& opts) {
  auto* cmd = app.add_subcommand("grade-one", "");  // hidden: what `grade` runs per submission
  cmd->group("");
  cmd->add_option("--spec", opts.spec)->required();
  cmd->add_option("--submission", opts.submission)->required();
  cmd->add_option("--format", opts.formats);
  cmd->add_option("--backend", opts.backend);
  cmd->add_option("--quality", opts.quality);
  cmd->add_option("--version-text", opts.version);
  cmd->add_option("--scene", opts.scene);
  cmd->add_flag("--serial", opts.serial);
  cmd->add_option("--draw-limit", opts.draw_limit_s);
}

void add_merge_command(CLI::App& app, MergeCommandOptions& opts) {
  auto* cmd = app.add_subcommand(
      "merge", "Combine the outputs of `fiatlux grade --shard` runs into one folder and summary");
  cmd->add_option("inputs", opts.inputs, "The shards' --out folders")->required();
  cmd->add_option("--out", opts.out, "The combined output (created)")->required();
}

int run_grade_command(const GradeCommandOptions& opts) {
  grade::GradeOptions g;
  g.spec = opts.spec.empty() ? default_spec_path() : opts.spec;
  g.submissions = opts.submissions;
  g.out = opts.out;
  g.jobs = opts.jobs;
  g.timeout_s = opts.timeout_s;
  g.wall_limit_s = opts.wall_limit_s;
  g.memory_mb = opts.memory_mb;
  g.formats = opts.formats;
  g.force = opts.force;
  g.retry_errors = opts.retry_errors;
  g.backend = opts.backend;
  g.quality = opts.quality;
  g.scene = opts.scene;
  g.version = FIATLUX_VERSION;
  g.quiet = opts.quiet;
  if (!opts.shard.empty() && !grade::parse_shard(opts.shard, g.shard)) {
    std::cerr << "fiatlux grade: error: --shard takes I/N with 0 <= I < N, not '" << opts.shard
              << "'\n";
    return kExitUsage;
  }
  return grade::run_grade(g);
}

int run_grade_one_command(const GradeOneCommandOptions& opts) {
  grade::GradeOneOptions g;
  g.spec = opts.spec;
  g.submission = opts.submission;
  g.formats = opts.formats;
  g.backend = opts.backend;
  g.quality = opts.quality;
  g.scene = opts.scene;
  g.version = opts.version;
  g.serial = opts.serial;
  g.draw_limit_s = opts.draw_limit_s;
  // The child's driver environment, before its check makes a context (the parent's child_env
  // gives it LP_NUM_THREADS=0 already, unless the user chose a number).
  if (auto quality = check::parse_quality(opts.quality))
    set_driver_environment(check::driver_policy(*quality));
  return grade::run_grade_one(g);
}

int run_merge_command(const MergeCommandOptions& opts) {
  grade::MergeOptions m;
  m.inputs = opts.inputs;
  m.out = opts.out;
  return grade::run_merge(m);
}

}  // namespace fiatlux::cli
