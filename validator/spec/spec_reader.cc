#include "spec/internal/spec_reader.h"

#include <algorithm>
#include <cmath>

#include "common/strings.h"

namespace fiatlux::spec {

Location SpecReader::locate(size_t offset) const {
  if (line_starts_.empty()) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  offset = std::min(offset, text_.size());
  // The last line start at or before the offset (the same line and column location_of_offset
  // counts: lines from 1, columns in bytes from 1).
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - 1;
  return Location{path_, static_cast<int>(it - line_starts_.begin()) + 1,
                  static_cast<int>(offset - *it) + 1};
}

Location SpecReader::value_location(const std::string& ptr) const {
  auto it = positions_.value_offset.find(ptr);
  if (it == positions_.value_offset.end()) return Location{path_, 1, 1};
  return locate(it->second);
}

Location SpecReader::key_location(const std::string& ptr) const {
  auto it = positions_.key_offset.find(ptr);
  if (it == positions_.key_offset.end()) return value_location(ptr);
  return locate(it->second);
}

Error SpecReader::error_at(const std::string& ptr, std::string message, std::string hint) const {
  return make_error(ErrorKind::Input, std::move(message), value_location(ptr), std::move(hint));
}

const char* SpecReader::type_name(const nlohmann::json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  return "null";
}

Status SpecReader::expect_object(const nlohmann::json& v, const std::string& ptr) const {
  if (!v.is_object()) {
    return error_at(ptr, std::string("expected an object here, found ") + type_name(v));
  }
  return ok_status();
}

Status SpecReader::check_keys(const nlohmann::json& obj, const std::string& ptr,
                              const std::vector<std::string>& allowed,
                              const std::vector<std::string>& required) const {
  if (auto s = expect_object(obj, ptr); !s) return s;
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
    if (is_note_key(it.key())) continue;
    std::string hint = "allowed keys here: ";
    for (size_t i = 0; i < allowed.size(); ++i) hint += (i ? ", " : "") + allowed[i];
    auto near = closest_names(it.key(), allowed, 1);
    std::string msg = "unknown key \"" + it.key() + "\"";
    if (!near.empty()) msg += "; did you mean \"" + near[0] + "\"?";
    return make_error(ErrorKind::Input, msg, key_location(child(ptr, it.key())), hint);
  }
  for (const auto& key : required) {
    if (!obj.contains(key)) {
      return error_at(ptr, "missing required key \"" + key + "\"",
                      "add \"" + key + "\" to this object (see specs/README.md)");
    }
  }
  return ok_status();
}

Expected<std::string> SpecReader::get_string(const nlohmann::json& obj, const std::string& ptr,
                                             const std::string& key) const {
  const auto& v = obj.at(key);
  if (!v.is_string()) {
    return error_at(child(ptr, key), "\"" + key + "\" must be a string, found " + type_name(v));
  }
  auto s = v.get<std::string>();
  if (s.empty()) return error_at(child(ptr, key), "\"" + key + "\" must not be empty");
  return s;
}

Expected<int> SpecReader::get_int(const nlohmann::json& obj, const std::string& ptr,
                                  const std::string& key, int min, int max) const {
  const auto& v = obj.at(key);
  if (!v.is_number_integer()) {
    return error_at(child(ptr, key), "\"" + key + "\" must be an integer, found " + type_name(v));
  }
  auto n = v.get<long long>();
  if (n < min || n > max) {
    return error_at(child(ptr, key), "\"" + key + "\" is " + std::to_string(n) + ", outside " +
                                         std::to_string(min) + " to " + std::to_string(max));
  }
  return static_cast<int>(n);
}

Expected<double> SpecReader::get_number(const nlohmann::json& obj, const std::string& ptr,
                                        const std::string& key, double min, double max) const {
  const auto& v = obj.at(key);
  if (!v.is_number()) {
    return error_at(child(ptr, key), "\"" + key + "\" must be a number, found " + type_name(v));
  }
  double d = v.get<double>();
  if (!std::isfinite(d) || d < min || d > max) {
    return error_at(child(ptr, key), "\"" + key + "\" is " + format_double(d) + ", outside " +
                                         format_double(min) + " to " + format_double(max));
  }
  return d;
}

Expected<bool> SpecReader::get_bool(const nlohmann::json& obj, const std::string& ptr,
                                    const std::string& key) const {
  const auto& v = obj.at(key);
  if (!v.is_boolean()) {
    return error_at(child(ptr, key),
                    "\"" + key + "\" must be true or false, found " + type_name(v));
  }
  return v.get<bool>();
}

Expected<std::string> SpecReader::get_choice(const nlohmann::json& obj, const std::string& ptr,
                                             const std::string& key,
                                             const std::vector<std::string>& choices) const {
  auto s = get_string(obj, ptr, key);
  if (!s) return s;
  if (std::find(choices.begin(), choices.end(), *s) != choices.end()) return s;
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) list += (i ? ", " : "") + ("\"" + choices[i] + "\"");
  auto near = closest_names(*s, choices, 1);
  std::string msg = "\"" + key + "\" is \"" + *s + "\", not one of " + list;
  if (!near.empty()) msg += "; did you mean \"" + near[0] + "\"?";
  return error_at(child(ptr, key), msg);
}

}  // namespace fiatlux::spec
