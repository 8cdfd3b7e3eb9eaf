// glslang reports "ERROR: 0:12: 'foo' : undeclared identifier" against string 0 with no column.
// These functions turn that text into diagnostics at the user's file, line and column.
#pragma once

#include <string>

#include "common/diagnostics.h"
#include "common/source.h"

namespace fiatlux::frontend {

// Appends one diagnostic per message in `log`: an error as `error_rule`, a warning as
// `warning_rule` (rules::kCompileError and kCompileWarning, or the linker's).
void remap_info_log(const std::string& log, const SourceFile& file, const RuleId& error_rule,
                    const RuleId& warning_rule, DiagnosticSink& sink);

// Column (from 1) of `token` on line `line` of `text`, or of the line's first non-blank
// character when the token is not there.
int column_of_token(const std::string& text, int line, const std::string& token);

}  // namespace fiatlux::frontend
