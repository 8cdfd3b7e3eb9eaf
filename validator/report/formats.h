// The report formats a check's result is written in, in one table: `fiatlux check`'s output flags
// (--json, --gradescope, ...), `fiatlux grade`'s --format (a file per submission) and the files
// `fiatlux merge` finds in a shard's folders all read it, so a new format is one row here.
#pragma once

#include <string>
#include <vector>

#include "check/result.h"
#include "report/context.h"

namespace fiatlux::report {

struct ReportFormat {
  const char* name;    // "json", "text", "gradescope", "prairielearn", "junit", "html"
  const char* file;    // its file in a grade output's per-submission folder
  bool needs_samples;  // draws the samples (CheckResult::series, ::renders): keep_samples
  // The whole file. The text format is the plain one (no terminal colours).
  std::string (*write)(const check::CheckResult& result, const ReportContext& context);
};

// Every format, in the order the CLI lists them.
const std::vector<ReportFormat>& report_formats();

// The format called `name`, or null.
const ReportFormat* find_format(const std::string& name);

}  // namespace fiatlux::report
