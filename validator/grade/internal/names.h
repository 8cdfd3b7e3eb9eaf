// A submission's name (its folder's name under --submissions) is stored as it is: whatever bytes
// the file system holds. Where it goes into JSON (report.json's "submission", summary.json) a
// name that is valid UTF-8 is written as itself (JSON's own \u escapes cover control characters);
// a name that is not is written in the escaped form below and flagged "name_escaped": true.
// Where it is shown (progress, warnings, the closing table) its control characters are made
// visible (common/strings.h's visible_text), so no name can move the cursor or retitle a terminal.
#pragma once

#include <string>

namespace fiatlux::grade {

// The escaped form of a name that is not valid UTF-8: every byte outside a valid UTF-8 sequence
// as `\xHH` (two lowercase hex digits) and every backslash as `\\`; the rest unchanged. Reversed
// by unescape_name. A valid UTF-8 name is returned as it is and `escaped` set false.
std::string json_name(const std::string& name, bool* escaped = nullptr);
std::string unescape_name(const std::string& escaped);

// The name on one line with every control character and invalid byte visible ("a\x0ab").
std::string shown_name(const std::string& name);

}  // namespace fiatlux::grade
