// PrairieLearn's external-grader results.json (docs.prairielearn.com, "External Grading"): score
// in [0, 1], gradable, message, output, images[] and tests[] {name, description, points,
// max_points, message, output, images[]}. Images are data: URLs: the renders (reference, yours,
// the error heatmap) at the top, each failing term's plot in its test. The file is kept under
// PrairieLearn's 1 MB limit: plots go first, then renders, then long outputs are cut with a note.
//
// A pair that does not compile is "gradable": false with the compiler's messages as
// format_errors: PrairieLearn then awards and deducts nothing and does not count the attempt,
// which is what its documentation asks for syntax errors. So is a check that could not run.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>

#include "check/result.h"
#include "report/context.h"

namespace fiatlux::report {

struct PrairieLearnOptions {
  size_t max_bytes = 1000000;  // the serialised file's limit (PrairieLearn: 1 MB)
  bool images = true;
};

nlohmann::json prairielearn_json(const check::CheckResult& result, const ReportContext& context,
                                 const PrairieLearnOptions& options = {});

}  // namespace fiatlux::report
