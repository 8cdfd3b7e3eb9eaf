// Reading fields of JSON that may not be ours (a report.json edited by hand, a shard from another
// version, a child's torn record): a field of the wrong type reads as the fallback, never throws.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace fiatlux::grade {

inline std::string get_string(const nlohmann::json& j, const char* key,
                              const std::string& fallback = "") {
  if (!j.is_object()) return fallback;
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

inline double get_number(const nlohmann::json& j, const char* key, double fallback = 0) {
  if (!j.is_object()) return fallback;
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

inline int get_int(const nlohmann::json& j, const char* key, int fallback = 0) {
  if (!j.is_object()) return fallback;
  auto it = j.find(key);
  return it != j.end() && it->is_number_integer() ? it->get<int>() : fallback;
}

inline bool get_bool(const nlohmann::json& j, const char* key, bool fallback = false) {
  if (!j.is_object()) return fallback;
  auto it = j.find(key);
  return it != j.end() && it->is_boolean() ? it->get<bool>() : fallback;
}

}  // namespace fiatlux::grade
