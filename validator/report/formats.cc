#include "report/formats.h"

#include "report/check_report.h"
#include "report/gradescope.h"
#include "report/html_report.h"
#include "report/junit.h"
#include "report/prairielearn.h"

namespace fiatlux::report {
namespace {

std::string json_file(const check::CheckResult& r, const ReportContext& c) {
  return check_json(r, c).dump(2) + "\n";
}
std::string text_file(const check::CheckResult& r, const ReportContext& c) {
  return check_text(r, {false}, c);
}
std::string gradescope_file(const check::CheckResult& r, const ReportContext& c) {
  return gradescope_json(r, c).dump(2) + "\n";
}
std::string prairielearn_file(const check::CheckResult& r, const ReportContext& c) {
  return prairielearn_json(r, c).dump() + "\n";
}

}  // namespace

const std::vector<ReportFormat>& report_formats() {
  static const std::vector<ReportFormat> formats = {
      {"json", "report.json", false, json_file},
      {"text", "report.txt", false, text_file},
      {"gradescope", "gradescope.json", false, gradescope_file},
      {"prairielearn", "prairielearn.json", true, prairielearn_file},
      {"junit", "junit.xml", false, junit_xml},
      {"html", "report.html", true, html_report},
  };
  return formats;
}

const ReportFormat* find_format(const std::string& name) {
  for (const auto& f : report_formats())
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace fiatlux::report
