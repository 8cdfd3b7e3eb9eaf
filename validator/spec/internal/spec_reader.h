// Typed access to a parsed JSON document that turns every mismatch into an Error pointing at the
// offending key or value: the spec loader's only way of reading JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "common/expected.h"
#include "spec/internal/json_positions.h"

namespace fiatlux::spec {

class SpecReader {
 public:
  SpecReader(std::string path, const std::string& text, JsonPositions positions)
      : path_(std::move(path)), text_(text), positions_(std::move(positions)) {}

  Location value_location(const std::string& ptr) const;
  Location key_location(const std::string& ptr) const;  // falls back to the value

  Error error_at(const std::string& ptr, std::string message, std::string hint = {}) const;

  // Rejects any key not in `allowed` ("unknown key", with "did you mean"), and any key of
  // `required` that is absent (pointing at the object).
  // "$guess" and "$comment": notes for the reader (`spec init` marks each guessed entry with a
  // "$guess"), allowed in every object and ignored.
  static bool is_note_key(const std::string& key) { return key == "$guess" || key == "$comment"; }
  Status check_keys(const nlohmann::json& obj, const std::string& ptr,
                    const std::vector<std::string>& allowed,
                    const std::vector<std::string>& required) const;

  Status expect_object(const nlohmann::json& v, const std::string& ptr) const;
  Expected<std::string> get_string(const nlohmann::json& obj, const std::string& ptr,
                                   const std::string& key) const;
  Expected<int> get_int(const nlohmann::json& obj, const std::string& ptr, const std::string& key,
                        int min, int max) const;
  Expected<double> get_number(const nlohmann::json& obj, const std::string& ptr,
                              const std::string& key, double min, double max) const;
  Expected<bool> get_bool(const nlohmann::json& obj, const std::string& ptr,
                          const std::string& key) const;
  // A string that must be one of `choices`.
  Expected<std::string> get_choice(const nlohmann::json& obj, const std::string& ptr,
                                   const std::string& key,
                                   const std::vector<std::string>& choices) const;

  static std::string child(const std::string& ptr, const std::string& key) {
    return ptr + "/" + json_pointer_token(key);
  }

 private:
  static const char* type_name(const nlohmann::json& v);
  // file:line:col of a byte offset by a binary search over the line starts (indexed on first
  // use): a spec of 50000 scenes locates each in O(log n), not by rescanning the text.
  Location locate(size_t offset) const;

  std::string path_;
  mutable std::vector<size_t> line_starts_;
  const std::string& text_;
  JsonPositions positions_;
};

}  // namespace fiatlux::spec
