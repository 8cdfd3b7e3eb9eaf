// A spec binding legacy GLSL's fixed-function built-ins (gl_LightSource[i], gl_FrontMaterial,
// gl_LightModel.ambient), and its "highp_terms": what the loader takes and what it refuses, with
// the message and position each refusal gets.
#include <gtest/gtest.h>

#include <fstream>

#include "spec/spec.h"

namespace fiatlux::spec {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

std::string fixed_text() {
  std::ifstream in(kSource + "/tests/conventions/legacy_fixed_function/spec.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The corpus spec with the first occurrence of `from` after `after` replaced.
std::string edited(const std::string& from, const std::string& to, const std::string& after = "") {
  auto text = fixed_text();
  const auto start = after.empty() ? 0 : text.find(after);
  EXPECT_NE(start, std::string::npos) << after;
  const auto at = text.find(from, start);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  auto r = parse_spec("specs/x.json", text);
  EXPECT_FALSE(r.ok());
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  return r.error().where.str() + ": error: " + r.error().message + " (" + r.error().hint + ")";
}

TEST(FixedFunctionSpec, LightsAndMaterialBindTheBuiltIns) {
  auto spec = parse_spec("specs/x.json", fixed_text());
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  const Light* point = spec->light(LightKind::Point);
  const Light* spot = spec->light(LightKind::Spot);
  ASSERT_TRUE(point && spot);
  EXPECT_EQ(point->uniform.name, "gl_LightSource[0]");
  EXPECT_EQ(point->uniform.uniform_name(*point->uniform.member("quadratic")),
            "gl_LightSource[0].quadraticAttenuation");
  EXPECT_EQ(spot->uniform.uniform_name(*spot->uniform.member("direction")),
            "gl_LightSource[1].spotDirection");
  EXPECT_EQ(spec->material.uniform_name(*spec->material.member("diffuse")),
            "gl_FrontMaterial.diffuse");
  EXPECT_EQ(spec->material.member("diffuse")->type, GlslType::Vec4);
}

TEST(FixedFunctionSpec, EachSemanticNamesItsBuiltInMemberInItsType) {
  const std::string wrong_member =
      error_of(edited("\"name\": \"spotDirection\"", "\"name\": \"direction\""));
  EXPECT_NE(wrong_member.find("\"direction\" of gl_LightSource[1] is not its member "
                              "\"direction\""),
            std::string::npos)
      << wrong_member;
  EXPECT_NE(wrong_member.find("\"spotDirection\" (vec3)"), std::string::npos) << wrong_member;
  const std::string wrong_type = error_of(
      edited("\"name\": \"diffuse\",\n        \"type\": \"vec4\"",
             "\"name\": \"diffuse\",\n        \"type\": \"vec3\"", "\"gl_FrontMaterial\""));
  EXPECT_NE(wrong_type.find("gl_FrontMaterial.diffuse is a vec4, not a vec3"), std::string::npos)
      << wrong_type;
  EXPECT_NE(wrong_type.find("specs/x.json:"), std::string::npos) << wrong_type;
  // spotCutoff is in degrees: a spec giving radians contradicts what GL feeds.
  const std::string units =
      error_of(edited("\"cutoff_units\": \"degrees\"", "\"cutoff_units\": \"radians\""));
  EXPECT_NE(units.find("gl_LightSource[1].spotCutoff is in degrees"), std::string::npos) << units;
  // The fixed function has no on flag.
  const std::string on = error_of(edited(
      "\"position\": {\n          \"name\": \"position\"",
      "\"on\": { \"name\": \"on\", \"type\": \"bool\" },\n        \"position\": {\n          "
      "\"name\": \"position\""));
  EXPECT_NE(on.find("gl_LightSource[0] has no member for \"on\""), std::string::npos) << on;
}

TEST(FixedFunctionSpec, LightSourceNamesAreOneLightEachOfTheirOwn) {
  const std::string shared = error_of(edited("gl_LightSource[1]", "gl_LightSource[0]"));
  EXPECT_NE(shared.find("are both gl_LightSource[0]"), std::string::npos) << shared;
  const std::string past = error_of(edited("gl_LightSource[1]", "gl_LightSource[8]"));
  EXPECT_NE(past.find("\"gl_LightSource[8]\" is not a GLSL identifier"), std::string::npos) << past;
  EXPECT_NE(past.find("gl_LightSource[0] to [7]"), std::string::npos) << past;
  const std::string array =
      error_of(edited("\"name\": \"gl_LightSource[1]\",",
                      "\"name\": \"gl_LightSource[1]\", \"array\": {\"size\": 2},"));
  EXPECT_NE(array.find("is one light, not an array"), std::string::npos) << array;
  // The material is gl_FrontMaterial, never a light source.
  const std::string material =
      error_of(edited("\"name\": \"gl_FrontMaterial\"", "\"name\": \"gl_LightSource[2]\""));
  EXPECT_NE(material.find("is not a GLSL identifier"), std::string::npos) << material;
}

TEST(HighpTerms, AreTermIdsTheCheckScores) {
  auto spec = parse_spec("specs/x.json", edited("\"accepted_variants\"",
                                                "\"highp_terms\": [\"specular\", "
                                                "\"spot\", \"specular\"],\n  "
                                                "\"accepted_variants\""));
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_EQ(spec->highp_terms, (std::vector<std::string>{"specular", "spot"}));
  const std::string bad = error_of(
      edited("\"accepted_variants\"", "\"highp_terms\": [\"shine\"],\n  \"accepted_variants\""));
  EXPECT_NE(bad.find("\"shine\" is not a term fiatlux checks"), std::string::npos) << bad;
  EXPECT_NE(bad.find("specular"), std::string::npos) << bad;
}

}  // namespace
}  // namespace fiatlux::spec
