#include "report/score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "check/result.h"
#include "report/term_text.h"
#include "common/strings.h"

namespace fiatlux::report {
namespace {

double weight_of(const std::string& id, const std::map<std::string, double>& overrides) {
  if (auto it = overrides.find(id); it != overrides.end()) return it->second;
  auto it = default_term_points().find(id);
  return it == default_term_points().end() ? 1.0 : it->second;
}

bool explained_failure(const check::TermResult& t) {
  return t.status == check::TermStatus::Fail && t.diagnosis && t.diagnosis->explained();
}

// Where each named mistake is charged: its own term when that term fails and names it, else the
// first failing term (in report order) that names it.
std::map<std::string, std::string> charge_sites(const check::CheckResult& r) {
  std::map<std::string, std::vector<std::string>> named;  // mistake → failing terms naming it
  for (const auto& t : r.terms)
    if (explained_failure(t))
      for (const auto& m : t.diagnosis->mistakes) named[m].push_back(t.id);
  std::map<std::string, std::string> site;
  for (const auto& [m, terms] : named) {
    const std::string& home = check::home_term(m);
    site[m] = std::find(terms.begin(), terms.end(), home) != terms.end() ? home : terms.front();
  }
  return site;
}

ScoreItem decide(const check::TermResult& t, double w, const spec::Scoring& rules,
                 const std::map<std::string, std::string>& site) {
  ScoreItem item;
  item.id = t.id;
  item.max_points = w;
  item.passed = t.status == check::TermStatus::Pass;
  if (item.passed) {
    item.points = w;
    return item;
  }
  item.charge = Charge::Unexplained;
  if (explained_failure(t)) {
    item.charge = Charge::Mistake;
    if (rules.mode == "per_term") {
      item.mistakes = t.diagnosis->mistakes;
    } else {
      for (const auto& m : t.diagnosis->mistakes)
        if (site.at(m) == t.id) item.mistakes.push_back(m);
      if (item.mistakes.empty()) {
        item.charge = Charge::Excused;
        item.mistakes = {t.diagnosis->mistakes.front()};
        item.charged_under = site.at(item.mistakes.front());
        item.points = w;
        return item;
      }
    }
  }
  if (rules.partial == "samples") {
    item.partial = true;
    item.decided = t.fit.decidable;
    item.within = std::max(0, t.fit.decidable - t.fit.failed);
    item.points = partial_points(w, item.decided ? 1.0 * item.within / item.decided : 0.0, rules);
  }
  return item;
}

std::string pts(double p) { return points_str(p) + (p == 1 ? " point" : " points"); }

}  // namespace

const char* charge_name(Charge c) {
  switch (c) {
    case Charge::Pass: return "pass";
    case Charge::Mistake: return "mistake";
    case Charge::Unexplained: return "unexplained";
    case Charge::Excused: return "excused";
  }
  return "pass";
}

const std::map<std::string, double>& default_term_points() {
  static const std::map<std::string, double> points = {
      {"ambient", 1},       {"diffuse", 2},  {"specular", 2},         {"attenuation", 1},
      {"spot", 2},          {"on_flags", 1}, {"normal_transform", 1}, {"sum", 1},
      {"interpolation", 1}, {"elements", 1}, {"position", 1}};
  return points;
}

double partial_points(double weight, double fraction, const spec::Scoring& rules) {
  const double step = rules.round_to > 0 ? rules.round_to : 0.01;
  const double steps = weight * std::clamp(fraction, 0.0, 1.0) / step;
  // A hair of slack so that 0.29 / 0.01 (28.999999...) rounds down to 29, not 28.
  const double n = rules.rounding == "up"        ? std::ceil(steps - 1e-9)
                   : rules.rounding == "nearest" ? std::round(steps)
                                                 : std::floor(steps + 1e-9);
  const double p = std::round(n * step * 1e9) / 1e9;
  return std::clamp(p, 0.0, weight);
}

Score score_check(const check::CheckResult& result, const std::map<std::string, double>& overrides,
                  const spec::Scoring& rules) {
  Score s;
  s.rules = rules;
  const auto site = charge_sites(result);
  for (const auto& t : result.terms) {
    if (t.status == check::TermStatus::Skipped) continue;
    s.items.push_back(decide(t, weight_of(t.id, overrides), rules, site));
    s.max_points += s.items.back().max_points;
    s.points += s.items.back().points;
  }
  s.points = std::round(s.points * 1e9) / 1e9;
  return s;
}

Score score_check(const check::CheckResult& result, const ReportContext& context) {
  return score_check(result, context.points, context.scoring);
}

std::string score_note(const ScoreItem& item) {
  const std::string of = points_str(item.points) + " of " + pts(item.max_points);
  std::string s;
  switch (item.charge) {
    case Charge::Pass: return "passes: " + of;
    case Charge::Excused:
      return "fails because of `" + item.mistakes.front() + "`, charged under " +
             term_title(item.charged_under) + ": keeps its " + pts(item.max_points);
    case Charge::Mistake: {
      s = item.mistakes.size() == 1 ? "mistake" : "mistakes";
      for (size_t i = 0; i < item.mistakes.size(); ++i)
        s += (i ? ", `" : " `") + item.mistakes[i] + "`";
      s += " charged here: " + of;
      break;
    }
    case Charge::Unexplained: s = "charged here (no named mistake explains it): " + of; break;
  }
  if (item.partial) {
    const std::string pct =
        short_num(item.decided ? 100.0 * item.within / item.decided : 0.0) + "%";
    s += " (partial credit: " + std::to_string(item.within) + " of " +
         std::to_string(item.decided) + " decided samples within tolerance, " + pct + ")";
  }
  return s;
}

std::string scoring_words(const spec::Scoring& rules) {
  std::string s = rules.mode == "per_term"
                      ? "per term (every failing term costs its points)"
                      : "per mistake (each named mistake costs its points once, at its own term)";
  if (rules.partial == "samples")
    return s + ", partial credit by the fraction of samples within tolerance, rounded " +
           rules.rounding + " to " + points_str(rules.round_to);
  return s + ", no partial credit";
}

void put_score_json(nlohmann::json& j, const Score& score) {
  nlohmann::json items = nlohmann::json::array();
  for (const auto& it : score.items) {
    nlohmann::json i = {{"id", it.id},
                        {"points", it.points},
                        {"max_points", it.max_points},
                        {"passed", it.passed},
                        {"charge", charge_name(it.charge)},
                        {"note", score_note(it)}};
    if (!it.mistakes.empty()) i["mistakes"] = it.mistakes;
    if (!it.charged_under.empty()) i["charged_under"] = it.charged_under;
    if (it.partial) i["partial"] = {{"within", it.within}, {"decided", it.decided}};
    items.push_back(std::move(i));
  }
  j["score"] = score.points;
  j["max_score"] = score.max_points;
  j["scoring"] = {{"mode", score.rules.mode},
                  {"partial", score.rules.partial},
                  {"round_to", score.rules.round_to},
                  {"rounding", score.rules.rounding}};
  j["score_items"] = std::move(items);
}

}  // namespace fiatlux::report
