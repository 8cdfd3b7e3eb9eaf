// Every class of bad spec, with the exact message and position it must get.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "spec/spec.h"

namespace fiatlux::spec {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

std::string default_text() {
  std::ifstream in(kSource + "/specs/cse167.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Replaces the first occurrence of `from` in the default spec.
std::string edited(const std::string& from, const std::string& to) {
  auto text = default_text();
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  auto r = parse_spec("specs/x.json", text);
  EXPECT_FALSE(r.ok());
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  return r.error().where.str() + ": error: " + r.error().message;
}

TEST(SpecLoader, DefaultSpecMatchesTheModel) {
  auto spec = load_spec(kSource + "/specs/cse167.json");
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_EQ(spec->name, "cse167");
  EXPECT_EQ(spec->lights.size(), 3u);
  EXPECT_EQ(spec->light(LightKind::Directional)->uniform.name, "dirLight");
  EXPECT_EQ(spec->light(LightKind::Directional)->uniform.member("direction")->name, "dir");
  EXPECT_EQ(spec->light(LightKind::Spot)->uniform.member("cutoff")->type, GlslType::Float);
  EXPECT_EQ(spec->attribute("normal")->location, 1);
  EXPECT_EQ(spec->transform("eye")->type, GlslType::Vec3);
  EXPECT_TRUE(spec->conventions.dir_light_dir_toward_scene);
  EXPECT_EQ(spec->conventions.cutoff_units, CutoffUnits::kRadians);
  EXPECT_FALSE(spec->conventions.ambient_attenuated);
  EXPECT_EQ(spec->accepted_variants.front(), "specular_gated_by_ndotl");
  EXPECT_EQ(spec->material.member("shininess")->where.line, 24);
}

TEST(SpecLoader, ConventionsAreReadIntoEnumsOnce) {
  auto deflt = parse_spec("specs/x.json", default_text());
  ASSERT_TRUE(deflt.ok()) << deflt.error().format();
  EXPECT_EQ(deflt->conventions.attenuation_law, model::AttenuationLaw::kInverseCD2);
  auto spec = parse_spec("specs/x.json", edited("\"attenuation\": \"inverse_c_d2\"",
                                                "\"attenuation\": \"inverse_c_d\""));
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_EQ(spec->conventions.attenuation_law, model::AttenuationLaw::kInverseCD);
  EXPECT_EQ(spec->conventions.attenuation, "inverse_c_d");  // the name, kept beside the law
  // An unknown law is an error at its value's file:line:col.
  const std::string bad =
      error_of(edited("\"attenuation\": \"inverse_c_d2\"", "\"attenuation\": \"inverse_d\""));
  EXPECT_EQ(bad.rfind("specs/x.json:69:20: error: \"attenuation\" is \"inverse_d\", not one of "
                      "\"inverse_c_d2\", \"inverse_c_d\", \"quadratic\"",
                      0),
            0u)
      << bad;
  // The names and the enums, both ways.
  for (const std::string& name : attenuation_law_names()) {
    auto law = parse_attenuation_law(name);
    ASSERT_TRUE(law.has_value()) << name;
    EXPECT_EQ(attenuation_law_name(*law), name);
  }
  EXPECT_FALSE(parse_attenuation_law("inverse_d").has_value());
  for (const char* name : {"radians", "degrees", "cosine"}) {
    auto units = parse_cutoff_units(name);
    ASSERT_TRUE(units.has_value()) << name;
    EXPECT_STREQ(cutoff_units_name(*units), name);
  }
  EXPECT_FALSE(parse_cutoff_units("furlongs").has_value());
}

TEST(SpecLoader, SyntaxErrorPointsAtTheBadCharacter) {
  EXPECT_EQ(error_of("{\n  \"name\": \"x\"\n  \"glsl\": {}\n}"),
            "specs/x.json:3:3: error: JSON syntax error while parsing object - unexpected string "
            "literal; expected '}'");
}

TEST(SpecLoader, UnknownKeySuggestsTheNearestKnownOne) {
  EXPECT_EQ(error_of(edited("\"conventions\": {", "\"convention\": {")),
            "specs/x.json:64:3: error: unknown key \"convention\"; did you mean \"conventions\"?");
}

TEST(SpecLoader, WrongTypePointsAtTheValue) {
  EXPECT_EQ(error_of(edited("\"spec_version\": 1", "\"spec_version\": \"1\"")),
            "specs/x.json:3:19: error: \"spec_version\" must be an integer, found a string");
}

TEST(SpecLoader, MissingFieldPointsAtItsObject) {
  EXPECT_EQ(
      error_of(edited("\"diffuse\":     { \"name\": \"diffuse\",     \"type\": \"vec3\" },", "")),
      "specs/x.json:40:18: error: missing required key \"diffuse\"");
}

TEST(SpecLoader, OnFlagsAreOptionalOtherMembersFollowTheConventions) {
  // A light without "on" is always on.
  auto no_on = parse_spec("specs/x.json", edited("\"on\":          { \"name\": \"on\",          "
                                                 "\"type\": \"bool\" },",
                                                 ""));
  ASSERT_TRUE(no_on.ok()) << no_on.error().format();
  EXPECT_EQ(no_on->light(LightKind::Point)->uniform.member("on"), nullptr);
  // The quadratic law takes constant, linear and quadratic instead of "attenuation".
  EXPECT_EQ(error_of(edited("\"attenuation\": \"inverse_c_d2\"", "\"attenuation\": \"quadratic\"")),
            "specs/x.json:46:9: error: unknown key \"attenuation\"");
  // and the hint names the convention that changed what the light needs.
  {
    auto r = parse_spec("specs/x.json", edited("\"attenuation\": \"inverse_c_d2\"",
                                               "\"attenuation\": \"quadratic\""));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().hint.find("\"attenuation\": \"quadratic\" law takes"), std::string::npos)
        << r.error().hint;
    auto smooth = parse_spec(
        "specs/x.json",
        edited("\"cutoff\": \"half_angle\"", "\"cutoff\": \"half_angle\", \"cone\": \"smooth\""));
    ASSERT_FALSE(smooth.ok());
    EXPECT_NE(smooth.error().message.find("outer_cutoff"), std::string::npos);
    EXPECT_NE(smooth.error().hint.find("\"cone\": \"smooth\" needs"), std::string::npos)
        << smooth.error().hint;
  }
  EXPECT_EQ(error_of(edited("\"cutoff_units\": \"radians\"", "\"cutoff_units\": \"furlongs\"")),
            "specs/x.json:67:21: error: \"cutoff_units\" is \"furlongs\", not one of \"radians\", "
            "\"degrees\", \"cosine\"");
  const std::string global = error_of(edited(
      "\"ambient_attenuated\": false", "\"ambient\": \"global\", \"ambient_attenuated\": false"));
  EXPECT_NE(global.find("error: unknown key \"ambient\""), std::string::npos) << global;
  {
    auto r = parse_spec("specs/x.json",
                        edited("\"ambient_attenuated\": false",
                               "\"ambient\": \"global\", \"ambient_attenuated\": false"));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().hint.find("\"global_ambient\" uniform holds it"), std::string::npos)
        << r.error().hint;
  }
}

// A light's own "conventions" overrides the spec-wide keys that concern it; the others keep
// the spec's.
TEST(SpecLoader, ALightsOwnConventionsOverrideTheSpecs) {
  const std::string spot_members =
      "\"attenuation\": { \"name\": \"attenuation\", \"type\": \"float\" }\n      }\n    }\n  },";
  auto spec = parse_spec("specs/x.json", [&] {
    std::string t = default_text();
    // The spot: no attenuation, its member gone, a smooth cone given as cosines.
    const auto at = t.find(spot_members);
    EXPECT_NE(at, std::string::npos);
    t.replace(at, spot_members.size(),
              "\"outer_cutoff\": { \"name\": \"outer\", \"type\": \"float\" }\n      },\n"
              "      \"conventions\": { \"attenuation\": \"none\", \"cone\": \"smooth\", "
              "\"cutoff_units\": \"cosine\" }\n    }\n  },");
    const std::string point =
        "\"attenuation\": { \"name\": \"attenuation\", \"type\": "
        "\"float\" }\n      }\n    },";
    const auto p = t.find(point);
    EXPECT_NE(p, std::string::npos);
    t.replace(p, point.size(),
              "\"constant\": { \"name\": \"kc\", \"type\": \"float\" }, \"linear\": { "
              "\"name\": \"kl\", \"type\": \"float\" }, \"quadratic\": { \"name\": \"kq\", "
              "\"type\": \"float\" }\n      },\n      \"conventions\": { \"attenuation\": "
              "\"quadratic\", \"ambient_attenuated\": true }\n    },");
    const std::string spot_att =
        ",\n        \"attenuation\": { \"name\": \"attenuation\", "
        "\"type\": \"float\" },\n        \"outer_cutoff\"";
    if (auto a = t.find(spot_att); a != std::string::npos)
      t.replace(a, spot_att.size(), ",\n        \"outer_cutoff\"");
    return t;
  }());
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  const auto& point = spec->conventions_for(LightKind::Point);
  const auto& spot = spec->conventions_for(LightKind::Spot);
  EXPECT_EQ(point.attenuation_law, model::AttenuationLaw::kQuadratic);
  EXPECT_TRUE(point.ambient_attenuated);
  EXPECT_EQ(spot.attenuation_law, model::AttenuationLaw::kNone);
  EXPECT_FALSE(spot.ambient_attenuated);  // the spec's
  EXPECT_TRUE(spot.smooth_cone);
  EXPECT_EQ(spot.cutoff_units, CutoffUnits::kCosine);
  // The spec-wide law stays the default; the spot's cone keys are the spec's.
  EXPECT_EQ(spec->conventions.attenuation_law, model::AttenuationLaw::kInverseCD2);
  EXPECT_EQ(&spec->conventions_for(LightKind::Directional), &spec->conventions);
  EXPECT_TRUE(spec->conventions.smooth_cone);
  EXPECT_EQ(spec->conventions.cutoff_units, CutoffUnits::kCosine);
  EXPECT_EQ(spec->light(LightKind::Spot)->own_conventions,
            (std::vector<std::string>{"attenuation", "cone", "cutoff_units"}));
  // Each light's members follow its own law: the spot has no attenuation member.
  EXPECT_EQ(spec->light(LightKind::Spot)->uniform.member("attenuation"), nullptr);
  EXPECT_EQ(spec->light(LightKind::Point)->uniform.member("constant")->name, "kc");
  const auto members = required_members(LightKind::Spot, spot);
  for (const auto& m : members) EXPECT_STRNE(m.semantic, "attenuation");
}

TEST(SpecLoader, ALightsOwnConventionsTakeOnlyItsKeys) {
  const std::string point_end =
      "\"attenuation\": { \"name\": \"attenuation\", \"type\": "
      "\"float\" }\n      }\n    },";
  auto with_point = [&](const std::string& conventions) {
    return edited(point_end,
                  "\"attenuation\": { \"name\": \"attenuation\", \"type\": \"float\" "
                  "}\n      },\n      \"conventions\": " +
                      conventions + "\n    },");
  };
  // A spec-wide key in a light's own: at the key, naming where it belongs.
  auto r = parse_spec("specs/x.json", with_point("{ \"specular\": \"blinn_phong\" }"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where.str() + ": " + r.error().message,
            "specs/x.json:48:24: \"specular\" is one convention for every light, not a point "
            "light's own");
  EXPECT_NE(r.error().hint.find("may set attenuation, ambient_attenuated"), std::string::npos)
      << r.error().hint;
  // A cone key on a point light, which has no cone.
  EXPECT_EQ(error_of(with_point("{ \"cone\": \"smooth\" }")),
            "specs/x.json:48:24: error: \"cone\" is one convention for every light, not a point "
            "light's own");
  // An unknown key and a bad value, at their positions.
  EXPECT_EQ(error_of(with_point("{ \"attenuaton\": \"none\" }")),
            "specs/x.json:48:24: error: unknown key \"attenuaton\"; did you mean \"attenuation\"?");
  EXPECT_EQ(error_of(with_point("{ \"attenuation\": \"inverse_d\" }"))
                .rfind("specs/x.json:48:39: error: \"attenuation\" is \"inverse_d\"", 0),
            0u);
  // The light's law decides its members: "none" has no attenuation member.
  const std::string none = error_of(with_point("{ \"attenuation\": \"none\" }"));
  EXPECT_EQ(none.rfind("specs/x.json:46:9: error: unknown key \"attenuation\"", 0), 0u) << none;
  // A directional light has no conventions of its own.
  EXPECT_EQ(
      error_of(edited("\"specular\":  { \"name\": \"specular\", \"type\": \"vec3\" }\n      }",
                      "\"specular\":  { \"name\": \"specular\", \"type\": \"vec3\" }\n      },\n"
                      "      \"conventions\": { \"attenuation\": \"none\" }")),
      "specs/x.json:37:22: error: a directional light has no conventions of its own");
}

// The loader's side of tests/spec/validate_schema.py's edits of a light's own conventions: it
// rejects what the schema rejects, at a position, and accepts what it accepts.
TEST(SpecLoader, LightConventionsAgreeWithTheSchema) {
  using nlohmann::json;
  const json base = json::parse(default_text());
  auto own = [](const char* kind, json conventions) {
    return [=](json& s) { s["lights"][kind]["conventions"] = conventions; };
  };
  const std::vector<std::pair<const char*, std::function<void(json&)>>> bad = {
      {"a spec-wide key", own("point", {{"specular", "blinn_phong"}})},
      {"a cone key on a point light", own("point", {{"cone", "smooth"}})},
      {"a directional light's own", own("directional", {{"attenuation", "none"}})},
      {"none keeping its attenuation member", own("point", {{"attenuation", "none"}})},
      {"quadratic without its coefficients", own("point", {{"attenuation", "quadratic"}})},
      {"a smooth cone without outer_cutoff", own("spot", {{"cone", "smooth"}})},
      {"a spec-wide none with attenuation members",
       [](json& s) { s["conventions"]["attenuation"] = "none"; }},
  };
  for (const auto& [what, edit] : bad) {
    json s = base;
    edit(s);
    auto r = parse_spec("specs/x.json", s.dump(2));
    EXPECT_FALSE(r.ok()) << "the loader accepts " << what;
    if (!r.ok()) {
      EXPECT_GT(r.error().where.line, 0) << what << ": " << r.error().format();
    }
  }
  json spot = base;
  spot["lights"]["spot"]["members"].erase("attenuation");
  spot["lights"]["spot"]["members"]["outer_cutoff"] = {{"name", "outer"}, {"type", "float"}};
  spot["lights"]["spot"]["conventions"] = {
      {"attenuation", "none"}, {"cone", "smooth"}, {"cutoff_units", "cosine"}};
  auto r = parse_spec("specs/x.json", spot.dump(2));
  EXPECT_TRUE(r.ok()) << r.error().format();
  json point = base;
  point["lights"]["point"]["members"].erase("attenuation");
  for (const char* k : {"constant", "linear", "quadratic"})
    point["lights"]["point"]["members"][k] = {{"name", k}, {"type", "float"}};
  point["lights"]["point"]["conventions"] = {{"attenuation", "quadratic"},
                                             {"ambient_attenuated", true}};
  r = parse_spec("specs/x.json", point.dump(2));
  EXPECT_TRUE(r.ok()) << r.error().format();
}

TEST(SpecLoader, BadTypeNameListsTheChoices) {
  EXPECT_EQ(
      error_of(edited("{ \"name\": \"eye\",        \"type\": \"vec3\" }",
                      "{ \"name\": \"eye\",        \"type\": \"vec33\" }")),
      "specs/x.json:16:51: error: \"type\" is \"vec33\", not one of \"bool\", \"int\", "
      "\"float\", \"vec2\", \"vec3\", \"vec4\", \"mat3\", \"mat4\", \"sampler2D\"; did you mean "
      "\"vec3\"?");
}

TEST(SpecLoader, MemberTypeMustFitTheModel) {
  EXPECT_EQ(error_of(edited("\"shininess\": { \"name\": \"shininess\", \"type\": \"float\" }",
                            "\"shininess\": { \"name\": \"shininess\", \"type\": \"vec3\" }")),
            "specs/x.json:24:51: error: the model needs \"shininess\" to be a float or an int, or one "
            "\"component\" of a vec3, not a vec3");
  // A light's colour may be a vec4 but not a texture: only the material's colours are maps.
  const std::string light_map =
      error_of(edited("\"diffuse\":   { \"name\": \"diffuse\",  \"type\": \"vec3\" }",
                      "\"diffuse\":   { \"name\": \"diffuse\",  \"type\": \"sampler2D\" }"));
  EXPECT_NE(light_map.find("to be a vec3 or a vec4, not a sampler2D"), std::string::npos)
      << light_map;
  // A float held in a vec3 says which component; a vec3 without one is refused with that hint.
  const std::string no_component =
      error_of(edited("\"attenuation\": { \"name\": \"attenuation\", \"type\": \"float\" }",
                      "\"attenuation\": { \"name\": \"attenuation\", \"type\": \"vec3\" }"));
  EXPECT_NE(no_component.find("component"), std::string::npos) << no_component;
}

// A uniform block's member is named Block.member where a plain uniform stands (a transform), not
// as a struct's member.
TEST(SpecLoader, BlockMembersArePlainUniformsOnly) {
  auto ok =
      parse_spec("specs/x.json", edited("{ \"name\": \"view\", ", "{ \"name\": \"Camera.view\", "));
  ASSERT_TRUE(ok.ok()) << ok.error().format();
  EXPECT_EQ(ok->transform("view")->name, "Camera.view");
  const std::string member =
      error_of(edited("\"diffuse\":   { \"name\": \"diffuse\",  \"type\": \"vec3\" }",
                      "\"diffuse\":   { \"name\": \"L.diffuse\",  \"type\": \"vec3\" }"));
  EXPECT_NE(member.find("is not a member name of the struct"), std::string::npos) << member;
  const std::string twice = error_of(edited("{ \"name\": \"view\", ", "{ \"name\": \"a.b.c\", "));
  EXPECT_NE(twice.find("is not a GLSL identifier"), std::string::npos) << twice;
}

TEST(SpecLoader, DeclaredTypesBeyondTheModels) {
  // vec4 colours and positions, an int shininess, a texture for the material's diffuse colour.
  std::string text = edited("\"shininess\": { \"name\": \"shininess\", \"type\": \"float\" }",
                            "\"shininess\": { \"name\": \"shininess\", \"type\": \"int\" }");
  auto spec = parse_spec("specs/x.json", text);
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_EQ(spec->material.member("shininess")->type, GlslType::Int);
}

TEST(SpecLoader, DuplicateKeyIsRejected) {
  EXPECT_EQ(error_of("{\n  \"name\": \"a\",\n  \"name\": \"b\"\n}"),
            "specs/x.json:3:3: error: duplicate key \"name\"");
}

TEST(SpecLoader, UnknownGlslVersion) {
  EXPECT_EQ(error_of(edited("[330, 400", "[335, 400")),
            "specs/x.json:6:26: error: not a GLSL version: 335");
}

TEST(SpecLoader, GlslEsVersionsAndTheirProfile) {
  // GLSL ES 1.00 and 3.00 are versions a WebGL course accepts; without "profiles" each version is
  // taken in the profile its #version line means without a word.
  const std::string text =
      edited(R"("versions": [330, 400, 410, 420, 430, 440, 450, 460], "profiles": ["core"])",
             R"("versions": [100, 300, 120, 330])");
  auto spec = parse_spec("specs/x.json", text);
  ASSERT_TRUE(spec) << spec.error().message;
  EXPECT_EQ(spec->glsl_versions, (std::vector<int>{100, 300, 120, 330}));
  EXPECT_EQ(spec->glsl_profiles, (std::vector<std::string>{"es", "compatibility", "core"}));
  EXPECT_EQ(error_of(edited("\"profiles\": [\"core\"]", "\"profiles\": [\"webgl\"]")),
            "specs/x.json:6:80: error: a profile is \"core\", \"compatibility\" or \"es\"");
}

TEST(SpecLoader, DefinesAreMacrosTheHostDefines) {
  auto spec =
      parse_spec("specs/x.json", edited("\"spec_version\": 1,",
                                        "\"spec_version\": 1, \"defines\": {\"NUM_POINT_LIGHTS\": "
                                        "4, \"SCALE\": 0.5, \"MODE\": \"PHONG\"},"));
  ASSERT_TRUE(spec) << spec.error().message;
  ASSERT_EQ(spec->defines.size(), 3u);
  EXPECT_EQ(spec->defines[0].name, "MODE");
  EXPECT_EQ(spec->defines[0].value, "PHONG");
  EXPECT_EQ(spec->defines[1].name, "NUM_POINT_LIGHTS");
  EXPECT_EQ(spec->defines[1].value, "4");
  EXPECT_EQ(spec->defines[2].value, "0.5");
  const std::string bad =
      error_of(edited("\"spec_version\": 1,", "\"spec_version\": 1, \"defines\": {\"GL_ES\": 1},"));
  EXPECT_NE(bad.find("error: not a macro name: \"GL_ES\""), std::string::npos) << bad;
  const std::string list =
      error_of(edited("\"spec_version\": 1,", "\"spec_version\": 1, \"defines\": {\"N\": [1]},"));
  EXPECT_NE(list.find("a define's value is a number or a one-line string"), std::string::npos)
      << list;
}

TEST(SpecLoader, OneFileHoldsBothStages) {
  auto spec =
      parse_spec("specs/x.json",
                 edited("\"files\": { \"vertex\": \"shader.vert\", \"fragment\": \"shader.frag\" }",
                        "\"files\": {\"both\": \"main.js\", \"extract\": \"js\"}"));
  ASSERT_TRUE(spec) << spec.error().message;
  EXPECT_EQ(spec->vertex_file, "main.js");
  EXPECT_EQ(spec->fragment_file, "main.js");
  EXPECT_EQ(spec->extract, "js");
  const std::string both =
      error_of(edited("\"files\": { \"vertex\": \"shader.vert\", \"fragment\": \"shader.frag\" }",
                      "\"files\": {\"both\": \"a.glsl\", \"vertex\": \"v.glsl\"}"));
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string alone =
      error_of(edited("\"files\": { \"vertex\": \"shader.vert\", \"fragment\": \"shader.frag\" }",
                      "\"files\": {\"extract\": \"html\"}"));
  EXPECT_NE(alone.find("reads the one file"), std::string::npos) << alone;
}

TEST(SpecLoader, NotAnIdentifier) {
  EXPECT_EQ(error_of(edited("\"name\": \"dirLight\"", "\"name\": \"dir Light\"")),
            "specs/x.json:29:15: error: \"dir Light\" is not a GLSL identifier");
}

TEST(SpecLoader, UnknownAcceptedVariant) {
  auto msg = error_of(edited("\"reflect_by_hand\"", "\"reflect_by_foot\""));
  EXPECT_EQ(msg.substr(0, msg.find(" \"")), "specs/x.json:75:52: error: unknown accepted variant");
}

TEST(SpecLoader, SameUniformNameTwice) {
  auto msg = error_of(edited("\"name\": \"pointLight\"", "\"name\": \"dirLight\""));
  EXPECT_NE(msg.find("uniform name \"dirLight\" is used twice"), std::string::npos) << msg;
}

// Two of the model's quantities bound to one GLSL name would load and then check the wrong
// uniform: an error at the second binding, naming the first.
TEST(SpecLoader, TwoQuantitiesBoundToOneNameAreRejected) {
  // (Colours may share one uniform: the material's shininess may not be its diffuse colour.)
  auto msg = error_of(edited(R"("shininess": { "name": "shininess", "type": "float" })",
                             R"("shininess": { "name": "diffuse", "type": "float" })"));
  EXPECT_NE(msg.find("the material binds \"diffuse\" and \"shininess\" to the same name "
                     "\"diffuse\""),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.rfind("specs/x.json:", 0), 0u) << "at its file:line:col: " << msg;
  msg = error_of(edited(R"("normal":   { "name": "normal",   "type": "vec3", "location": 1 })",
                        R"("normal":   { "name": "position", "type": "vec3", "location": 1 })"));
  EXPECT_NE(msg.find("\"attributes\" binds \"position\" and \"normal\""), std::string::npos) << msg;
  msg = error_of(edited(R"("on":          { "name": "on",          "type": "bool" },
        "position":    { "name": "pos",         "type": "vec3" },
        "ambient":     { "name": "ambient",     "type": "vec3" },)",
                        R"("on":          { "name": "on",          "type": "bool" },
        "position":    { "name": "pos",         "type": "vec3" },
        "ambient":     { "name": "pos",     "type": "vec3" },)"));
  EXPECT_NE(msg.find("the point light binds \"position\" and \"ambient\""), std::string::npos)
      << msg;
}

TEST(SpecLoader, UnreadableInputsNameTheFile) {
  auto missing = load_spec("/nonexistent/spec.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            "cannot read spec '/nonexistent/spec.json': No such file or directory");
  auto dir = load_spec(kSource + "/specs");
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().message.find("is a directory"), std::string::npos);
  auto empty = parse_spec("e.json", "");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().where.str(), "e.json:1:1");
  auto top = parse_spec("t.json", "[1, 2]");
  ASSERT_FALSE(top.ok());
  EXPECT_EQ(top.error().message, "a spec must be a JSON object");
}

TEST(SpecLoader, EveryBundledSpecLoads) {
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/specs")) {
    if (e.path().extension() != ".json") continue;
    auto spec = load_spec(e.path().string());
    EXPECT_TRUE(spec.ok()) << e.path() << ": " << (spec.ok() ? "" : spec.error().format());
  }
}

}  // namespace
}  // namespace fiatlux::spec
