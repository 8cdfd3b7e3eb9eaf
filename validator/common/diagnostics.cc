#include "common/diagnostics.h"

#include <algorithm>
#include <tuple>

namespace fiatlux {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

void DiagnosticSink::report(const RuleId& rule, Location where, std::string message,
                            std::string hint, std::string subject) {
  report({rule.severity, rule.id, std::move(where), std::move(message), std::move(hint),
          std::move(subject)});
}

int DiagnosticSink::count(Severity s) const {
  return static_cast<int>(std::count_if(items_.begin(), items_.end(),
                                        [s](const Diagnostic& d) { return d.severity == s; }));
}

bool DiagnosticSink::has_rule(const std::string& rule) const {
  return std::any_of(items_.begin(), items_.end(),
                     [&](const Diagnostic& d) { return d.rule == rule; });
}

void DiagnosticSink::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.where.file, a.where.line, a.where.column) <
           std::tie(b.where.file, b.where.line, b.where.column);
  });
}

}  // namespace fiatlux
