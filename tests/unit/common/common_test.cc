#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/rule_ids.h"
#include "common/source.h"
#include "common/strings.h"

namespace fiatlux {
namespace {

std::string temp_file(const std::string& name, const std::string& bytes) {
  std::string path = std::string(FIATLUX_BINARY_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(Source, RejectsBadFilesWithTheirNameAndPosition) {
  auto nul = load_text_file(temp_file("nul.frag", std::string("void\nma\0in", 11)), "shader");
  ASSERT_FALSE(nul.ok());
  EXPECT_EQ(nul.error().message, "shader contains a NUL byte: it is not a text file");
  EXPECT_EQ(nul.error().where.line, 2);
  EXPECT_EQ(nul.error().where.column, 3);

  auto latin1 = load_text_file(temp_file("latin1.frag", "// caf\xe9\n"), "shader");
  ASSERT_FALSE(latin1.ok());
  EXPECT_EQ(latin1.error().message, "shader is not valid UTF-8");
  EXPECT_EQ(latin1.error().where.column, 7);

  auto empty = load_text_file(temp_file("empty.frag", ""), "fragment shader");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("is empty"), std::string::npos);

  auto big = load_text_file(temp_file("big.frag", std::string(2u << 20, 'a')), "shader");
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("over the limit of 1048576 bytes"), std::string::npos);

  auto dir = load_text_file(FIATLUX_BINARY_DIR, "shader");
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().message.find("is a directory"), std::string::npos);

  auto ok = load_text_file(temp_file("ok.frag", "// caf\xc3\xa9\n"), "shader");
  EXPECT_TRUE(ok.ok());
}

TEST(Strings, Utf8Validation) {
  EXPECT_EQ(first_invalid_utf8("plain"), std::string::npos);
  EXPECT_EQ(first_invalid_utf8("\xc0\xaf"), 0u);        // overlong '/'
  EXPECT_EQ(first_invalid_utf8("ab\xed\xa0\x80"), 2u);  // a surrogate
  EXPECT_EQ(first_invalid_utf8("\xf0\x9f\x92\xa1"), std::string::npos);
}

TEST(Strings, EditDistanceAndSuggestions) {
  EXPECT_EQ(edit_distance_icase("cutOff", "cutoff"), 0);
  EXPECT_EQ(edit_distance_icase("kitten", "sitting"), 3);
  auto near = closest_names("conventon", {"conventions", "tolerance", "lights"});
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0], "conventions");
}

TEST(Strings, DoublesRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0, 123456789.0}) {
    EXPECT_EQ(std::strtod(format_double(v).c_str(), nullptr), v) << format_double(v);
  }
  EXPECT_EQ(format_double(0.5), "0.5");
  EXPECT_EQ(format_double(NAN), "nan");
}

TEST(Location, OffsetsToLineAndColumn) {
  auto loc = location_of_offset("f", "ab\ncd\nef", 4);
  EXPECT_EQ(loc.str(), "f:2:2");
}

// A finding takes its id and severity from its rule's constant; `at` changes the severity only.
TEST(Diagnostics, AFindingCarriesItsRulesIdAndSeverity) {
  DiagnosticSink sink;
  sink.report(rules::kUniformUnused, {"s.frag", 3, 1}, "unused", "use it", "eye");
  sink.report(rules::kUniformMissing.at(Severity::Warning), {"s.frag", 1, 1}, "missing");
  ASSERT_EQ(sink.items().size(), 2u);
  EXPECT_EQ(sink.items()[0].rule, "uniform-unused");
  EXPECT_EQ(sink.items()[0].severity, Severity::Warning);
  EXPECT_EQ(sink.items()[0].hint, "use it");
  EXPECT_EQ(sink.items()[0].subject, "eye");
  EXPECT_EQ(sink.items()[1].rule, "uniform-missing");
  EXPECT_EQ(sink.items()[1].severity, Severity::Warning);
  EXPECT_EQ(rules::kUniformMissing.severity, Severity::Error);
  EXPECT_TRUE(sink.has_rule(rules::kUniformMissing.id));
}

}  // namespace
}  // namespace fiatlux
