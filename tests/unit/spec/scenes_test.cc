#include <gtest/gtest.h>

#include <fstream>

#include "spec/scenes.h"

namespace fiatlux::spec {
namespace {

std::string default_text() {
  std::ifstream in(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string with_scenes(const std::string& scenes) {
  auto text = default_text();
  auto at = text.find("\"scenes\": {");
  auto end = text.rfind("}\n}");
  return text.substr(0, at) + "\"scenes\": " + scenes + "\n}\n" +
         (end == std::string::npos ? "" : "");
}

TEST(Scenes, TheDefaultSpecHasTheSlidesThreeStages) {
  auto spec = load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  ASSERT_EQ(spec->scenes.size(), 3u);
  auto part1 = select_scene(*spec, "part1");
  ASSERT_TRUE(part1.ok());
  EXPECT_EQ(part1->scene, "part1");
  ASSERT_EQ(part1->lights.size(), 1u);
  EXPECT_EQ(part1->lights[0].kind, LightKind::Directional);
  EXPECT_EQ(part1->out_of_scene, (std::vector<std::string>{"pointLight", "spotLight"}));
  auto part3 = select_scene(*spec, "part3");
  ASSERT_TRUE(part3.ok());
  EXPECT_EQ(part3->lights.size(), 3u);
}

TEST(Scenes, UnknownSceneSuggestsTheNearest) {
  auto spec = load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  auto r = select_scene(*spec, "part4");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Usage);
  EXPECT_NE(r.error().message.find("no scene 'part4'"), std::string::npos);
  EXPECT_EQ(r.error().hint, "its scenes: part1, part2, part3");
}

std::string error_of(const std::string& text) {
  auto r = parse_spec("s.json", text);
  EXPECT_FALSE(r.ok());
  return r.ok() ? "" : r.error().message;
}

TEST(Scenes, BadScenesAreRejectedWithTheReason) {
  EXPECT_EQ(error_of(with_scenes(R"({"a": {"lights": {}}})")), "a scene needs at least one light");
  EXPECT_EQ(error_of(with_scenes(R"({"a": {"lights": {"point": 2}}})")),
            "\"point\" is 2, outside 1 to 1");
  EXPECT_EQ(error_of(with_scenes(R"({"a": {"lights": {"spot": 1}, "terms": ["shine"]}})")),
            "unknown term \"shine\"");
  EXPECT_EQ(error_of(with_scenes(R"({"a": {"light": {"spot": 1}}})")),
            "unknown key \"light\"; did you mean \"lights\"?");
}

}  // namespace
}  // namespace fiatlux::spec
