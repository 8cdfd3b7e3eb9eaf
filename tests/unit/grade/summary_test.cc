#include "grade/internal/summary.h"

#include <gtest/gtest.h>

namespace fiatlux::grade {
namespace {

nlohmann::json report(const char* verdict, double score, double max,
                      std::vector<std::pair<const char*, bool>> terms,
                      std::vector<const char*> mistakes, const char* error = nullptr) {
  nlohmann::json items = nlohmann::json::array();
  for (auto [id, ok] : terms) items.push_back({{"id", id}, {"passed", ok}});
  nlohmann::json j = {{"verdict", verdict},
                      {"score", score},
                      {"max_score", max},
                      {"score_items", items},
                      {"mistakes", mistakes}};
  if (error) j["error"] = error;
  return j;
}

std::map<std::string, StudentRow> klass() {
  std::map<std::string, StudentRow> rows;
  rows["ann"] =
      row_from_report("ann", report("pass", 3, 3, {{"ambient", true}, {"diffuse", true}}, {}));
  rows["bob"] = row_from_report(
      "bob", report("fail", 1, 3, {{"ambient", true}, {"diffuse", false}}, {"diffuse_unclamped"}));
  rows["cy"] = row_from_report("cy", report("fail", 1, 3, {{"ambient", true}, {"diffuse", false}},
                                            {"diffuse_unclamped", "blinn_phong"}));
  rows["di, \"the\" hacker"] = row_from_report(
      "di, \"the\" hacker",
      report("error", 0, 3, {{"ambient", false}, {"diffuse", false}}, {}, "timed out after 10 s"));
  return rows;
}

TEST(Summary, RowsRatesAndRankedMistakes) {
  const auto j = summary_json(klass(), {"eve"});
  const auto& c = j["class"];
  EXPECT_EQ(c["students"], 5);
  EXPECT_EQ(c["graded"], 4);
  EXPECT_EQ(c["pending"], 1);
  EXPECT_EQ(c["verdicts"]["pass"], 1);
  EXPECT_EQ(c["verdicts"]["fail"], 2);
  EXPECT_EQ(c["verdicts"]["error"], 1);
  EXPECT_EQ(c["mean_score"], 1.25);
  ASSERT_EQ(c["terms"].size(), 2u);
  EXPECT_EQ(c["terms"][0]["id"], "ambient");
  EXPECT_EQ(c["terms"][0]["pass_rate"], 0.75);
  EXPECT_EQ(c["terms"][1]["id"], "diffuse");
  EXPECT_EQ(c["terms"][1]["pass_rate"], 0.25);
  ASSERT_EQ(c["mistakes"].size(), 2u);
  EXPECT_EQ(c["mistakes"][0]["id"], "diffuse_unclamped");  // the most frequent first
  EXPECT_EQ(c["mistakes"][0]["students"], 2);
  EXPECT_EQ(c["mistakes"][0]["share"], 0.5);
  EXPECT_EQ(c["errors"][0]["error"], "timed out after 10 s");
  EXPECT_EQ(j["pending"], nlohmann::json::array({"eve"}));
  ASSERT_EQ(j["students"].size(), 4u);
  EXPECT_EQ(j["students"][0]["name"], "ann");
  EXPECT_EQ(j["students"][1]["failed_terms"], nlohmann::json::array({"diffuse"}));
}

TEST(Summary, CsvQuotesWhatNeedsIt) {
  const auto csv = summary_csv(klass());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "name,score,max_score,verdict,failed_terms,mistakes,error");
  EXPECT_NE(csv.find("\nbob,1,3,fail,diffuse,diffuse_unclamped,\n"), std::string::npos);
  EXPECT_NE(csv.find("\ncy,1,3,fail,diffuse,diffuse_unclamped;blinn_phong,\n"), std::string::npos);
  EXPECT_NE(
      csv.find("\n\"di, \"\"the\"\" hacker\",0,3,error,ambient;diffuse,,timed out after 10 s\n"),
      std::string::npos);
}

TEST(Summary, TextForTheTerminal) {
  const auto t = summary_text(summary_json(klass(), {}));
  EXPECT_NE(t.find("graded 4 of 4: 1 pass, 2 fail, 1 error"), std::string::npos) << t;
  EXPECT_NE(t.find("diffuse_unclamped (2)"), std::string::npos) << t;
  EXPECT_NE(t.find("error: timed out after 10 s (1)"), std::string::npos) << t;
}

TEST(Summary, AnEmptyClass) {
  const auto j = summary_json({}, {});
  EXPECT_EQ(j["class"]["graded"], 0);
  EXPECT_EQ(summary_csv({}), "name,score,max_score,verdict,failed_terms,mistakes,error\n");
}

}  // namespace
}  // namespace fiatlux::grade
