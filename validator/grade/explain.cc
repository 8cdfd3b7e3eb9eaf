#include "grade/explain.h"

#include <cstdio>

#include "grade/internal/json_get.h"
#include "report/term_text.h"
#include "report/xml.h"
#include "common/strings.h"

namespace fiatlux::grade {
namespace {

using nlohmann::json;

std::string num(double v) { return short_num(v); }

std::string vec(const json& v) {
  if (!v.is_array() || v.size() != 3) return "?";
  std::string s = "(";
  for (size_t i = 0; i < 3; ++i)
    s += (i ? ", " : "") + (v[i].is_number() ? num(v[i].get<double>()) : v[i].dump());
  return s + ")";
}

std::string join(const json& list) {
  std::string s;
  if (list.is_array())
    for (const auto& x : list)
      if (x.is_string()) s += (s.empty() ? "" : ", ") + x.get<std::string>();
  return s;
}

const json* find_term(const json& report, const std::string& id) {
  if (report.contains("terms") && report["terms"].is_array())
    for (const auto& t : report["terms"])
      if (get_string(t, "id") == id) return &t;
  return nullptr;
}

// The rule that decided an item, in words.
std::string policy(const json& item, const json& scoring) {
  const std::string charge = get_string(item, "charge", get_bool(item, "passed") ? "pass" : "");
  const std::string mode = get_string(scoring, "mode", "per_term");
  std::string s;
  if (charge == "pass") return "the term passes: it earns its weight";
  if (charge == "excused")
    s = mode + ": the mistake that explains it is charged once, under " +
        report::term_title(get_string(item, "charged_under")) + "; this term keeps its weight";
  else if (charge == "mistake")
    s = mode == "per_term" ? "per_term: every failing term costs its weight"
                           : "per_mistake: the named mistake is charged here, once";
  else s = mode + ": no named mistake explains the failure, so it is charged at this term";
  if (item.contains("partial") && item["partial"].is_object())
    s += "; partial credit (" + get_string(scoring, "partial") + "): weight x " +
         std::to_string(get_int(item["partial"], "within")) + "/" +
         std::to_string(get_int(item["partial"], "decided")) + ", rounded " +
         get_string(scoring, "rounding", "down") + " to " +
         num(get_number(scoring, "round_to", 0.01));
  return s;
}

std::string evidence(const json& t) {
  std::string s;
  const std::string probes = join(t.value("probes", json::array()));
  s += "  probes: " + (probes.empty() ? std::string("none ran") : probes) + "\n";
  s += "  samples: " + std::to_string(get_int(t, "failed")) + " of " +
       std::to_string(get_int(t, "decidable")) + " decided failed, " +
       std::to_string(get_int(t, "undecidable")) + " undecidable, " +
       std::to_string(get_int(t, "misplaced")) + " off their pixel\n";
  if (t.contains("worst") && t["worst"].is_object() && get_string(t, "status") == "fail") {
    const auto& w = t["worst"];
    s += "  worst: probe " + get_string(w, "probe") + " pixel " +
         std::to_string(get_int(w, "pixel")) + " at " + vec(w.value("position", json())) +
         (get_string(w, "setting").empty() ? "" : " (" + get_string(w, "setting") + ")") +
         ": expected " + vec(w.value("expected", json())) + ", got " + vec(w.value("got", json())) +
         ", bound " + vec(w.value("bound", json())) + " (" +
         num(get_number(w, "error_over_bound")) + " times the tolerance)\n";
  }
  if (t.contains("diagnosis") && t["diagnosis"].is_object()) {
    const auto& d = t["diagnosis"];
    s += "  mistake: " + get_string(d, "mistake") + ": " + get_string(d, "explanation") + "\n";
    if (d.contains("fitted") && d["fitted"].is_object())
      for (const auto& [k, v] : d["fitted"].items())
        s += "  fitted: " + k + " = " + (v.is_number() ? num(v.get<double>()) : v.dump()) + "\n";
    if (!get_string(d, "closest").empty())
      s += "  closest entry (not named): " + get_string(d, "closest") + "\n";
  }
  for (const auto& n : t.value("notes", json::array()))
    if (n.is_string()) s += "  note: " + n.get<std::string>() + "\n";
  return s;
}

}  // namespace

Expected<std::string> explain_text(const json& report, const std::string& term) {
  if (!report.is_object() || !report.contains("score_items") || !report["score_items"].is_array())
    return make_error(ErrorKind::Input, "not a fiatlux grade record: no \"score_items\"", {},
                      "give the report.json that fiatlux grade wrote in OUT/NAME/");
  const json scoring = report.value("scoring", json::object());
  std::string s;
  std::string ids;
  for (const auto& item : report["score_items"]) {
    const std::string id = get_string(item, "id");
    ids += (ids.empty() ? "" : ", ") + id;
    if (!term.empty() && id != term) continue;
    const std::string note = get_string(item, "note");
    const std::string points = report::points_str(get_number(item, "points")) + " of " +
                               report::points_str(get_number(item, "max_points")) + " points";
    s += "\n" + report::term_title(id) + " (" + id + "): " + (note.empty() ? points : note) + "\n";
    if (const json* t = find_term(report, id)) s += evidence(*t);
    s += "  rule: " + policy(item, scoring) + "\n";
  }
  if (!term.empty() && s.empty())
    return make_error(ErrorKind::Usage, "'" + term + "' is not a scored term of this record", {},
                      "scored terms: " + ids);
  const std::string who = get_string(report, "submission");
  std::string head = (who.empty() ? "" : "submission: " + who + "\n") +
                     "verdict: " + get_string(report, "verdict", "?") + "; " +
                     report::points_str(get_number(report, "score")) + " of " +
                     report::points_str(get_number(report, "max_score")) + " points, scoring " +
                     get_string(scoring, "mode", "per_term") + ", partial credit " +
                     get_string(scoring, "partial", "none") + "\n";
  if (!get_string(report, "error").empty()) head += "error: " + get_string(report, "error") + "\n";
  return head + s;
}

std::string explain_html(const std::string& name, const json& report) {
  auto text = explain_text(report);
  const std::string body = text ? *text : text.error().message;
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         report::xml_escape("fiatlux explain: " + name) +
         "</title>\n<style>body{font:14px/1.45 system-ui,sans-serif;margin:2em;max-width:70em}"
         "pre{white-space:pre-wrap;background:#f6f7f9;padding:1em;border-radius:6px}</style>\n"
         "</head>\n<body>\n<main id=\"explain\">\n<h1>" +
         report::xml_escape(name) +
         ": how each point was decided</h1>\n<p><a href=\"../summary.html\">the class</a>"
         " &middot; <a href=\"report.json\">report.json</a></p>\n<pre>" +
         report::xml_escape(body) + "</pre>\n</main>\n</body>\n</html>\n";
}

}  // namespace fiatlux::grade
