#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fiatlux {

// Levenshtein distance, case-insensitive (ASCII).
int edit_distance_icase(std::string_view a, std::string_view b);

// The candidates closest to `name` (case-insensitive edit distance within a threshold that grows
// with the name's length), best first. Used for "did you mean".
std::vector<std::string> closest_names(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       size_t max_results = 3);

std::string to_lower(std::string_view s);
std::vector<std::string> split_lines(const std::string& text);
// Shortest decimal that reads back to the same double ("%.17g" trimmed): reports round-trip.
std::string format_double(double v);
// The number as people read it in a report's words: `significant` digits, printf's %g
// ("0.25", "1.5e-05", "3.202"); every report, the explanation and the dashboard write numbers
// through it, while the JSON keeps every digit (format_double).
std::string short_num(double v, int significant = 4);
std::string json_escape(std::string_view s);

// Text from an untrusted source (a compiler message echoing a shader, a folder name) made safe to
// print on a terminal, in a CI log or an annotation: every C0 control character, DEL and C1 control
// (U+0080 to U+009F) is written as a visible escape (`\x1b`, `\x7f`, `\u009b`), and so is every byte
// that is not part of valid UTF-8 (`\xff`). With `keep_layout`, newline, tab and the CR of a CRLF
// stay as they are (multi-line text keeps its lines; a lone CR, which would overwrite the line on
// a terminal, is escaped); without it they are escaped too (`\x0a`: a name on one line).
// Everything else, backslashes included, is unchanged, so clean text comes out byte for byte.
std::string visible_text(std::string_view s, bool keep_layout = true);

// Whether visible_text would change `s`.
bool has_invisible(std::string_view s, bool keep_layout = true);

// The length of the valid UTF-8 sequence at s[i] (1 to 4) and its code point in `cp`, or 0 when
// s[i] does not start one (overlong forms, surrogates and values past U+10FFFF are not UTF-8).
size_t utf8_sequence(std::string_view s, size_t i, unsigned& cp);

}  // namespace fiatlux
