// One untrusted job in its own process: fork + exec with a pipe for its output, its own process
// group (so that a kill reaches every process it started), its own folder, no inherited file
// descriptors beyond stdin (/dev/null), stdout (the pipe) and stderr (a file), and rlimits for
// address space, CPU time, file size and core dumps. POSIX and Linux only.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "common/expected.h"

namespace fiatlux::grade {

struct Limits {
  int memory_mb = 2048;  // RLIMIT_AS; 0: none
  int cpu_s = 0;         // RLIMIT_CPU soft limit (SIGXCPU), the hard one a second later; 0: none
  int file_mb = 64;      // RLIMIT_FSIZE: the most one file the child writes may hold
};

struct SpawnRequest {
  std::string exe;                // what execve runs ("/proc/self/exe": this binary)
  std::vector<std::string> argv;  // argv[0] included
  std::vector<std::string> env;   // the whole environment, "NAME=value"
  std::string cwd;                // the child's working folder
  std::string stderr_path;        // the child's stderr goes to this file (created)
  Limits limits;
};

struct ChildProcess {
  pid_t pid = -1;   // also its process group id
  int out_fd = -1;  // read end of the child's stdout, non-blocking, close-on-exec
};

// Starts the child. The parent must be single-threaded (only async-signal-safe calls run between
// fork and exec). The child dies with SIGKILL if the parent dies first (PR_SET_PDEATHSIG).
Expected<ChildProcess> spawn(const SpawnRequest& request);

// SIGKILL to the child's whole process group.
void kill_group(pid_t pgid);

// This process's environment with `overrides` ("NAME=value") replacing or adding entries.
std::vector<std::string> environment_with(const std::vector<std::string>& overrides);

// "SIGSEGV" for 11, "signal 77" for what has no name.
std::string signal_name(int sig);

// The child's current address-space size in KiB (/proc/PID/statm), or -1.
long address_space_kb(pid_t pid);

}  // namespace fiatlux::grade
