#include "grade/internal/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <filesystem>

#include "grade/internal/dashboard.h"
#include "grade/explain.h"
#include "grade/internal/files.h"
#include "report/atomic_write.h"
#include "report/formats.h"
#include "grade/internal/json_get.h"
#include "grade/internal/names.h"
#include "common/strings.h"

namespace fiatlux::grade {
namespace {

// Rounded so that the file reads well and two runs agree to the digit.
double round4(double v) { return std::round(v * 1e4) / 1e4; }

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string num_text(double v) { return short_num(v, 6); }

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

// The bin of a score fraction: tenths, the last bin holding full marks only.
int histogram_bin(const StudentRow& r) {
  const double f = r.max_score > 0 ? r.score / r.max_score : 0.0;
  if (f >= 1.0) return 10;
  return std::clamp(static_cast<int>(std::floor(f * 10 + 1e-9)), 0, 9);
}

nlohmann::json histogram_json(const std::vector<int>& bins) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(bins.size()); ++i)
    out.push_back({{"from", i / 10.0},
                   {"to", i < 10 ? (i + 1) / 10.0 : 1.0},
                   {"students", bins[static_cast<size_t>(i)]}});
  return out;
}

// Each ranked mistake with the names of the students who made it ("who").
nlohmann::json with_students(nlohmann::json ranked, std::map<std::string, nlohmann::json>& who) {
  for (auto& m : ranked) m["who"] = who[m["id"].get<std::string>()];
  return ranked;
}

// The name as JSON holds it (names.h), and the flag when it is escaped.
void put_name(nlohmann::json& j, const std::string& name) {
  bool escaped = false;
  j["name"] = json_name(name, &escaped);
  if (escaped) j["name_escaped"] = true;
}

}  // namespace

std::string csv_field(const std::string& in) {
  std::string s = in;
  if (!s.empty() && std::string("=+-@\t\r").find(s[0]) != std::string::npos) s = "'" + s;
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

StudentRow row_from_report(const std::string& name, const nlohmann::json& rep) {
  StudentRow r;
  r.name = name;
  r.score = get_number(rep, "score");
  r.max_score = get_number(rep, "max_score");
  r.verdict = get_string(rep, "verdict", "error");
  r.error = get_string(rep, "error");
  r.fail_reason = get_string(rep, "fail_reason");
  if (rep.contains("score_items") && rep["score_items"].is_array())
    for (const auto& it : rep["score_items"])
      r.terms.emplace_back(get_string(it, "id", "?"), get_bool(it, "passed"));
  if (rep.contains("mistakes") && rep["mistakes"].is_array())
    for (const auto& m : rep["mistakes"])
      if (m.is_string()) r.mistakes.push_back(m);
  r.explain_page = explain_html(shown_name(name), rep);
  return r;
}

nlohmann::json summary_json(const std::map<std::string, StudentRow>& rows,
                            const std::vector<std::string>& pending,
                            const std::vector<NotGraded>& not_graded) {
  nlohmann::json students = nlohmann::json::array();
  std::map<std::string, int> verdicts = {{"pass", 0}, {"fail", 0}, {"error", 0}};
  std::vector<std::string> term_order;
  std::map<std::string, std::pair<int, int>> terms;  // id → passed, scored
  std::map<std::string, int> mistakes, errors;
  std::map<std::string, nlohmann::json> who;  // mistake → the students who made it
  std::vector<int> histogram(11, 0);          // score fraction: [0, 0.1), ..., [0.9, 1), 1
  double total = 0, total_fraction = 0;
  for (const auto& [name, r] : rows) {
    nlohmann::json row = nlohmann::json::object();
    put_name(row, name);
    row.update({{"score", r.score},
                {"max_score", r.max_score},
                {"verdict", r.verdict},
                {"failed_terms", failed_terms(r)},
                {"mistakes", r.mistakes},
                {"error", r.error}});
    if (!r.fail_reason.empty()) row["fail_reason"] = r.fail_reason;
    students.push_back(std::move(row));
    verdicts[r.verdict]++;
    total += r.score;
    total_fraction += r.max_score > 0 ? r.score / r.max_score : 0;
    for (const auto& [id, ok] : r.terms) {
      if (!terms.count(id)) term_order.push_back(id);
      terms[id].first += ok ? 1 : 0;
      terms[id].second += 1;
    }
    for (const auto& m : r.mistakes) {
      mistakes[m]++;
      who[m].push_back(json_name(name));
    }
    histogram[histogram_bin(r)]++;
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
  nlohmann::json pending_names = nlohmann::json::array(), pending_escaped;
  for (const auto& p : pending) {
    bool escaped = false;
    pending_names.push_back(json_name(p, &escaped));
    if (escaped) pending_escaped.push_back(pending_names.back());
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& e : not_graded) {
    nlohmann::json row = nlohmann::json::object();
    put_name(row, e.name);
    row["reason"] = e.reason;
    skipped.push_back(std::move(row));
  }
  nlohmann::json cls = {{"students", n + static_cast<int>(pending.size())},
                        {"graded", n},
                        {"pending", pending.size()},
                        {"not_graded", not_graded.size()},
                        {"verdicts", verdicts},
                        {"mean_score", n ? round4(total / n) : 0.0},
                        {"mean_fraction", n ? round4(total_fraction / n) : 0.0},
                        {"terms", term_rates},
                        {"histogram", histogram_json(histogram)},
                        {"mistakes", with_students(ranked(mistakes, "id", n), who)},
                        {"errors", ranked(errors, "error", n)}};
  nlohmann::json out = {
      {"class", cls}, {"students", students}, {"pending", pending_names}, {"not_graded", skipped}};
  if (!pending_escaped.is_null()) out["pending_escaped"] = pending_escaped;
  return out;
}

std::string summary_csv(const std::map<std::string, StudentRow>& rows,
                        const std::vector<std::string>& pending,
                        const std::vector<NotGraded>& not_graded) {
  std::string s = "name,score,max_score,verdict,failed_terms,mistakes,error\n";
  for (const auto& [name, r] : rows)
    s += csv_field(json_name(name)) + "," + num_text(r.score) + "," + num_text(r.max_score) + "," +
         csv_field(r.verdict) + "," + csv_field(join(failed_terms(r), ";")) + "," +
         csv_field(join(r.mistakes, ";")) + "," + csv_field(r.error) + "\n";
  for (const auto& p : pending) s += csv_field(json_name(p)) + ",,,pending,,,\n";
  for (const auto& e : not_graded)
    s += csv_field(json_name(e.name)) + ",,,not graded,,," + csv_field(e.reason) + "\n";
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
  if (c.value("not_graded", 0) > 0)
    s += "  not graded (not submission folders, listed in summary.csv): " +
         std::to_string(c["not_graded"].get<int>()) + "\n";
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
    s += "  error: " + visible_text(e["error"].get<std::string>(), false) + " (" +
         std::to_string(e["students"].get<int>()) + ")\n";
  return s;
}

namespace {

// Each student's files for the dashboard's links, writing explain.html where it is stale.
std::map<std::string, StudentLinks> student_pages(const std::string& out_dir,
                                                  const std::map<std::string, StudentRow>& rows) {
  namespace fs = std::filesystem;
  std::map<std::string, StudentLinks> links;
  for (const auto& [name, r] : rows) {
    bool escaped = false;
    const std::string shown = json_name(name, &escaped);
    const std::string dir = out_dir + "/" + name;
    std::error_code ec;
    if (escaped || !fs::is_directory(dir, ec)) continue;
    StudentLinks l;
    // The page a person reads first: the HTML report, else the text, else report.json.
    for (const char* format : {"html", "text", "json"}) {
      const std::string f = report::find_format(format)->file;
      if (l.report.empty() && fs::is_regular_file(dir + "/" + f, ec)) l.report = name + "/" + f;
    }
    const std::string page = dir + "/explain.html";
    auto now = read_whole(page);
    if ((now && *now == r.explain_page) ||
        (!r.explain_page.empty() &&
         report::write_file_atomic(page, r.explain_page, ErrorKind::Internal)))
      l.explain = name + "/explain.html";
    links[shown] = l;
  }
  return links;
}

}  // namespace

Status write_summary(const std::string& out_dir, const std::map<std::string, StudentRow>& rows,
                     const std::vector<std::string>& pending,
                     const std::vector<NotGraded>& not_graded) {
  // Every name is valid UTF-8 by now (names.h); replace is the backstop for any other string.
  const nlohmann::json summary = summary_json(rows, pending, not_graded);
  const std::string json = summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  auto st = report::write_file_atomic(out_dir + "/summary.json", json + "\n", ErrorKind::Internal);
  if (!st) return st;
  st = report::write_file_atomic(out_dir + "/summary.csv", summary_csv(rows, pending, not_graded),
                                 ErrorKind::Internal);
  if (!st) return st;
  return report::write_file_atomic(out_dir + "/summary.html",
                                   dashboard_html(summary, student_pages(out_dir, rows)),
                                   ErrorKind::Internal);
}

}  // namespace fiatlux::grade
