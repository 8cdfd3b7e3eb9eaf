// Loading the host sources (--host PATH...) and the spec's "host" object.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "hostlint/hostlint.h"

namespace fiatlux::hostlint {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

std::string default_spec_text() {
  std::ifstream in(kSource + "/specs/cse167.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The default spec with a "host" object added after "spec_version"; *line is the line it is on.
std::string with_host(const std::string& host, int* line) {
  std::string text = default_spec_text();
  const std::string anchor = "\"spec_version\": 1,\n";
  const size_t at = text.find(anchor);
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return text;
  text.insert(at + anchor.size(), "  \"host\": " + host + ",\n");
  *line =
      2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  return text;
}

TEST(HostSources, FoldersAreWalkedSortedAndFilesTakenOnce) {
  const std::string dir = kSource + "/tests/hostlint/complete";
  auto files = load_host_sources({dir, dir + "/Shader.h"});
  ASSERT_TRUE(files.ok()) << files.error().format();
  ASSERT_EQ(files->size(), 2u);
  EXPECT_EQ((*files)[0].path, dir + "/Scene.cpp");
  EXPECT_EQ((*files)[1].path, dir + "/Shader.h");
}

TEST(HostSources, UnreadablePathsAreInputErrorsNamingThem) {
  auto missing = load_host_sources({kSource + "/tests/hostlint/nope.cpp"});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::Input);
  EXPECT_NE(missing.error().format().find("host source '" + kSource + "/tests/hostlint/nope.cpp'"),
            std::string::npos)
      << missing.error().format();
  auto empty_folder = load_host_sources({kSource + "/tests/hostlint/shaders"});
  ASSERT_FALSE(empty_folder.ok());
  EXPECT_EQ(empty_folder.error().message,
            "host folder '" + kSource +
                "/tests/hostlint/shaders' holds no host sources (C++ .cpp .cc .cxx .h .hpp, Rust "
                ".rs, JavaScript/TypeScript .js .mjs .cjs .jsx .ts .tsx .mts, Python .py)");
}

TEST(HostSources, FoldersHoldOtherHostLanguagesToo) {
  for (const auto& [folder, count] :
       std::vector<std::pair<std::string, size_t>>{{"python", 2}, {"rust", 1}, {"webgl", 2}}) {
    auto files = load_host_sources({kSource + "/tests/hostlint/projects/" + folder});
    ASSERT_TRUE(files.ok()) << folder;
    EXPECT_EQ(files->size(), count) << folder;
  }
}

TEST(HostSources, AnEmptyFileIsFine) {
  const auto tmp = std::filesystem::temp_directory_path() / "fiatlux_hostlint_empty.h";
  { std::ofstream(tmp.string()); }
  auto files = load_host_sources({tmp.string()});
  std::filesystem::remove(tmp);
  ASSERT_TRUE(files.ok()) << files.error().format();
  EXPECT_EQ(files->front().text, "");
}

TEST(SpecHost, DefaultSettersWhenAbsent) {
  auto spec = spec::load_spec(kSource + "/specs/cse167.json");
  ASSERT_TRUE(spec.ok());
  const auto& w = spec->host.uniform_setters;
  EXPECT_NE(std::find(w.begin(), w.end(), "setVec3"), w.end());
  EXPECT_NE(std::find(w.begin(), w.end(), "setMat4"), w.end());
}

TEST(SpecHost, SettersFromTheSpec) {
  int line = 0;
  auto spec = spec::parse_spec("x.json", with_host("{ \"uniform_setters\": [\"upload\"] }", &line));
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_EQ(spec->host.uniform_setters, std::vector<std::string>{"upload"});
}

TEST(SpecHost, BadSettersPointAtTheValue) {
  int line = 0;
  auto bad = spec::parse_spec(
      "x.json", with_host("{ \"uniform_setters\": [\"setVec3\", \"Shader::set\"] }", &line));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where.str() + ": " + bad.error().message,
            "x.json:" + std::to_string(line) + ":44: a uniform setter is a C++ function name");
  auto unknown = spec::parse_spec("x.json", with_host("{ \"setters\": [] }", &line));
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().where.str() + ": " + unknown.error().message,
            "x.json:" + std::to_string(line) + ":13: unknown key \"setters\"");
  auto not_list =
      spec::parse_spec("x.json", with_host("{ \"uniform_setters\": \"setVec3\" }", &line));
  ASSERT_FALSE(not_list.ok());
  EXPECT_EQ(not_list.error().message, "\"uniform_setters\" must be an array of names");
}

}  // namespace
}  // namespace fiatlux::hostlint
