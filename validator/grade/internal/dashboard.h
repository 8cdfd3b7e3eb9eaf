// OUT/summary.html: the class on one self-contained page (no script, no network, no other file
// than the students' own reports it links to): the score histogram, the pass rate of each term,
// the most frequent mistakes with the students who made them, the submissions that errored or
// timed out with their reason, and a table of students, each linking to their report and to the
// page that explains their points (grade/explain.h). Every figure is read from summary.json's
// object, and each carries it in a data- attribute, so that a test can hold the two together.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace fiatlux::grade {

// Where a student's files are, relative to OUT (empty: not there).
struct StudentLinks {
  std::string report;   // "NAME/report.html", else report.txt, else report.json
  std::string explain;  // "NAME/explain.html"
};

// `links` by the name as summary.json holds it.
std::string dashboard_html(const nlohmann::json& summary,
                           const std::map<std::string, StudentLinks>& links);

// A path's bytes as a URL path: every byte but A-Z a-z 0-9 - . _ ~ / as %HH.
std::string url_path(const std::string& path);

}  // namespace fiatlux::grade
