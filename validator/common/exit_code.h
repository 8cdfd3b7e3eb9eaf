// How a fiatlux process ends: one set of exit codes for the CLI's subcommands (`lint`, `check`,
// `spec`, `explain`, `grade`, `merge`) and the grade child (`grade-one`, whose codes its parent
// reads: grade/internal/protocol.h).
#pragma once

namespace fiatlux {

enum ExitCode : int {
  // check, lint: the shaders pass; grade, merge: every selected submission has a result (whatever
  // the students scored); the grade child: its records are complete.
  kExitOk = 0,
  // The student's shaders fail (errors found).
  kExitFail = 1,
  // Bad usage or unreadable input; the grade child: bad arguments, or the submission folder
  // cannot be entered.
  kExitUsage = 2,
  // An internal error of fiatlux; grade: results could not be written, or the grader itself
  // failed; the grade child: the spec does not load (the parent loaded it first).
  kExitInternal = 3,
  // The grade child: out of memory under the cap (the "oom" record went first).
  kExitOutOfMemory = 4,
  // The grade child: the student's draws ran past the limit (the "draw_limit" record went first).
  kExitDrawLimit = 5,
  // The grade child: stdout was closed, nobody is reading.
  kExitParentGone = 6,
  // A sandboxed child that could not become the grader (the shell's code for a command that
  // cannot be run).
  kExitCannotStart = 127,
};

// The status of a process stopped by signal `sig`, as the shell reports it (130 for SIGINT).
constexpr int signal_exit_status(int sig) { return 128 + sig; }

}  // namespace fiatlux
