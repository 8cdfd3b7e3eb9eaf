#include "report/lint_report.h"

#include "common/strings.h"

namespace fiatlux::report {
namespace {
const char* color_of(Severity s) {
  switch (s) {
    case Severity::Error: return "\033[1;31m";
    case Severity::Warning: return "\033[1;35m";
    case Severity::Note: return "\033[1;36m";
  }
  return "";
}
constexpr const char* kBold = "\033[1m";
constexpr const char* kReset = "\033[0m";
}  // namespace

std::string diagnostic_line(const Diagnostic& d, const TextStyle& style) {
  std::string s;
  if (style.color) s += kBold;
  // Messages echo the user's source and file names: no control character reaches the terminal.
  if (d.where.known()) s += visible_text(d.where.str(), false) + ": ";
  if (style.color) s += std::string(kReset) + color_of(d.severity);
  s += severity_name(d.severity);
  if (style.color) s += kReset;
  s += ": " + visible_text(d.message) + " [" + visible_text(d.rule, false) + "]\n";
  if (!d.hint.empty()) s += "  hint: " + visible_text(d.hint) + "\n";
  return s;
}

std::string lint_text(const DiagnosticSink& diagnostics, const TextStyle& style) {
  std::string out;
  for (const auto& d : diagnostics.items()) out += diagnostic_line(d, style);
  const int e = diagnostics.errors(), w = diagnostics.warnings();
  out += std::to_string(e) + (e == 1 ? " error, " : " errors, ") + std::to_string(w) +
         (w == 1 ? " warning\n" : " warnings\n");
  return out;
}

nlohmann::json lint_json(const DiagnosticSink& diagnostics) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : diagnostics.items()) {
    list.push_back({{"severity", severity_name(d.severity)},
                    {"rule", d.rule},
                    {"file", d.where.file},
                    {"line", d.where.line},
                    {"column", d.where.column},
                    {"message", d.message},
                    {"hint", d.hint}});
  }
  return {{"diagnostics", list},
          {"errors", diagnostics.errors()},
          {"warnings", diagnostics.warnings()}};
}

}  // namespace fiatlux::report
