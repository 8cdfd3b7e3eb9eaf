// The informative cost of a check (check/internal/cost.h) in the text and JSON reports: marked as such,
// never scored. Empty (null) when nothing was measured.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "check/result.h"

namespace fiatlux::report {

std::string cost_text(const check::ShaderCost& cost);  // "" or one line ending in '\n'
nlohmann::json cost_json(const check::ShaderCost& cost);

}  // namespace fiatlux::report
