// The input limits of common/limits.h: the documented values (docs/LIMITS.md), the shader size
// limit at its edge, and the JSON nesting scan. Limits enforced by other seams (spec size and
// depth, array expansion, host files, --grid) are tested through them in tests/regressions/.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/limits.h"
#include "common/source.h"

namespace fiatlux {
namespace {

std::string temp_file(const std::string& name, const std::string& bytes) {
  std::string path = std::string(FIATLUX_BINARY_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(Limits, HoldTheDocumentedValues) {
  EXPECT_EQ(limits::kMaxShaderBytes, 1048576u);
  EXPECT_EQ(limits::kMaxSpecBytes, 4194304u);
  EXPECT_EQ(limits::kMaxJsonDepth, 64);
  EXPECT_EQ(limits::kMaxExpandedArrayElements, 64);
  EXPECT_EQ(limits::kMaxHostBytes, 4194304u);
  EXPECT_EQ(limits::kMinGrid, 4);
  EXPECT_EQ(limits::kMaxGrid, 256);
  EXPECT_EQ(SourceLimits{}.max_bytes, limits::kMaxShaderBytes);
}

TEST(Limits, ShaderSizeIsInclusive) {
  const std::string at(limits::kMaxShaderBytes, 'a');
  EXPECT_TRUE(load_text_file(temp_file("limit_at.frag", at), "shader").ok());
  auto over = load_text_file(temp_file("limit_over.frag", at + "a"), "shader");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.error().kind, ErrorKind::Input);
  EXPECT_EQ(over.error().message, "shader is 1048577 bytes, over the limit of 1048576 bytes");
  EXPECT_NE(over.error().where.file.find("limit_over.frag"), std::string::npos);
}

TEST(Limits, JsonDepthCountsArraysAndObjects) {
  using limits::json_depth_exceeded;
  EXPECT_FALSE(json_depth_exceeded("", 1));
  const std::string four_deep = "{\"a\": [1, {\"b\": []}]}";
  EXPECT_FALSE(json_depth_exceeded(four_deep, 4));
  EXPECT_EQ(json_depth_exceeded(four_deep, 3), 16u);  // the innermost '['
  EXPECT_EQ(json_depth_exceeded(four_deep, 2), 10u);
  EXPECT_FALSE(json_depth_exceeded("[[]] [[]] [[]]", 2));  // closing brackets end a level
  EXPECT_EQ(json_depth_exceeded("[[[", 2), 2u);
}

TEST(Limits, JsonDepthSkipsStrings) {
  using limits::json_depth_exceeded;
  EXPECT_FALSE(json_depth_exceeded("[\"[[[[{{{{\"]", 1));
  EXPECT_FALSE(json_depth_exceeded("[\"\\\"[[[[\"]", 1));  // an escaped quote does not end it
  EXPECT_EQ(json_depth_exceeded("[\"\\\\\"[", 1), 5u);     // an escaped backslash does
  EXPECT_FALSE(json_depth_exceeded("]]]]}}}}[", 1));       // stray closers do not go below 0
}

TEST(Limits, JsonDepthOfAHostileInputIsFoundWithoutRecursion) {
  const std::string deep(100000, '[');
  EXPECT_EQ(limits::json_depth_exceeded(deep, limits::kMaxJsonDepth),
            static_cast<size_t>(limits::kMaxJsonDepth));
  std::string nested_objects;
  for (int i = 0; i < 100000; ++i) nested_objects += "{\"a\":";
  EXPECT_EQ(limits::json_depth_exceeded(nested_objects, limits::kMaxJsonDepth), 64u * 5u);
}

}  // namespace
}  // namespace fiatlux
