// One test per input limit enforced outside common (validator/common/limits.h, docs/LIMITS.md):
// each input just over its limit gets a clear Error naming the file, never a crash or a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/limits.h"
#include "hostlint/hostlint.h"
#include "lint/lint.h"
#include "spec/spec.h"

namespace fiatlux {
namespace {

std::string temp_file(const std::string& name, const std::string& bytes) {
  const auto dir = std::filesystem::temp_directory_path() / "fiatlux-limits";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(Limits, SpecSize) {
  const std::string path = temp_file("big.json", std::string(limits::kMaxSpecBytes + 1, ' '));
  auto s = spec::load_spec(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Input);
  EXPECT_NE(s.error().message.find("over the limit of 4194304 bytes"), std::string::npos);
  EXPECT_EQ(s.error().where.file, path);
}

TEST(Limits, SpecNestingIsRefusedBeforeParsing) {
  // 100000 levels: nlohmann's tree and the position index would recurse that deep.
  const std::string deep = "{\"name\": " + std::string(100000, '[');
  auto s = spec::parse_spec("deep.json", deep);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Input);
  EXPECT_EQ(s.error().message, "JSON nested more than 64 levels deep (arrays and objects)");
  EXPECT_EQ(s.error().where.str(), "deep.json:1:73");  // the '[' that opens level 65

  auto multi_line = spec::parse_spec("deep.json", "{\n  \"a\":\n" + std::string(100, '{'));
  ASSERT_FALSE(multi_line.ok());
  EXPECT_EQ(multi_line.error().where.str(), "deep.json:3:64");
}

TEST(Limits, SpecNestingAtTheLimitReachesTheReader) {
  const std::string at = std::string(64, '[') + std::string(64, ']');
  auto s = spec::parse_spec("at.json", at);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message.find("nested"), std::string::npos) << s.error().message;
}

TEST(Limits, ArraysOfStructsExpandAtMost64Elements) {
  const SourceFile vs{"big.vert",
                      "#version 330 core\nlayout(location = 0) in vec3 position;\n"
                      "void main() { gl_Position = vec4(position, 1.0); }\n"};
  const SourceFile fs{"big.frag",
                      "#version 330 core\nstruct L { vec3 pos; vec3 color; };\n"
                      "uniform L lights[100000];\nout vec4 c;\n"
                      "void main() { c = vec4(lights[99999].pos, 1.0); }\n"};
  const spec::Spec spec = *spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  auto r = lint::run_lint(spec, vs, fs);
  int expanded = 0;
  for (const auto& u : r.compiled.reflection.uniforms)
    if (u.name.rfind("lights[", 0) == 0) ++expanded;
  EXPECT_EQ(expanded, 2 * limits::kMaxExpandedArrayElements);  // two members per element
  EXPECT_EQ(r.compiled.reflection.uniform("lights[64].pos"), nullptr);
  EXPECT_NE(r.compiled.reflection.uniform("lights[63].color"), nullptr);
}

TEST(Limits, HostFileSize) {
  const std::string at(limits::kMaxHostBytes, ' ');
  EXPECT_TRUE(hostlint::load_host_sources({temp_file("at.cpp", at)}).ok());
  const std::string path = temp_file("big.cpp", at + " ");
  auto s = hostlint::load_host_sources({path});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Input);
  EXPECT_NE(s.error().message.find("over the limit of 4194304 bytes"), std::string::npos);
  EXPECT_EQ(s.error().where.file, path);
}

}  // namespace
}  // namespace fiatlux
