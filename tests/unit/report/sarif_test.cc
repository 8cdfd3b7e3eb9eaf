// SARIF 2.1.0 as GitHub code scanning requires it, GitHub workflow-command annotations, and the
// atomic file writer every report goes through.
#include <gtest/gtest.h>

#include <dirent.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/rule_ids.h"
#include "report/atomic_write.h"
#include "report/sarif.h"

namespace fiatlux::report {
namespace {

DiagnosticSink sample_diagnostics() {
  DiagnosticSink d;
  d.report(rules::kUniformMisspelled, {"my dir/shader.frag", 12, 7}, "'cutOff' is not 'cutoff'",
           "rename it");
  d.report(rules::kUniformUnused, {"my dir/shader.frag", 3, 0}, "'eye' is optimised out");
  d.report(rules::kHostLookupPerFrame, {"host.cpp", 40, 9}, "lookups every frame");
  d.report(rules::kLinkError, {}, "no main() in the vertex stage");
  d.report(rules::kDriverCompileError, {"/abs/shader.vert", 2, 1}, "the driver says no");
  return d;
}

SarifOptions options() {
  SarifOptions o;
  o.version = "0.1.0";
  o.rules = lint::rule_catalog();
  o.fallback_file = "my dir/shader.frag";
  return o;
}

TEST(Sarif, CarriesWhatGitHubCodeScanningRequires) {
  const auto j = sarif_json(sample_diagnostics(), options());
  EXPECT_EQ(j["version"], "2.1.0");
  EXPECT_TRUE(j.contains("$schema"));
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& run = j["runs"][0];
  const auto& driver = run["tool"]["driver"];
  EXPECT_EQ(driver["name"], "fiatlux");
  EXPECT_EQ(driver["version"], "0.1.0");
  std::vector<std::string> ids;
  for (const auto& r : driver["rules"]) {
    ids.push_back(r["id"]);
    for (const char* k : {"shortDescription", "fullDescription", "help"})
      EXPECT_FALSE(r[k]["text"].get<std::string>().empty()) << r["id"] << " " << k;
    const std::string level = r["defaultConfiguration"]["level"];
    EXPECT_TRUE(level == "error" || level == "warning" || level == "note") << level;
  }
  for (const auto& info : lint::rule_catalog())
    EXPECT_NE(std::find(ids.begin(), ids.end(), info.id), ids.end()) << info.id;
  ASSERT_EQ(run["results"].size(), 5u);
  for (const auto& r : run["results"]) {
    const std::string rule = r["ruleId"];
    ASSERT_LT(r["ruleIndex"].get<size_t>(), ids.size());
    EXPECT_EQ(ids[r["ruleIndex"].get<size_t>()], rule);  // every result's rule is in the table
    const std::string level = r["level"];
    EXPECT_TRUE(level == "error" || level == "warning" || level == "note") << level;
    EXPECT_FALSE(r["message"]["text"].get<std::string>().empty());
    ASSERT_EQ(r["locations"].size(), 1u) << rule;
    const auto& phys = r["locations"][0]["physicalLocation"];
    EXPECT_FALSE(phys["artifactLocation"]["uri"].get<std::string>().empty());
    if (phys.contains("region")) {
      EXPECT_GE(phys["region"]["startLine"].get<int>(), 1);
    }
  }
}

TEST(Sarif, LocationsLevelsAndUris) {
  const auto results = sarif_json(sample_diagnostics(), options())["runs"][0]["results"];
  const auto& misspelled = results[0];
  EXPECT_EQ(misspelled["level"], "error");
  EXPECT_EQ(misspelled["message"]["text"], "'cutOff' is not 'cutoff'\nhint: rename it");
  const auto& loc = misspelled["locations"][0]["physicalLocation"];
  EXPECT_EQ(loc["artifactLocation"]["uri"], "my%20dir/shader.frag");
  EXPECT_EQ(loc["region"]["startLine"], 12);
  EXPECT_EQ(loc["region"]["startColumn"], 7);
  // A line without a column: no startColumn.
  EXPECT_FALSE(results[1]["locations"][0]["physicalLocation"]["region"].contains("startColumn"));
  EXPECT_EQ(results[1]["level"], "warning");
  EXPECT_EQ(results[2]["level"], "note");
  // No position at all: the fallback file, and no region (SARIF lines start at 1).
  const auto& link = results[3]["locations"][0]["physicalLocation"];
  EXPECT_EQ(link["artifactLocation"]["uri"], "my%20dir/shader.frag");
  EXPECT_FALSE(link.contains("region"));
  EXPECT_EQ(results[4]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "file:///abs/shader.vert");
}

TEST(Sarif, RulesOutsideTheCatalogueGetAnEntry) {
  const auto j = sarif_json(sample_diagnostics(), options());
  const auto& rules = j["runs"][0]["tool"]["driver"]["rules"];
  int driver = 0;
  for (const auto& r : rules) driver += r["id"] == "driver-compile-error";
  EXPECT_EQ(driver, 1);
  EXPECT_EQ(rules[j["runs"][0]["results"][4]["ruleIndex"].get<size_t>()]["id"],
            "driver-compile-error");
}

TEST(Sarif, WithoutAFallbackAPositionlessResultHasNoLocation) {
  auto o = options();
  o.fallback_file.clear();
  const auto j = sarif_json(sample_diagnostics(), o);
  EXPECT_FALSE(j["runs"][0]["results"][3].contains("locations"));
}

TEST(GitHub, OneWorkflowCommandPerDiagnosticEscapedPerTheRules) {
  DiagnosticSink d;
  d.report(rules::kUniformType, {"a,b:c.frag", 4, 2}, "100% wrong\r\ntype", "use vec3");
  d.report(rules::kUniformUnused, {"s.frag", 9, 0}, "unused");
  d.report(rules::kHostLookupPerFrame, {"h.cpp", 0, 0}, "per frame");
  d.report(rules::kLinkError, {}, "no main");
  std::istringstream lines(github_annotations(d));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "::error file=a%2Cb%3Ac.frag,line=4,col=2,title=uniform-type::100%25 wrong%0D%0Atype"
            "%0Ahint: use vec3");
  std::getline(lines, line);
  EXPECT_EQ(line, "::warning file=s.frag,line=9,title=uniform-unused::unused");
  std::getline(lines, line);
  EXPECT_EQ(line, "::notice file=h.cpp,title=host-lookup-per-frame::per frame");
  std::getline(lines, line);
  EXPECT_EQ(line, "::error title=link-error::no main");
  EXPECT_FALSE(std::getline(lines, line));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicWrite, WritesReplacesAndLeavesNoTemporary) {
  char dir_template[] = "/tmp/fiatlux-report-test-XXXXXX";
  const std::string dir = ::mkdtemp(dir_template);
  const std::string path = dir + "/results.json";
  ASSERT_TRUE(write_file_atomic(path, "first").ok());
  EXPECT_EQ(slurp(path), "first");
  ASSERT_TRUE(write_file_atomic(path, "second, longer").ok());
  EXPECT_EQ(slurp(path), "second, longer");
  int entries = 0;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (auto* e = ::readdir(d)) entries += e->d_name[0] != '.';
    ::closedir(d);
  }
  EXPECT_EQ(entries, 1);  // no results.json.tmp.* left behind
  std::remove(path.c_str());
  ::rmdir(dir.c_str());
}

TEST(AtomicWrite, AMissingFolderIsAUsageErrorNamingThePath) {
  const auto s = write_file_atomic("/nonexistent-fiatlux-dir/out.json", "x");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Usage);
  EXPECT_NE(s.error().message.find("/nonexistent-fiatlux-dir/out.json"), std::string::npos);
}

}  // namespace
}  // namespace fiatlux::report
