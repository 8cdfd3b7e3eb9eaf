// Interfaces other than one struct per light: flat uniforms, one uniform feeding several colours,
// a "scale" or "times" on a colour, constants, and "set" (specs/README.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>

#include "spec/scenes.h"
#include "spec/spec.h"

namespace fiatlux::spec {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

std::string read(const std::string& path) {
  std::ifstream in(kSource + "/" + path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A flat spec: the material and one point light as top-level uniforms; `material` and `light`
// replace their members when given.
std::string flat(const std::string& material = "", const std::string& light = "",
                 const std::string& extra = "") {
  return R"({
  "spec_version": 1,
  "name": "flat",
  "glsl": { "versions": [330] },
  "attributes": {
    "position": { "name": "aPos", "type": "vec3", "location": 0 },
    "normal": { "name": "aNormal", "type": "vec3", "location": 1 }
  },
  "transforms": {
    "model": { "name": "model", "type": "mat4" },
    "view": { "name": "view", "type": "mat4" },
    "projection": { "name": "projection", "type": "mat4" },
    "eye": { "name": "viewPos", "type": "vec3" }
  },
  "material": {
    "members": {)" +
         (material.empty() ? R"(
      "ambient": { "name": "ka", "type": "vec3" },
      "diffuse": { "name": "kd", "type": "vec3" },
      "specular": { "name": "ks", "type": "vec3" },
      "shininess": { "name": "shininess", "type": "float" })"
                           : material) +
         R"(
    }
  },
  "lights": {
    "point": {
      "members": {)" +
         (light.empty() ? R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "attenuation": { "name": "lightAtt", "type": "float" })"
                        : light) +
         R"(
      }
    }
  })" + extra +
         R"(
})";
}

std::string error_of(const std::string& text) {
  auto r = parse_spec("specs/x.json", text);
  EXPECT_FALSE(r.ok());
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  return r.error().where.str() + ": error: " + r.error().message + " (" + r.error().hint + ")";
}

TEST(SpecInterface, FlatUniformsLoadWithTheirOwnNames) {
  auto spec = parse_spec("specs/x.json", flat());
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_TRUE(spec->material.flat());
  EXPECT_EQ(spec->material.uniform_name(*spec->material.member("diffuse")), "kd");
  const auto& point = spec->light(LightKind::Point)->uniform;
  EXPECT_TRUE(point.flat());
  EXPECT_EQ(point.uniform_name(*point.member("position")), "lightPos");
  EXPECT_EQ(point.member("diffuse")->name, point.member("specular")->name);
  // A struct keeps its instance name.
  auto cse = parse_spec("specs/cse167.json", read("specs/cse167.json"));
  ASSERT_TRUE(cse.ok());
  const auto& dir = cse->light(LightKind::Directional)->uniform;
  EXPECT_EQ(dir.uniform_name(*dir.member("direction")), "dirLight.dir");
  EXPECT_EQ(dir.uniform_name(*dir.member("direction"), 2), "dirLight[2].dir");
}

TEST(SpecInterface, AFlatNameTakenTwiceIsAnErrorAtTheSecond) {
  auto msg = error_of(flat(R"(
      "ambient": { "name": "ka", "type": "vec3" },
      "diffuse": { "name": "kd", "type": "vec3" },
      "specular": { "name": "ks", "type": "vec3" },
      "shininess": { "name": "lightPos", "type": "float" })"));
  EXPECT_NE(msg.find("uniform name \"lightPos\" is used twice"), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind("specs/x.json:", 0), 0u) << msg;
  // The material's kd and a light's colour may not be one uniform.
  msg = error_of(flat(R"(
      "ambient": { "name": "ka", "type": "vec3" },
      "diffuse": { "name": "lightColor", "type": "vec3" },
      "specular": { "name": "ks", "type": "vec3" },
      "shininess": { "name": "shininess", "type": "float" })"));
  EXPECT_NE(msg.find("uniform name \"lightColor\" is used twice"), std::string::npos) << msg;
}

// The spec is checked whole: a colour's "times" factor is a float uniform of its own, never one
// of the struct's other uniforms (a vec3 read as the factor), and a scene uses only the lights the
// spec declares; each is an error at its file:line:col with what to do.
TEST(SpecInterface, ATimesFactorCannotBeAnotherUniform) {
  auto msg = error_of(flat("", R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3", "times": "lightPos" },
        "specular": { "name": "lightColor", "type": "vec3", "times": "lightPos" },
        "attenuation": { "name": "lightAtt", "type": "float" })"));
  EXPECT_NE(msg.find("the point light's \"diffuse\" is multiplied by \"lightPos\", the vec3 "
                     "uniform of \"position\""),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("specs/x.json:28:20: error:"), std::string::npos) << "at the colour: " << msg;
  EXPECT_NE(msg.find("a \"times\" uniform is a float of its own"), std::string::npos) << msg;
}

TEST(SpecInterface, ASceneNamingALightTheSpecLacksIsAnError) {
  auto msg = error_of(flat("", "", R"(,
  "scenes": { "part1": { "lights": { "spot": 1 } } })"));
  EXPECT_NE(msg.find("the scene uses a spot light, but the spec's \"lights\" declares none"),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.rfind("specs/x.json:", 0), 0u) << msg;
  EXPECT_NE(msg.find("(declare \"spot\" under \"lights\")"), std::string::npos) << msg;
}

TEST(SpecInterface, AFlatLightArrayMakesEachMemberAnArray) {
  auto text = flat();
  text.replace(text.find("\"point\": {"), 10, "\"point\": { \"array\": { \"size\": 2 },");
  auto spec = parse_spec("specs/x.json", text);
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  const auto& u = spec->light(LightKind::Point)->uniform;
  ASSERT_TRUE(u.flat());
  EXPECT_EQ(u.uniform_name(*u.member("position"), 1), "lightPos[1]");
  EXPECT_EQ(u.uniform_name(*u.member("position")), "lightPos");
}

TEST(SpecInterface, KindsShareAStructOnlyWithSelectors) {
  auto spec =
      load_spec(std::string(FIATLUX_SOURCE_DIR) + "/tests/conventions/light_type/spec.json");
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  EXPECT_TRUE(spec->one_kind_at_a_time());
  EXPECT_EQ(spec->light(LightKind::Spot)->uniform.selector->value, 2);
  std::ifstream in(std::string(FIATLUX_SOURCE_DIR) + "/tests/conventions/light_type/spec.json");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  auto without = text;  // the point's selector removed: it shares the struct without one
  const std::string sel = "\"selector\": { \"name\": \"type\", \"value\": 1 },";
  ASSERT_NE(without.find(sel), std::string::npos);
  without.erase(without.find(sel), sel.size());
  auto msg = error_of(without);
  EXPECT_NE(msg.find("shares the struct \"light\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"selector\""), std::string::npos) << msg;
  auto same = text;  // two kinds with one value
  const std::string one = "\"value\": 1 }";
  same.replace(same.find(one), one.size(), "\"value\": 0 }");
  msg = error_of(same);
  EXPECT_NE(msg.find("different values"), std::string::npos) << msg;
}

TEST(SpecInterface, FloatsShareAVec3OnlyByComponent) {
  const std::string members = R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "constant": { "name": "lightAtt", "type": "vec3", "component": 0 },
        "linear": { "name": "lightAtt", "type": "vec3", "component": 1 },
        "quadratic": { "name": "lightAtt", "type": "vec3", "component": %Q })";
  auto with = [&](const std::string& q) {
    std::string m = members;
    m.replace(m.find("%Q"), 2, q);
    return flat("", m, R"(,
  "conventions": { "attenuation": "quadratic" })");
  };
  auto ok = parse_spec("specs/x.json", with("2"));
  ASSERT_TRUE(ok.ok()) << ok.error().format();
  EXPECT_EQ(ok->light(LightKind::Point)->uniform.member("quadratic")->component, 2);
  const std::string twice = error_of(with("1"));
  EXPECT_NE(twice.find("binds \"linear\" and \"quadratic\" to the same name"), std::string::npos)
      << twice;
}

TEST(SpecInterface, OnlyColoursShareAUniform) {
  auto msg = error_of(flat("", R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "attenuation": { "name": "lightPos", "type": "float" })"));
  EXPECT_NE(msg.find("the point light binds \"position\" and \"attenuation\" to the same name"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("only the colours"), std::string::npos) << msg;
}

TEST(SpecInterface, ScaleAndTimesOnAColour) {
  auto spec = parse_spec("specs/x.json", flat("", R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightColor", "type": "vec3", "scale": 0.1, "times": "intensity" },
        "diffuse": { "name": "lightColor", "type": "vec3", "times": "intensity" },
        "specular": { "name": "lightColor", "type": "vec3", "times": "intensity" },
        "attenuation": { "name": "lightAtt", "type": "float" })"));
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  const auto& p = spec->light(LightKind::Point)->uniform;
  EXPECT_DOUBLE_EQ(p.member("ambient")->scale, 0.1);
  EXPECT_EQ(p.member("specular")->times, "intensity");
  // Colours sharing one uniform share its "times".
  auto msg = error_of(flat("", R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3", "times": "intensity" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "attenuation": { "name": "lightAtt", "type": "float" })"));
  EXPECT_NE(msg.find("share its \"times\" too"), std::string::npos) << msg;
  msg = error_of(flat("", R"(
        "position": { "name": "lightPos", "type": "vec3", "scale": 2 },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "attenuation": { "name": "lightAtt", "type": "float" })"));
  EXPECT_NE(msg.find("unknown key \"scale\""), std::string::npos) << msg;
  msg = error_of(flat("", R"(
        "position": { "name": "lightPos", "type": "vec3" },
        "ambient": { "name": "lightAmbient", "type": "vec3", "scale": 0 },
        "diffuse": { "name": "lightColor", "type": "vec3" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "attenuation": { "name": "lightAtt", "type": "float" })"));
  EXPECT_NE(msg.find("a scale must be above 0"), std::string::npos) << msg;
}

TEST(SpecInterface, ConstantsHaveNoUniform) {
  auto spec = parse_spec("specs/x.json", flat(R"(
      "ambient": { "name": "kd", "type": "vec3", "scale": 0.1 },
      "diffuse": { "name": "kd", "type": "vec3" },
      "specular": { "constant": 0.5 },
      "shininess": { "constant": 32, "fit": true })"));
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  const auto* s = spec->material.member("shininess");
  ASSERT_TRUE(s->is_constant());
  EXPECT_EQ(*s->constant, std::vector<double>{32.0});
  EXPECT_TRUE(s->fit);
  EXPECT_TRUE(s->name.empty());
  EXPECT_EQ(*spec->material.member("specular")->constant, (std::vector<double>{0.5, 0.5, 0.5}));
}

TEST(SpecInterface, BadConstantsAreErrorsAtTheirValue) {
  auto with_shininess = [](const std::string& s) {
    return flat(R"(
      "ambient": { "name": "ka", "type": "vec3" },
      "diffuse": { "name": "kd", "type": "vec3" },
      "specular": { "name": "ks", "type": "vec3" },
      "shininess": )" +
                s);
  };
  auto msg = error_of(with_shininess(R"({ "constant": [32, 1, 2] })"));
  EXPECT_NE(msg.find("\"shininess\" needs a constant number"), std::string::npos) << msg;
  EXPECT_NE(msg.find("specs/x.json:20:34:"), std::string::npos) << "at the value: " << msg;
  msg = error_of(with_shininess(R"({ "constant": 0 })"));
  EXPECT_NE(msg.find("a constant shininess must be above 0"), std::string::npos) << msg;
  msg = error_of(with_shininess(R"({ "constant": 32, "name": "shininess" })"));
  EXPECT_NE(msg.find("unknown key \"name\""), std::string::npos) << msg;
  msg = error_of(flat("", R"(
        "position": { "constant": 1 },
        "ambient": { "name": "lightAmbient", "type": "vec3" },
        "diffuse": { "name": "lightColor", "type": "vec3" },
        "specular": { "name": "lightColor", "type": "vec3" },
        "attenuation": { "name": "lightAtt", "type": "float" })"));
  EXPECT_NE(msg.find("\"position\" cannot be a constant"), std::string::npos) << msg;
  msg = error_of(flat(R"(
      "ambient": { "name": "ka", "type": "vec3" },
      "diffuse": { "name": "kd", "type": "vec3" },
      "specular": { "constant": [0.5, "x", 1] },
      "shininess": { "name": "shininess", "type": "float" })"));
  EXPECT_NE(msg.find("needs a constant colour"), std::string::npos) << msg;
}

TEST(SpecInterface, SetGivesUniformsOutsideTheModelAValue) {
  auto spec = parse_spec("specs/x.json", flat("", "", R"(,
  "set": { "phong": 1, "useTexture": false, "tint": [1, 0.5, 0.25] },
  "scenes": { "plain": { "lights": { "point": 1 }, "set": { "phong": 0 } } })"));
  ASSERT_TRUE(spec.ok()) << spec.error().format();
  ASSERT_EQ(spec->set.size(), 3u);
  EXPECT_EQ(spec->set[0].name, "phong");
  EXPECT_EQ(spec->set[2].name, "useTexture");
  EXPECT_TRUE(spec->set[2].boolean);
  auto plain = select_scene(*spec, "plain");
  ASSERT_TRUE(plain.ok());
  int phong = 0;
  for (const auto& f : plain->set) {
    if (f.name != "phong") continue;
    ++phong;
    EXPECT_EQ(f.value, std::vector<double>{0.0}) << "the scene's value overrides the spec's";
  }
  EXPECT_EQ(phong, 1);
  auto msg = error_of(flat("", "", R"(,
  "set": { "mode": "phong" })"));
  EXPECT_NE(msg.find("a fixed uniform's value is a number"), std::string::npos) << msg;
  msg = error_of(flat("", "", R"(,
  "set": { "kd": [1, 1, 1] })"));
  EXPECT_NE(msg.find("uniform name \"kd\" is used twice"), std::string::npos) << msg;
  msg = error_of(flat("", "", R"(,
  "scenes": { "plain": { "lights": { "point": 1 }, "set": { "lightPos": 0 } } })"));
  EXPECT_NE(msg.find("a uniform of the model"), std::string::npos) << msg;
  msg = error_of(flat("", "", R"(,
  "set": { "2x": 1 })"));
  EXPECT_NE(msg.find("is not a uniform name"), std::string::npos) << msg;
}

// The loader rejects what tests/spec/validate_schema.py has the schema reject (the same edits of
// the default spec), and accepts what it accepts.
TEST(SpecInterface, TheLoaderAgreesWithTheSchema) {
  using nlohmann::json;
  const json base = json::parse(read("specs/cse167.json"));
  const std::vector<std::pair<const char*, std::function<void(json&)>>> bad = {
      {"scale on a position",
       [](json& s) { s["lights"]["point"]["members"]["position"]["scale"] = 2; }},
      {"zero scale", [](json& s) { s["material"]["members"]["diffuse"]["scale"] = 0; }},
      {"times not an identifier",
       [](json& s) { s["material"]["members"]["diffuse"]["times"] = "2x"; }},
      {"constant position",
       [](json& s) {
         s["lights"]["point"]["members"]["position"] = {{"constant", 1}};
       }},
      {"constant with a name",
       [](json& s) {
         s["material"]["members"]["shininess"] = {{"constant", 32}, {"name", "s"}};
       }},
      {"zero constant shininess",
       [](json& s) {
         s["material"]["members"]["shininess"] = {{"constant", 0}};
       }},
      {"constant colour of two numbers",
       [](json& s) {
         s["material"]["members"]["specular"] = {{"constant", {1, 2}}};
       }},
      {"fit on a colour constant",
       [](json& s) {
         s["material"]["members"]["specular"] = {{"constant", 1}, {"fit", true}};
       }},
      {"set value a string",
       [](json& s) {
         s["set"] = {{"mode", "phong"}};
       }},
      {"set name not an identifier",
       [](json& s) {
         s["set"] = {{"2x", 1}};
       }},
      {"set value of five numbers",
       [](json& s) {
         s["set"] = {{"v", {1, 2, 3, 4, 5}}};
       }},
      {"no way to clip space", [](json& s) { s["transforms"].erase("projection"); }},
      {"world-space lighting without the model matrix",
       [](json& s) {
         s["transforms"]["mvp"] = s["transforms"]["model"];
         s["transforms"].erase("model");
       }},
      {"a mat3 model matrix", [](json& s) { s["transforms"]["model"]["type"] = "mat3"; }},
      {"a vec3 normal matrix",
       [](json& s) {
         s["transforms"]["normal_matrix"] = {{"name", "n"}, {"type", "vec3"}};
       }},
  };
  for (const auto& [what, edit] : bad) {
    json s = base;
    edit(s);
    auto r = parse_spec("specs/x.json", s.dump(2));
    EXPECT_FALSE(r.ok()) << "the loader accepts a spec with " << what;
    if (!r.ok()) {
      EXPECT_TRUE(r.error().where.line > 0) << what << ": " << r.error().format();
    }
  }
  json s = base;
  s["material"].erase("name");
  s["lights"]["directional"].erase("name");
  s["lights"]["directional"]["members"] = {
      {"direction", {{"name", "lightDir"}, {"type", "vec3"}}},
      {"ambient",
       {{"name", "lightColor"}, {"type", "vec3"}, {"scale", 0.1}, {"times", "intensity"}}},
      {"diffuse", {{"name", "lightColor"}, {"type", "vec3"}, {"times", "intensity"}}},
      {"specular", {{"constant", {0.5, 0.5, 0.5}}}}};
  s["material"]["members"]["shininess"] = {{"constant", 32}, {"fit", true}};
  s["lights"]["point"]["members"]["attenuation"] = {{"constant", 1}};
  s["set"] = {{"mode", 3}, {"useTexture", false}, {"tint", {1, 1, 1}}};
  s["scenes"]["part1"]["set"] = {{"mode", 1}};
  auto r = parse_spec("specs/x.json", s.dump(2));
  EXPECT_TRUE(r.ok()) << r.error().format();
  json mvp = base;
  mvp["transforms"] = {{"model", {{"name", "uModel"}, {"type", "mat4"}}},
                       {"mvp", {{"name", "uMVP"}, {"type", "mat4"}}},
                       {"normal_matrix", {{"name", "uNormal"}, {"type", "mat3"}}},
                       {"eye", {{"name", "eye"}, {"type", "vec3"}}}};
  r = parse_spec("specs/x.json", mvp.dump(2));
  EXPECT_TRUE(r.ok()) << r.error().format();
  json mv = base;
  mv["transforms"] = {{"modelview", {{"name", "mv"}, {"type", "mat4"}}},
                      {"projection", {{"name", "p"}, {"type", "mat4"}}},
                      {"view_normal_matrix", {{"name", "nm"}, {"type", "mat4"}}}};
  mv["conventions"]["light_space"] = "view";
  r = parse_spec("specs/x.json", mv.dump(2));
  EXPECT_TRUE(r.ok()) << r.error().format();
}

TEST(SpecInterface, TransformsThatCannotReachClipSpaceAreAnErrorWithAHint) {
  auto text = flat();
  const std::string proj = R"("projection": { "name": "projection", "type": "mat4" },)";
  text.replace(text.find(proj), proj.size(), "");
  auto msg = error_of(text);
  EXPECT_NE(msg.find("specs/x.json:9:17: error: the transforms do not take a vertex to clip space"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("\"mvp\""), std::string::npos) << "the hint names the products: " << msg;
  text = flat();
  const std::string mat4 = R"("type": "mat4" },)";
  text.replace(text.find(mat4), mat4.size(), R"("type": "mat3" },)");
  msg = error_of(text);
  EXPECT_NE(msg.find("the model needs \"model\" to be a mat4, not a mat3"), std::string::npos)
      << msg;
}

// Every spec of the corpus of interfaces loads.
TEST(SpecInterface, TheCorpusSpecsLoad) {
  for (const char* dir : {"flat", "shared_color", "constants", "constant_shininess",
                          "fixed_uniforms", "transforms", "transforms_view"}) {
    auto spec = load_spec(kSource + "/tests/conventions/" + dir + "/spec.json");
    EXPECT_TRUE(spec.ok()) << dir << ": " << (spec.ok() ? "" : spec.error().format());
  }
}

}  // namespace
}  // namespace fiatlux::spec
