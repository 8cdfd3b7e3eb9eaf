// nlohmann::json (3.11, as Debian ships it) keeps no source positions, so the spec loader indexes
// them with one extra pass over the text: every value's position by its JSON pointer.
#pragma once

#include <map>
#include <string>

#include "common/expected.h"
#include "common/location.h"

namespace fiatlux::spec {

struct JsonPositions {
  std::map<std::string, size_t> value_offset;  // "/lights/point/name" → offset of its value
  std::map<std::string, size_t> key_offset;    // the same pointer → offset of its key's quote
};

// Indexes syntactically valid JSON. Returns an Error for a duplicate key (nlohmann would silently
// keep the last one, losing the first).
Expected<JsonPositions> index_json_positions(const std::string& path, const std::string& text);

// RFC 6901 escaping of one reference token.
std::string json_pointer_token(const std::string& key);

}  // namespace fiatlux::spec
