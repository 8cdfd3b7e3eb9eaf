// The protocol between `fiatlux grade` and its children (`fiatlux grade-one`, docs/GRADING.md):
// the records a child writes to stdout, one JSON object per line, and the codes it exits with. The
// child writes them (grade_one.cc), the parent reads them (outcome.cc): both take the names from
// here.
//   {"record":"lint","lint":{...}}          what lint found, before anything is rendered
//   {"record":"file","name":N,"content":C}  one per requested format
//   {"record":"report","report":{...}}      report.json's object
//   {"record":"done"}                       the result is complete
//   {"record":"oom"}                        operator new failed under the address-space cap
//   {"record":"draw_limit","limit_s":S,"spent_s":T}
//                                           the student's draws ran past --timeout (S seconds)
// The parent keeps the lint record when the render that follows hangs or crashes.
#pragma once

#include "common/exit_code.h"

namespace fiatlux::grade::protocol {

inline constexpr const char* kRecord = "record";
inline constexpr const char* kLint = "lint";
inline constexpr const char* kFile = "file";
inline constexpr const char* kReport = "report";
inline constexpr const char* kDone = "done";
inline constexpr const char* kOom = "oom";
inline constexpr const char* kDrawLimit = "draw_limit";

// How a child ends: common/exit_code.h's codes. kExitOk: its records are complete (whatever the
// student scored); kExitUsage: bad arguments, or the submission folder cannot be entered;
// kExitInternal: the spec does not load (the parent loaded it first: the grader's fault);
// kExitOutOfMemory: out of memory under the cap (the "oom" record went first); kExitDrawLimit: the
// student's draws ran past the limit (the "draw_limit" record went first); kExitParentGone: stdout
// was closed. Any other status, or a signal, is a failure outcome.cc names.

}  // namespace fiatlux::grade::protocol
