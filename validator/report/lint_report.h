// Lint diagnostics for people (compiler-style text) and machines (JSON).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "common/diagnostics.h"

namespace fiatlux::report {

struct TextStyle {
  bool color = false;  // ANSI colour, for a terminal
};

// "file:line:col: severity: message [rule-id]" then "  hint: ..." for each diagnostic, and a
// closing "N errors, M warnings" line.
std::string lint_text(const DiagnosticSink& diagnostics, const TextStyle& style);

// {"diagnostics":[{"severity","rule","file","line","column","message","hint"}],
//  "errors":N,"warnings":N}
nlohmann::json lint_json(const DiagnosticSink& diagnostics);

std::string diagnostic_line(const Diagnostic& d, const TextStyle& style);

}  // namespace fiatlux::report
