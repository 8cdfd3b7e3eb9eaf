// The class dashboard (grade/internal/dashboard.h) holds summary.json's figures; explain (grade/explain.h)
// reads how each point was decided from a record.
#include <gtest/gtest.h>

#include "grade/internal/dashboard.h"
#include "grade/explain.h"
#include "grade/internal/summary.h"

namespace fiatlux::grade {
namespace {

nlohmann::json record(double score, double max, const char* verdict,
                      std::vector<const char*> mistakes, const char* error = nullptr) {
  nlohmann::json j = {{"verdict", verdict},
                      {"score", score},
                      {"max_score", max},
                      {"mistakes", mistakes},
                      {"score_items", nlohmann::json::array()}};
  if (error) j["error"] = error;
  return j;
}

std::map<std::string, StudentRow> klass() {
  std::map<std::string, StudentRow> rows;
  rows["ann"] = row_from_report("ann", record(13, 13, "pass", {}));
  rows["bob"] = row_from_report("bob", record(12, 13, "fail", {"attenuation_linear"}));
  rows["cy <b>"] = row_from_report("cy <b>", record(6.5, 13, "fail", {"attenuation_linear"}));
  rows["di"] = row_from_report("di", record(0, 13, "error", {}, "timed out after 10 s"));
  return rows;
}

TEST(Dashboard, TheHistogramCountsEveryGradedStudentInTenths) {
  const auto j = summary_json(klass(), {});
  const auto& h = j["class"]["histogram"];
  ASSERT_EQ(h.size(), 11u);
  EXPECT_EQ(h[0]["students"], 1);   // di: 0
  EXPECT_EQ(h[5]["students"], 1);   // cy: 0.5
  EXPECT_EQ(h[9]["students"], 1);   // bob: 0.92
  EXPECT_EQ(h[10]["students"], 1);  // ann: full marks
  EXPECT_EQ(j["class"]["mistakes"][0]["who"], nlohmann::json::array({"bob", "cy <b>"}));
}

TEST(Dashboard, ThePageHoldsTheSummarysFiguresAndEscapesNames) {
  const auto j = summary_json(klass(), {"eve"});
  std::map<std::string, StudentLinks> links = {{"bob", {"bob/report.html", "bob/explain.html"}},
                                               {"cy <b>", {"cy <b>/report.txt", ""}}};
  const std::string page = dashboard_html(j, links);
  EXPECT_NE(page.find("data-mistake=\"attenuation_linear\" data-students=\"2\""),
            std::string::npos);
  EXPECT_NE(page.find("class=\"errored\" data-name=\"di\""), std::string::npos);
  EXPECT_NE(page.find("timed out after 10 s"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"bob/report.html\">bob</a>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"cy%20%3Cb%3E/report.txt\">cy &lt;b&gt;</a>"), std::string::npos)
      << page;
  EXPECT_NE(page.find("href=\"bob/explain.html\""), std::string::npos);
  EXPECT_EQ(page.find("<b>\""), std::string::npos);  // no raw name as markup
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_NE(page.find("eve: pending"), std::string::npos);
}

nlohmann::json student_record() {
  nlohmann::json terms = nlohmann::json::array();
  terms.push_back({{"id", "attenuation"},
                   {"status", "fail"},
                   {"samples", 2048},
                   {"decidable", 2048},
                   {"failed", 2048},
                   {"undecidable", 0},
                   {"misplaced", 0},
                   {"probes", {"attenuation.c_0.25"}},
                   {"notes", nlohmann::json::array()},
                   {"worst",
                    {{"probe", "attenuation.c_0.25"},
                     {"pixel", 630},
                     {"position", {0.1, 1.5, -1.9}},
                     {"expected", {0.0592, 0.0638, 0.0371}},
                     {"got", {0.2655, 0.268, 0.1706}},
                     {"bound", {1.8e-6, 1.8e-6, 1.5e-6}},
                     {"error_over_bound", 114000.0}}},
                   {"diagnosis",
                    {{"mistake", "attenuation_linear"},
                     {"explanation", "your light falls off as 1/(c d)"},
                     {"fitted", {{"attenuation_exponent", 1.0}}}}}});
  terms.push_back({{"id", "sum"},
                   {"status", "fail"},
                   {"decidable", 1022},
                   {"failed", 550},
                   {"probes", {"sum.all_lights"}}});
  nlohmann::json items = nlohmann::json::array();
  items.push_back({{"id", "attenuation"},
                   {"points", 0},
                   {"max_points", 1},
                   {"passed", false},
                   {"charge", "mistake"},
                   {"mistakes", {"attenuation_linear"}},
                   {"note", "mistake `attenuation_linear` charged here: 0 of 1 point"}});
  items.push_back({{"id", "sum"},
                   {"points", 1},
                   {"max_points", 1},
                   {"passed", false},
                   {"charge", "excused"},
                   {"charged_under", "attenuation"},
                   {"note", "fails because of `attenuation_linear`, charged under Attenuation"}});
  return {{"submission", "bob"},
          {"verdict", "fail"},
          {"score", 1},
          {"max_score", 2},
          {"scoring", {{"mode", "per_mistake"}, {"partial", "none"}}},
          {"terms", terms},
          {"score_items", items}};
}

TEST(Explain, EachPointWithItsProbesSamplesMistakeAndRule) {
  auto text = explain_text(student_record());
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text->find("submission: bob"), std::string::npos) << *text;
  EXPECT_NE(text->find("probes: attenuation.c_0.25"), std::string::npos) << *text;
  EXPECT_NE(text->find("2048 of 2048 decided failed"), std::string::npos) << *text;
  EXPECT_NE(text->find("mistake: attenuation_linear: your light falls off"), std::string::npos);
  EXPECT_NE(text->find("fitted: attenuation_exponent = 1"), std::string::npos);
  EXPECT_NE(text->find("per_mistake: the named mistake is charged here"), std::string::npos);
  EXPECT_NE(text->find("charged once, under Attenuation"), std::string::npos) << *text;
}

TEST(Explain, OneTermOrAClearError) {
  auto one = explain_text(student_record(), "sum");
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->find("Attenuation (attenuation)"), std::string::npos) << *one;
  EXPECT_NE(one->find("Sum of the lights (sum)"), std::string::npos) << *one;
  auto bad = explain_text(student_record(), "shininess");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::Usage);
  EXPECT_NE(bad.error().hint.find("attenuation, sum"), std::string::npos);
  EXPECT_FALSE(explain_text(nlohmann::json::array()).ok());
  EXPECT_NE(explain_html("bob", student_record()).find("../summary.html"), std::string::npos);
}

}  // namespace
}  // namespace fiatlux::grade
