// "$guess" marks on a draft's guessed entries (draft.h, mark_guesses).
#include <string>
#include <vector>

#include "draft/draft.h"

namespace fiatlux::draft {
namespace {

using nlohmann::ordered_json;

void strip(ordered_json& j) {
  if (j.is_object()) {
    j.erase("$guess");
    for (auto& [k, v] : j.items()) strip(v);
  } else if (j.is_array()) {
    for (auto& v : j) strip(v);
  }
}

// "lights.point.diffuse is 'x' ..." -> {"lights", "point", "diffuse"}.
std::vector<std::string> path_of(const std::string& message) {
  const std::string head = message.substr(0, message.find_first_of(" :"));
  std::vector<std::string> parts;
  size_t from = 0;
  for (size_t dot; (dot = head.find('.', from)) != std::string::npos; from = dot + 1)
    parts.push_back(head.substr(from, dot - from));
  parts.push_back(head.substr(from));
  return parts;
}

// The object a guess concerns, or null: a field, a light or the material, the conventions or
// the set block.
ordered_json* entry(ordered_json& spec, const std::vector<std::string>& p) {
  auto object = [](ordered_json& j, const std::string& k) -> ordered_json* {
    return j.is_object() && j.contains(k) && j[k].is_object() ? &j[k] : nullptr;
  };
  if (p.empty()) return nullptr;
  ordered_json* top = object(spec, p[0]);
  if (!top) return nullptr;
  if (p[0] == "conventions" || p[0] == "set") return top;
  if (p[0] == "attributes" || p[0] == "transforms") return p.size() > 1 ? object(*top, p[1]) : top;
  if (p[0] == "material") {
    if (p.size() == 1) return top;
    ordered_json* m = object(*top, "members");
    return m ? object(*m, p[1]) : nullptr;
  }
  if (p[0] == "lights" && p.size() > 1) {
    ordered_json* light = object(*top, p[1]);
    if (!light || p.size() == 2) return light;
    ordered_json* m = object(*light, "members");
    return m ? object(*m, p[2]) : nullptr;
  }
  return nullptr;
}

}  // namespace

const char* guess_confidence(const Note& guess) {
  const std::string& m = guess.message;
  if (m.find("(checked)") != std::string::npos || m.find(", checked)") != std::string::npos)
    return "checked";
  for (const char* weak :
       {"loose synonym", "cannot be read", "not visible", "default", "(0.1", "constant 1s",
        "a texture of 1s", "names no kind", "at location", " 0.1 × "})
    if (m.find(weak) != std::string::npos) return "low";
  return "medium";
}

void mark_guesses(DraftResult& result) {
  strip(result.spec);
  for (const auto& g : result.guesses) {
    ordered_json* e = entry(result.spec, path_of(g.message));
    if (!e) continue;
    const std::string line = g.where.known() ? " (line " + std::to_string(g.where.line) + ")" : "";
    std::string text = g.message + line + " [" + guess_confidence(g) + "]";
    if (e->contains("$guess")) text = (*e)["$guess"].get<std::string>() + "; " + text;
    (*e)["$guess"] = text;
  }
}

}  // namespace fiatlux::draft
