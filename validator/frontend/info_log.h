// glslang reports "ERROR: 0:12: 'foo' : undeclared identifier" against string 0 with no column.
// These functions turn that text into diagnostics at the user's file, line and column.
#pragma once

#include <string>

#include "common/diagnostics.h"
#include "common/source.h"

namespace fiatlux::frontend {

// Appends one diagnostic per message in `log`. `rule_prefix` is "compile" or "link".
void remap_info_log(const std::string& log, const SourceFile& file, const std::string& rule_prefix,
                    DiagnosticSink& sink);

// Column (from 1) of `token` on line `line` of `text`, or of the line's first non-blank
// character when the token is not there.
int column_of_token(const std::string& text, int line, const std::string& token);

}  // namespace fiatlux::frontend
