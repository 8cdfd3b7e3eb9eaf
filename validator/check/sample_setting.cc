// A sample's place in its probe's scene, in words (check.h, sample_setting).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "check/check.h"
#include "common/strings.h"

namespace fiatlux::check {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) { return short_num(v); }

// The light's direction l (unit) against the normal n.
std::string incidence(const glm::dvec3& n, const glm::dvec3& l) {
  const double len = glm::length(n);
  const double c = len > 0 ? glm::dot(n / len, l) : 0.0;
  if (c >= 0.985) return "straight above the surface";
  if (c <= 0.0) return "behind the surface";
  if (c < 0.17) return "at a grazing angle";
  return "at " + num(std::round(std::acos(c) * 180.0 / kPi)) + "° from the normal";
}

}  // namespace

std::string sample_setting(const model::Scene& scene, const glm::dvec3& p, const glm::dvec3& n) {
  if (scene.conventions.view_space) return "";
  std::vector<std::string> parts;
  for (const auto& d : scene.dir_lights)
    if (d.on && glm::length(d.dir) > 0)
      parts.push_back("under the directional light " + incidence(n, -glm::normalize(d.dir)));
  for (const auto& pl : scene.point_lights) {
    const glm::dvec3 to = pl.pos - p;
    if (!pl.on || glm::length(to) <= 0) continue;
    parts.push_back("at " + num(glm::length(to)) + " units from the point light, " +
                    incidence(n, glm::normalize(to)));
  }
  for (const auto& s : scene.spot_lights) {
    const glm::dvec3 to = s.pos - p;
    if (!s.on || glm::length(to) <= 0 || glm::length(s.dir) <= 0) continue;
    const double axis = glm::dot(glm::normalize(s.dir), -glm::normalize(to));
    parts.push_back("at " + num(glm::length(to)) + " units from the spot light, " +
                    num(std::round(std::acos(std::clamp(axis, -1.0, 1.0)) * 1800.0 / kPi) / 10) +
                    "° from its axis, " + incidence(n, glm::normalize(to)));
  }
  std::string out;
  for (size_t i = 0; i < parts.size() && i < 2; ++i) out += (i ? "; " : "") + parts[i];
  if (parts.size() == 3) out += "; and one more light";
  if (parts.size() > 3) out += "; and " + std::to_string(parts.size() - 2) + " more lights";
  return out;
}

}  // namespace fiatlux::check
