// What the report formats need besides the check result: the submission's files, the spec's name
// and weights, the tool's version. Filled by the CLI (and by `fiatlux grade`).
#pragma once

#include <map>
#include <string>

#include "common/source.h"
#include "spec/spec.h"

namespace fiatlux::report {

struct ReportContext {
  std::string spec_name;
  std::string vertex_path, fragment_path;  // as the user named them
  const SourceFile* vertex = nullptr;      // for the source lines the HTML quotes; may be null
  const SourceFile* fragment = nullptr;
  std::map<std::string, double> points;  // the spec's "points": weights by term id
  spec::Scoring scoring;                 // the spec's "scoring" and "partial" (report/score.h)
  std::string version;                   // fiatlux's
};

}  // namespace fiatlux::report
