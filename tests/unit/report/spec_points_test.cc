// The spec's optional "points": weights by term id, checked with positions like every other key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "spec/spec.h"

namespace fiatlux::spec {
namespace {

std::string bundled() {
  std::ifstream in(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The bundled spec with `"points": ...` added as its first key.
Expected<Spec> with_points(const std::string& points) {
  std::string text = bundled();
  text.insert(text.find('{') + 1, "\n  \"points\": " + points + ",");
  return parse_spec("test.json", text);
}

TEST(SpecPoints, AbsentMeansTheDefaults) {
  auto s = parse_spec("test.json", bundled());
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_TRUE(s->points.empty());
}

TEST(SpecPoints, WeightsByTermId) {
  auto s = with_points(R"({"diffuse": 3, "specular": 0.5, "position": 0})");
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_EQ(s->points,
            (std::map<std::string, double>{{"diffuse", 3}, {"specular", 0.5}, {"position", 0}}));
}

TEST(SpecPoints, AnUnknownTermIsAnErrorAtItsKeyWithASuggestion) {
  auto s = with_points(R"({"diffuse": 3, "difuse": 1})");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Input);
  EXPECT_EQ(s.error().where.file, "test.json");
  EXPECT_EQ(s.error().where.line, 2);
  EXPECT_EQ(s.error().where.column, 28);  // the key "difuse"
  EXPECT_NE(s.error().message.find("\"difuse\""), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("did you mean \"diffuse\""), std::string::npos);
}

TEST(SpecPoints, NegativeOrNonNumericWeightsAreRejectedWithAPosition) {
  for (const char* bad : {R"({"diffuse": -1})", R"({"diffuse": "2"})", R"([1, 2])"}) {
    auto s = with_points(bad);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_EQ(s.error().where.line, 2) << bad << ": " << s.error().format();
    EXPECT_GT(s.error().where.column, 0) << bad;
  }
}

// The bundled spec with `text` (keys and values) added at its top.
Expected<Spec> with_keys(const std::string& text) {
  std::string spec = bundled();
  spec.insert(spec.find('{') + 1, "\n  " + text + ",");
  return parse_spec("test.json", spec);
}

TEST(SpecScoring, DefaultsArePerMistakeWithoutPartialCredit) {
  auto s = parse_spec("test.json", bundled());
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_EQ(s->scoring.mode, "per_mistake");
  EXPECT_EQ(s->scoring.partial, "none");
}

TEST(SpecScoring, ReadsEveryKey) {
  auto s = with_keys(R"("scoring": "per_term", "partial": "samples", "partial_round_to": 0.5,
  "partial_rounding": "nearest")");
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_EQ(s->scoring.mode, "per_term");
  EXPECT_EQ(s->scoring.partial, "samples");
  EXPECT_DOUBLE_EQ(s->scoring.round_to, 0.5);
  EXPECT_EQ(s->scoring.rounding, "nearest");
}

TEST(SpecScoring, AnUnknownValueIsAnErrorAtItsPosition) {
  auto s = with_keys(R"("scoring": "per_mistkae")");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Input);
  EXPECT_EQ(s.error().where.file, "test.json");
  EXPECT_EQ(s.error().where.line, 2);
  EXPECT_EQ(s.error().where.column, 14) << s.error().format();  // the value
  EXPECT_NE(s.error().message.find("did you mean \"per_mistake\""), std::string::npos)
      << s.error().message;
  for (const char* bad :
       {R"("partial": "pixels")", R"("partial": "samples", "partial_round_to": 0)",
        R"("partial": "samples", "partial_rounding": "sideways")", R"("partial_round_to": 0.5)"}) {
    auto b = with_keys(bad);
    ASSERT_FALSE(b.ok()) << bad;
    EXPECT_EQ(b.error().where.line, 2) << bad << ": " << b.error().format();
    EXPECT_GT(b.error().where.column, 0) << bad;
  }
}

}  // namespace
}  // namespace fiatlux::spec
