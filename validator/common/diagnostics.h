// One diagnostic format for every stage: severity, stable rule id, file:line:col, message, hint.
#pragma once

#include <string>
#include <vector>

#include "common/location.h"

namespace fiatlux {

enum class Severity { Note, Warning, Error };
const char* severity_name(Severity s);

// A rule as the seams report it: its stable id and its severity (every one is a constant in
// common/rule_ids.h). `at` is the same rule at another severity, for the few findings whose weight
// depends on what they concern (an optional uniform missing is a warning, not an error).
struct RuleId {
  const char* id;
  Severity severity;
  constexpr RuleId at(Severity s) const { return {id, s}; }
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string rule;  // stable id, e.g. "uniform-missing"
  Location where;
  std::string message;  // one sentence, no trailing period needed
  std::string hint;     // what to change; may be empty
  // The spec uniform (flattened, "dirLight.dir") or interface name the finding concerns, when it
  // concerns one: the check links a finding to the failing terms that uniform feeds.
  std::string subject = {};
};

// Collects diagnostics in the order they are reported.
class DiagnosticSink {
 public:
  void report(Diagnostic d) { items_.push_back(std::move(d)); }
  // A finding of `rule` at its severity; `subject` as in Diagnostic.
  void report(const RuleId& rule, Location where, std::string message, std::string hint = {},
              std::string subject = {});

  const std::vector<Diagnostic>& items() const { return items_; }
  std::vector<Diagnostic>& items() { return items_; }
  int count(Severity s) const;
  int errors() const { return count(Severity::Error); }
  int warnings() const { return count(Severity::Warning); }
  bool has_rule(const std::string& rule) const;
  // Stable order for output: by file, line, column, then the order reported.
  void sort();

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace fiatlux
