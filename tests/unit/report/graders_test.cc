// Gradescope, PrairieLearn and JUnit: exactly the fields the platforms read, points from the
// spec, a compile failure scored 0 with the compiler's message, PrairieLearn's 1 MB limit.
#include <gtest/gtest.h>

#include <set>

#include "fixtures.h"
#include "report/gradescope.h"
#include "report/junit.h"
#include "report/prairielearn.h"
#include "report/score.h"

namespace fiatlux::report {
namespace {

using testing::compile_error_result;
using testing::context;
using testing::failing_result;

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) out.insert(it.key());
  return out;
}

// Gradescope's results.json, as its specification documents it.
const std::set<std::string> kGradescopeTop = {
    "score",         "execution_time",     "output",
    "output_format", "test_output_format", "test_name_format",
    "visibility",    "stdout_visibility",  "extra_data",
    "tests",         "leaderboard"};
const std::set<std::string> kGradescopeTest = {
    "score",  "max_score",     "status", "name",       "name_format", "number",
    "output", "output_format", "tags",   "visibility", "extra_data"};
const std::set<std::string> kFormats = {"text", "html", "simple_format", "md", "ansi"};

TEST(Gradescope, CarriesOnlyDocumentedFieldsAndEveryOneItNeeds) {
  const auto j = gradescope_json(failing_result(), context());
  for (const auto& k : keys(j)) EXPECT_TRUE(kGradescopeTop.count(k)) << "unknown field " << k;
  for (const char* k : {"score", "execution_time", "output", "output_format", "tests"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(kFormats.count(j["output_format"].get<std::string>()));
  ASSERT_TRUE(j["tests"].is_array());
  for (const auto& t : j["tests"]) {
    EXPECT_EQ(keys(t), (std::set<std::string>{"name", "score", "max_score", "status", "output",
                                              "output_format", "visibility", "tags"}));
    for (const auto& k : keys(t)) EXPECT_TRUE(kGradescopeTest.count(k)) << k;
    EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed") << t["status"];
    EXPECT_TRUE(kFormats.count(t["output_format"].get<std::string>()));
    EXPECT_EQ(t["visibility"], "visible");
    EXPECT_TRUE(t["score"].is_number() && t["max_score"].is_number());
    EXPECT_LE(t["score"].get<double>(), t["max_score"].get<double>());
  }
  EXPECT_DOUBLE_EQ(j["execution_time"].get<double>(), 1.234);  // seconds
}

TEST(Gradescope, OneTestPerScoredTermPlusLintAndTheScoreIsTheirSum) {
  const auto r = failing_result();
  const auto j = gradescope_json(r, context());
  // ambient, diffuse, specular, position scored; attenuation skipped; plus lint.
  ASSERT_EQ(j["tests"].size(), 5u);
  EXPECT_EQ(j["tests"][0]["name"], "Lint");
  EXPECT_EQ(j["tests"][0]["status"], "passed");  // a warning is not an error
  EXPECT_NE(j["tests"][0]["output"].get<std::string>().find("uniform-unknown"), std::string::npos);
  double sum = 0;
  for (const auto& t : j["tests"]) sum += t["score"].get<double>();
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), sum);
  EXPECT_DOUBLE_EQ(sum, score_check(r).points);
  const auto& diffuse = j["tests"][2];
  EXPECT_EQ(diffuse["name"], "Diffuse");
  EXPECT_EQ(diffuse["status"], "failed");
  EXPECT_EQ(diffuse["score"], 0.0);
  EXPECT_EQ(diffuse["max_score"], default_term_points().at("diffuse"));
  const std::string out = diffuse["output"];
  EXPECT_NE(out.find("**Mistake `diffuse_unclamped`**"), std::string::npos) << out;
  EXPECT_NE(out.find("max(dot(n, l), 0.0)"), std::string::npos) << out;
  EXPECT_NE(out.find("312 of 1024 samples failed"), std::string::npos) << out;
  EXPECT_EQ(diffuse["tags"], nlohmann::json({"diffuse", "diffuse_unclamped"}));
}

TEST(Gradescope, TheSpecsPointsOverrideTheDefaults) {
  auto c = context();
  c.points = {{"diffuse", 5}, {"ambient", 0.5}};
  const auto j = gradescope_json(failing_result(), c);
  EXPECT_EQ(j["tests"][1]["max_score"], 0.5);
  EXPECT_EQ(j["tests"][1]["score"], 0.5);
  EXPECT_EQ(j["tests"][2]["max_score"], 5.0);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0.5 + 2 + 1);  // ambient + specular + position
}

TEST(Gradescope, ACompileFailureScoresZeroAndShowsTheCompiler) {
  const auto j = gradescope_json(compile_error_result(), context());
  EXPECT_EQ(j["score"], 0.0);
  const std::string out = j["output"];
  EXPECT_NE(out.find("do not compile"), std::string::npos) << out;
  EXPECT_NE(out.find("dir/shader.frag:50:5: syntax error, unexpected VEC3"), std::string::npos)
      << out;
  EXPECT_EQ(j["tests"][0]["status"], "failed");
  for (const auto& t : j["tests"]) EXPECT_EQ(t["score"], 0.0);
  double max = 0;
  for (const auto& t : j["tests"]) max += t["max_score"].get<double>();
  EXPECT_DOUBLE_EQ(max, score_check(compile_error_result()).max_points);  // the full total
}

TEST(Gradescope, ACheckThatCouldNotRunSaysItIsNotTheStudentsFault) {
  check::CheckResult r;
  r.error = "no GL driver";
  const auto j = gradescope_json(r, context());
  EXPECT_EQ(j["score"], 0.0);
  EXPECT_NE(j["output"].get<std::string>().find("not a problem with your submission"),
            std::string::npos);
}

TEST(PrairieLearn, CarriesTheFieldsItsExternalGraderReads) {
  const auto j = prairielearn_json(failing_result(), context());
  EXPECT_EQ(keys(j),
            (std::set<std::string>{"gradable", "score", "message", "output", "images", "tests"}));
  EXPECT_EQ(j["gradable"], true);
  const double score = j["score"];
  EXPECT_GE(score, 0.0);
  EXPECT_LE(score, 1.0);
  EXPECT_DOUBLE_EQ(score, score_check(failing_result()).fraction());
  for (const auto& t : j["tests"]) {
    EXPECT_EQ(keys(t), (std::set<std::string>{"name", "description", "points", "max_points",
                                              "message", "output", "images"}));
    EXPECT_LE(t["points"].get<double>(), t["max_points"].get<double>());
  }
  EXPECT_EQ(j["tests"][2]["name"], "Diffuse");
  EXPECT_NE(j["tests"][2]["message"].get<std::string>().find("diffuse_unclamped"),
            std::string::npos);
  EXPECT_TRUE(j["images"].empty());  // no renders kept: nothing to show
}

TEST(PrairieLearn, RendersAreDataUrlImagesWithLabels) {
  auto r = failing_result();
  check::RenderImage img;
  img.width = 4;
  img.height = 3;
  img.state.assign(12, check::RenderImage::kDecided);
  img.expected.assign(12, glm::vec3(0.5f));
  img.got.assign(12, glm::vec3(0.5f));
  img.ratio.assign(12, 0.1f);
  img.failed.assign(12, 0);
  r.renders = {img};
  const auto j = prairielearn_json(r, context());
  ASSERT_EQ(j["images"].size(), 4u);  // reference, yours, the difference, error / tolerance
  for (const auto& i : j["images"]) {
    EXPECT_EQ(keys(i), (std::set<std::string>{"label", "url"}));
    EXPECT_EQ(i["url"].get<std::string>().rfind("data:image/png;base64,iVBOR", 0), 0u);
  }
}

TEST(PrairieLearn, ACompileFailureIsNotGradableWithTheCompilersMessage) {
  const auto j = prairielearn_json(compile_error_result(), context());
  EXPECT_EQ(j["gradable"], false);
  ASSERT_TRUE(j.contains("format_errors"));
  EXPECT_EQ(j["format_errors"][0], "dir/shader.frag:50:5: syntax error, unexpected VEC3");
  EXPECT_EQ(j["score"], 0.0);
}

TEST(PrairieLearn, StaysUnderItsSizeLimit) {
  auto r = failing_result();
  r.terms[1].diagnosis->explanation = std::string(300000, 'x');  // absurdly long
  PrairieLearnOptions o;
  o.max_bytes = 50000;
  const auto j = prairielearn_json(r, context(), o);
  EXPECT_LE(j.dump().size(), o.max_bytes);
  EXPECT_NE(j["tests"][2]["output"].get<std::string>().find("cut to fit"), std::string::npos);
  EXPECT_LE(prairielearn_json(failing_result(), context()).dump().size(), 1000000u);
}

TEST(JUnit, OneTestcasePerTermWithFailureSkippedAndEscaping) {
  const std::string x = junit_xml(failing_result(), context());
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", 0), 0u);
  EXPECT_NE(x.find("tests=\"6\" failures=\"1\" errors=\"0\" skipped=\"1\" time=\"1.234\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<testcase classname=\"fiatlux.terms\" name=\"diffuse\" time=\"0.000\">"
                   "<failure message=\"Diffuse: 312 of 1024 samples failed; max error 0.25 "
                   "(mistake diffuse_unclamped)\" type=\"diffuse_unclamped\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<skipped message=\"the spec has no point light\"/>"), std::string::npos);
  EXPECT_NE(x.find("<testcase classname=\"fiatlux.terms\" name=\"ambient\" time=\"0.000\"/>"),
            std::string::npos);
  // The lint warning's message, escaped, in the passing lint testcase's output.
  EXPECT_NE(x.find("&lt;&amp; &quot;quoted&quot;&gt;"), std::string::npos) << x;
  EXPECT_EQ(x.find("<&"), std::string::npos);
  EXPECT_EQ(x.find("</testsuites>\n"), x.size() - 14);
}

TEST(JUnit, ACheckThatCouldNotRunIsAnError) {
  check::CheckResult r;
  r.error = "no GL driver <egl>";
  const std::string x = junit_xml(r, context());
  EXPECT_NE(x.find("errors=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("<error message=\"no GL driver &lt;egl&gt;\" type=\"internal\">"),
            std::string::npos)
      << x;
}

}  // namespace
}  // namespace fiatlux::report
