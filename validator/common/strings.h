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
std::string json_escape(std::string_view s);

}  // namespace fiatlux
