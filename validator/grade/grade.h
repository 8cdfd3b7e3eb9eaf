// `fiatlux grade`: grades a class's untrusted submissions, each in its own child process with a
// wall-clock timeout and memory, CPU and core caps, writing every result atomically so that a run
// can be stopped, killed or sharded and still lose nothing. `fiatlux merge` joins shard outputs.
// The design (isolation, the child protocol, what a crash keeps) is in docs/GRADING.md.
#pragma once

#include <string>
#include <vector>

#include "common/exit_code.h"

namespace fiatlux::grade {

// `run_grade` and `run_merge` return common/exit_code.h's codes (kExitOk, kExitUsage,
// kExitInternal), or signal_exit_status of the SIGINT or SIGTERM that stopped a grading (what was
// done is kept, the summary reflects it); `run_grade_one` the child's (grade/internal/protocol.h).
inline constexpr double kWallLimitFactor = 6;

struct Shard {
  int index = 0;  // 0 ≤ index < count
  int count = 1;
};

struct GradeOptions {
  std::string spec;         // the light-model spec (required)
  std::string submissions;  // a folder of submission folders
  std::string out;          // where results go
  int jobs = 0;             // 0: the CPUs this process may run on
  // The most seconds the GL driver may spend building and drawing the student's shaders (its GPU or
  // rasteriser time, counted by
  // the child: a loaded machine does not shorten it). Past it the submission fails: its shader
  // did not finish.
  double timeout_s = 10;
  // The safety net for fiatlux's own work on one submission (wall clock of the whole child); 0:
  // kWallLimitFactor × timeout_s. Past it the result is an error, regraded once alone (--jobs 1)
  // after the batch before it is reported.
  double wall_limit_s = 0;
  int memory_mb = 2048;              // RLIMIT_AS per submission (0: no cap)
  std::vector<std::string> formats;  // besides report.json: "text", ...
  bool force = false;                // regrade submissions that already have a result
  bool retry_errors = false;  // regrade submissions whose result is an error (timeout, crash, ...)
  Shard shard;
  std::string backend = "auto";
  std::string quality = "standard";         // check::Quality: quick | standard | thorough
  std::string scene;                        // a scene of the spec; empty: the whole spec
  std::string version;                      // fiatlux's, for the report formats
  std::string self_exe = "/proc/self/exe";  // the binary that runs `grade-one`
  bool quiet = false;                       // no progress on stderr
};

int run_grade(const GradeOptions& options);

// The child's side: grades one submission folder and writes the records of the protocol (one JSON
// object per line) to stdout. Run by `fiatlux grade-one`, never by people.
struct GradeOneOptions {
  std::string spec;
  std::string submission;
  std::vector<std::string> formats;
  std::string backend = "auto";
  std::string quality = "standard";
  std::string scene;
  std::string version;
  // CheckOptions::parallel off. The runner always asks for it: a grade's parallelism is across
  // submissions, and each child keeps to one thread and one GL context under its caps.
  bool serial = false;
  // The most seconds the student's program may spend drawing (gl/draw_clock.h); 0: no limit.
  double draw_limit_s = 0;
};
int run_grade_one(const GradeOneOptions& options);

struct MergeOptions {
  std::vector<std::string> inputs;  // output folders of `fiatlux grade` (shards)
  std::string out;
};
int run_merge(const MergeOptions& options);

// "i/n" → Shard; false when malformed or out of range.
bool parse_shard(const std::string& text, Shard& shard);

// The formats `--format` accepts besides json (the per-submission report.json is always written).
std::vector<std::string> format_names();

// The CPUs this process may run on (its affinity mask), at least 1.
int available_cpus();

}  // namespace fiatlux::grade
