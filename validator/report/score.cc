#include "report/score.h"

namespace fiatlux::report {

const std::map<std::string, double>& default_term_points() {
  static const std::map<std::string, double> points = {
      {"ambient", 1},  {"diffuse", 2},          {"specular", 2}, {"attenuation", 1},
      {"spot", 2},     {"on_flags", 1},         {"normal_transform", 1},
      {"sum", 1},      {"interpolation", 1},   {"elements", 1},
      {"position", 1}};
  return points;
}

Score score_check(const check::CheckResult& result,
                  const std::map<std::string, double>& overrides) {
  Score s;
  auto weight = [&](const std::string& id) {
    if (auto it = overrides.find(id); it != overrides.end()) return it->second;
    auto it = default_term_points().find(id);
    return it == default_term_points().end() ? 1.0 : it->second;
  };
  for (const auto& t : result.terms) {
    if (t.status == check::TermStatus::Skipped) continue;
    const double w = weight(t.id);
    const bool passed = t.status == check::TermStatus::Pass;
    s.items.push_back({t.id, passed ? w : 0.0, w, passed});
    s.max_points += w;
    if (passed) s.points += w;
  }
  return s;
}

}  // namespace fiatlux::report
