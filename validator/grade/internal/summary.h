// The class's table: one row per student (name, score, max, verdict, failed terms, mistakes named,
// error) and, across the class, per-term pass rates and the most frequent mistakes and errors.
// Built from the report.json files alone, so a grade run, a resumed run and a merge of shards
// write the same summary for the same results. No timings: two runs compare equal.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "common/expected.h"
#include "grade/internal/submissions.h"

namespace fiatlux::grade {

struct StudentRow {
  std::string name;
  double score = 0, max_score = 0;
  std::string verdict;                              // pass | fail | error
  std::vector<std::pair<std::string, bool>> terms;  // scored terms in order: id, passed
  std::vector<std::string> mistakes;
  std::string error;
  std::string fail_reason;   // a fail scored 0 without a check: the shader did not finish drawing
  std::string explain_page;  // NAME/explain.html (grade/explain.h), from the report
};

// The row of one report.json (the names and numbers the summary needs, nothing else).
StudentRow row_from_report(const std::string& name, const nlohmann::json& report);

// `rows` by name; `pending` the selected submissions without a result yet (an interrupted run, or
// the grader's own failure); `not_graded` the entries under --submissions that are not
// submissions, with the reason. Every entry is in both files: summary.csv has a row for each
// (verdict "pending" or "not graded" for these), summary.json lists them under "pending" and
// "not_graded". Names are written as names.h says; a field of summary.csv that a spreadsheet
// would take for a formula (it starts with = + - @, a tab or a carriage return) is prefixed
// with '.
nlohmann::json summary_json(const std::map<std::string, StudentRow>& rows,
                            const std::vector<std::string>& pending,
                            const std::vector<NotGraded>& not_graded = {});
std::string summary_csv(const std::map<std::string, StudentRow>& rows,
                        const std::vector<std::string>& pending = {},
                        const std::vector<NotGraded>& not_graded = {});

// The few lines a TA reads on the terminal when the run ends.
std::string summary_text(const nlohmann::json& summary);

// OUT/summary.json, OUT/summary.csv and the dashboard OUT/summary.html (grade/internal/dashboard.h),
// atomically, and each graded student's OUT/NAME/explain.html where it is not already up to date.
Status write_summary(const std::string& out_dir, const std::map<std::string, StudentRow>& rows,
                     const std::vector<std::string>& pending,
                     const std::vector<NotGraded>& not_graded = {});

// A CSV field: quoted when it holds a comma, quote or line break; prefixed with ' when it starts
// like a spreadsheet formula.
std::string csv_field(const std::string& s);

}  // namespace fiatlux::grade
