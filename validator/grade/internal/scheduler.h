// Runs one child per submission, `jobs` at a time, with a wall-clock deadline each: a poll loop
// over the children's pipes (single-threaded, so fork is safe). On SIGINT or SIGTERM it kills every
// running child's process group, reaps them and returns without reporting them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "grade/internal/outcome.h"
#include "grade/sandbox.h"

namespace fiatlux::grade {

struct Job {
  std::string name;
  std::vector<std::string> argv;  // the child's command line (argv[0] included)
};

struct SchedulerConfig {
  std::string exe;               // what the children run
  std::vector<std::string> env;  // their environment, less TMPDIR (each gets its own)
  std::string temp_root;         // each child's folder is made under it, removed after
  Limits limits;
  double timeout_s = 10;
  int jobs = 1;
  size_t max_output = 64u << 20;  // the most of a child's stdout kept; more is an error
};

// Called as each child ends (in the order they end), with how long it ran.
using OnDone = std::function<void(const Job&, const ChildEnd&, double wall_s)>;

// SIGINT and SIGTERM set a flag the loop checks (no SA_RESTART: poll returns at once); SIGPIPE is
// ignored. stop_signal() is the signal that stopped the run, or 0.
void install_stop_handlers();
int stop_signal();

// Runs every job; returns false when a signal stopped the run (the jobs not reported have no
// result). `tick` runs about every `tick_s` seconds (the periodic summary).
bool run_jobs(const SchedulerConfig& config, const std::vector<Job>& jobs, const OnDone& on_done,
              const std::function<void()>& tick, double tick_s);

}  // namespace fiatlux::grade
