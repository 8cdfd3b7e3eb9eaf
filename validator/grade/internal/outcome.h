// What a finished child leaves (its stdout records, how it ended) turned into the submission's
// result: the child's own report when it completed, else an error result that names why
// ("timed out after 10 s", "the compiler crashed (SIGSEGV)", "over the 2048 MB memory cap") and
// keeps the lint findings it sent before it failed.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "check/result.h"
#include "report/context.h"

namespace fiatlux::grade {

struct ChildRecords {
  std::optional<nlohmann::json> lint;    // the "lint" record's lint JSON
  std::optional<nlohmann::json> report;  // the "report" record's object
  std::map<std::string, std::string> files;
  bool done = false;
  bool oom = false;
  double draw_limit_s = 0;  // > 0: the "draw_limit" record came, with this limit
};

// Parses the protocol's lines; a line that is not a record (a torn last line) is ignored.
ChildRecords parse_records(const std::string& out);

struct ChildEnd {
  std::string out;               // everything the child wrote to stdout
  bool output_overflow = false;  // it wrote more than the parent keeps
  bool timed_out = false;        // the parent killed it at the wall-clock safety limit
  bool interrupted = false;      // the parent killed it because the run was stopped
  int wait_status = 0;           // from waitpid
  double cpu_s = 0;              // user + system time, from wait4
  long peak_as_kb = -1;          // the largest address space the parent saw
  std::string stderr_tail;       // the last part of its stderr
  std::string spawn_error;       // it could not be started
};

struct GradeSettings {
  double timeout_s = 10;     // the student's draw time (the child enforces it)
  double wall_limit_s = 60;  // the whole child's wall clock (the parent enforces it)
  int memory_mb = 2048;
  int cpu_cap_s = 0;
};

struct Decided {
  check::CheckResult result;                 // for the formats when the parent built the result
  nlohmann::json report;                     // report.json
  std::map<std::string, std::string> files;  // format file → content
  bool from_child = false;                   // the child's own, complete report
  std::string error;                         // empty unless the result is an error
  // The grader's own failure (it could not start the child, the child failed on its own account,
  // the check found no GL driver): not a result. The submission stays pending and the batch
  // exits 3; a rerun grades it.
  bool ours = false;
  // The parent stopped the child at the wall-clock safety limit: fiatlux's own work ran long (a
  // loaded machine, a slow driver). The runner grades such a submission once more, alone.
  bool wall_limit = false;
};

// Why a child that did not complete failed, in the words of the summary ("" if it completed), and
// whether the grader is to blame (it could not start the child, or the child failed on its own
// account) rather than the submission.
struct Failure {
  std::string reason;
  bool ours = false;
};
Failure failure_reason(const ChildEnd& end, const ChildRecords& rec, const GradeSettings& s);

// `context` (the spec's points and names, no sources) serves the results the parent builds.
Decided decide(const ChildEnd& end, const GradeSettings& settings,
               const check::CheckResult& unrendered, const std::vector<std::string>& formats,
               const report::ReportContext& context);

// "3 s", "2.5 s".
std::string seconds_text(double s);

}  // namespace fiatlux::grade
