#include "grade/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "grade/files.h"
#include "grade/json_get.h"

namespace fiatlux::grade {
namespace {

// Rounded so that the file reads well and two runs agree to the digit.
double round4(double v) { return std::round(v * 1e4) / 1e4; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string num_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> failed_terms(const StudentRow& r) {
  std::vector<std::string> out;
  for (const auto& [id, ok] : r.terms)
    if (!ok) out.push_back(id);
  return out;
}

// Counts sorted by count (most first), then by key.
nlohmann::json ranked(const std::map<std::string, int>& counts, const char* key, int students) {
  std::vector<std::pair<std::string, int>> v(counts.begin(), counts.end());
  std::stable_sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.second > b.second; });
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [k, n] : v)
    out.push_back(
        {{key, k}, {"students", n}, {"share", students ? round4(1.0 * n / students) : 0.0}});
  return out;
}

}  // namespace

StudentRow row_from_report(const std::string& name, const nlohmann::json& rep) {
  StudentRow r;
  r.name = name;
  r.score = get_number(rep, "score");
  r.max_score = get_number(rep, "max_score");
  r.verdict = get_string(rep, "verdict", "error");
  r.error = get_string(rep, "error");
  if (rep.contains("score_items") && rep["score_items"].is_array())
    for (const auto& it : rep["score_items"])
      r.terms.emplace_back(get_string(it, "id", "?"), get_bool(it, "passed"));
  if (rep.contains("mistakes") && rep["mistakes"].is_array())
    for (const auto& m : rep["mistakes"])
      if (m.is_string()) r.mistakes.push_back(m);
  return r;
}

nlohmann::json summary_json(const std::map<std::string, StudentRow>& rows,
                            const std::vector<std::string>& pending) {
  nlohmann::json students = nlohmann::json::array();
  std::map<std::string, int> verdicts = {{"pass", 0}, {"fail", 0}, {"error", 0}};
  std::vector<std::string> term_order;
  std::map<std::string, std::pair<int, int>> terms;  // id → passed, scored
  std::map<std::string, int> mistakes, errors;
  double total = 0, total_fraction = 0;
  for (const auto& [name, r] : rows) {
    students.push_back({{"name", name},
                        {"score", r.score},
                        {"max_score", r.max_score},
                        {"verdict", r.verdict},
                        {"failed_terms", failed_terms(r)},
                        {"mistakes", r.mistakes},
                        {"error", r.error}});
    verdicts[r.verdict]++;
    total += r.score;
    total_fraction += r.max_score > 0 ? r.score / r.max_score : 0;
    for (const auto& [id, ok] : r.terms) {
      if (!terms.count(id)) term_order.push_back(id);
      terms[id].first += ok ? 1 : 0;
      terms[id].second += 1;
    }
    for (const auto& m : r.mistakes) mistakes[m]++;
    if (!r.error.empty()) errors[r.error]++;
  }
  const int n = static_cast<int>(rows.size());
  nlohmann::json term_rates = nlohmann::json::array();
  for (const auto& id : term_order) {
    const auto [passed, scored] = terms[id];
    term_rates.push_back({{"id", id},
                          {"passed", passed},
                          {"scored", scored},
                          {"pass_rate", scored ? round4(1.0 * passed / scored) : 0.0}});
  }
  nlohmann::json cls = {{"students", n + static_cast<int>(pending.size())},
                        {"graded", n},
                        {"pending", pending.size()},
                        {"verdicts", verdicts},
                        {"mean_score", n ? round4(total / n) : 0.0},
                        {"mean_fraction", n ? round4(total_fraction / n) : 0.0},
                        {"terms", term_rates},
                        {"mistakes", ranked(mistakes, "id", n)},
                        {"errors", ranked(errors, "error", n)}};
  return {{"class", cls}, {"students", students}, {"pending", pending}};
}

std::string summary_csv(const std::map<std::string, StudentRow>& rows) {
  std::string s = "name,score,max_score,verdict,failed_terms,mistakes,error\n";
  for (const auto& [name, r] : rows)
    s += csv_field(name) + "," + num_text(r.score) + "," + num_text(r.max_score) + "," +
         csv_field(r.verdict) + "," + csv_field(join(failed_terms(r), ";")) + "," +
         csv_field(join(r.mistakes, ";")) + "," + csv_field(r.error) + "\n";
  return s;
}

std::string summary_text(const nlohmann::json& sum) {
  const auto& c = sum["class"];
  const auto& v = c["verdicts"];
  std::string s = "graded " + std::to_string(c["graded"].get<int>()) + " of " +
                  std::to_string(c["students"].get<int>()) + ": " +
                  std::to_string(v["pass"].get<int>()) + " pass, " +
                  std::to_string(v["fail"].get<int>()) + " fail, " +
                  std::to_string(v["error"].get<int>()) + " error; mean " +
                  num_text(100 * c["mean_fraction"].get<double>()) + "% of the points\n";
  if (!c["terms"].empty()) {
    s += "  term pass rates:";
    for (const auto& t : c["terms"])
      s += " " + t["id"].get<std::string>() + " " +
           num_text(std::round(100 * t["pass_rate"].get<double>())) + "%";
    s += "\n";
  }
  int shown = 0;
  for (const auto& m : c["mistakes"]) {
    if (shown++ == 0) s += "  most frequent mistakes:";
    if (shown > 5) break;
    s += " " + m["id"].get<std::string>() + " (" + std::to_string(m["students"].get<int>()) + ")";
  }
  if (shown) s += "\n";
  for (const auto& e : c["errors"])
    s += "  error: " + e["error"].get<std::string>() + " (" +
         std::to_string(e["students"].get<int>()) + ")\n";
  return s;
}

Status write_summary(const std::string& out_dir, const std::map<std::string, StudentRow>& rows,
                     const std::vector<std::string>& pending) {
  auto st = write_atomic(out_dir + "/summary.json", summary_json(rows, pending).dump(2) + "\n");
  if (!st) return st;
  return write_atomic(out_dir + "/summary.csv", summary_csv(rows));
}

}  // namespace fiatlux::grade
