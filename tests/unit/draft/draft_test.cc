// draft_spec: the mapping of a reflected solution onto the model (validator/draft/draft.h).
#include "draft/draft.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/source.h"
#include "draft/internal/source_hints.h"
#include "frontend/frontend.h"
#include "spec/spec.h"

namespace fiatlux::draft {
namespace {

using nlohmann::json;

std::string read(const std::string& rel) {
  std::ifstream in(std::string(FIATLUX_SOURCE_DIR) + "/" + rel);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

frontend::Reflection reflect(const std::string& vert, const std::string& frag) {
  DiagnosticSink sink;
  auto r = frontend::compile({"t.vert", vert}, {"t.frag", frag}, sink);
  EXPECT_TRUE(r.ok()) << (sink.items().empty() ? "" : sink.items()[0].message);
  return r.reflection;
}

DraftResult draft_files(const std::string& dir, const std::string& like) {
  const std::string frag = read(dir + "/shader.frag");
  DraftOptions o;
  o.like = like;
  o.fragment_source = frag;
  return draft_spec(reflect(read(dir + "/shader.vert"), frag), o);
}

// semantic path → uniform name, for every named thing in a spec.
std::map<std::string, std::string> names(const json& s) {
  std::map<std::string, std::string> out;
  for (const char* sec : {"attributes", "transforms"})
    for (auto& [k, v] : s.at(sec).items()) out[std::string(sec) + "." + k] = v.at("name");
  out["material"] = s.at("material").at("name");
  for (auto& [k, v] : s.at("material").at("members").items()) out["material." + k] = v.at("name");
  for (auto& [kind, l] : s.at("lights").items()) {
    out["lights." + kind] = l.at("name");
    for (auto& [k, v] : l.at("members").items()) out["lights." + kind + "." + k] = v.at("name");
    if (l.contains("array")) {
      out["lights." + kind + ".size"] = std::to_string(l.at("array").at("size").get<int>());
      if (l.at("array").contains("count"))
        out["lights." + kind + ".count"] = l.at("array").at("count").at("name");
    }
  }
  return out;
}

bool any_note(const std::vector<Note>& notes, const std::string& part) {
  for (const auto& n : notes)
    if (n.message.find(part) != std::string::npos) return true;
  return false;
}
std::string all(const std::vector<Note>& notes) {
  std::string s;
  for (const auto& n : notes) s += n.message + "\n";
  return s;
}

TEST(Draft, ReferenceLikeCse167IsTheBundledSpec) {
  auto d = draft_files("shaders/reference", "cse167");
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const json bundled = json::parse(read("specs/cse167.json"));
  const json drafted = json::parse(d.spec.dump());
  EXPECT_EQ(names(drafted), names(bundled));
  EXPECT_EQ(drafted.at("conventions"), bundled.at("conventions"));
  EXPECT_EQ(drafted.at("attributes"), bundled.at("attributes"));  // locations too
  EXPECT_EQ(drafted.at("glsl"), bundled.at("glsl"));
  auto loaded = spec::parse_spec("draft.json", d.spec.dump(2));
  ASSERT_TRUE(loaded) << loaded.error().format();
  EXPECT_TRUE(d.unmapped.empty()) << all(d.unmapped);
}

TEST(Draft, LearnOpenGLWithoutLikeReadsTheConventions) {
  auto d = draft_files("shaders/learnopengl", "");
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const json bundled = json::parse(read("specs/learnopengl.json"));
  const json drafted = json::parse(d.spec.dump());
  EXPECT_EQ(names(drafted), names(bundled));
  const auto& c = drafted.at("conventions");
  EXPECT_EQ(c.at("attenuation"), "quadratic");
  EXPECT_EQ(c.at("cone"), "smooth");
  EXPECT_EQ(c.at("cutoff_units"), "cosine");
  EXPECT_EQ(c.at("ambient_attenuated"), true);
  EXPECT_EQ(c.at("ambient_cut_by_cone"), true);
  EXPECT_EQ(c.at("directional_dir"), "toward_scene");
  EXPECT_EQ(c.at("specular"), "phong");
  // Every convention not read from a name is said to be a guess.
  for (const char* key :
       {"cutoff_units", "ambient_attenuated", "ambient_cut_by_cone", "directional_dir", "specular"})
    EXPECT_TRUE(any_note(d.guesses, std::string("conventions.") + key)) << key << "\n"
                                                                        << all(d.guesses);
  EXPECT_TRUE(spec::parse_spec("draft.json", d.spec.dump(2)));
}

// Lights whose members call for different laws get them per light: the point light's quadratic
// is the spec's, the spot light without attenuation members gets its own "none".
TEST(Draft, EachLightsLawFromItsMembers) {
  auto d = draft_files("tests/conventions/laws_per_light/correct", "");
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const json course = json::parse(read("tests/conventions/laws_per_light/spec.json"));
  const json drafted = json::parse(d.spec.dump());
  EXPECT_EQ(names(drafted), names(course));
  EXPECT_EQ(drafted.at("conventions").at("attenuation"), "quadratic");
  EXPECT_EQ(drafted.at("conventions").at("cone"), "smooth");
  EXPECT_EQ(drafted.at("lights").at("spot").at("conventions"), (json{{"attenuation", "none"}}));
  EXPECT_FALSE(drafted.at("lights").at("point").contains("conventions"));
  EXPECT_TRUE(any_note(d.guesses, "lights.spot.conventions.attenuation = none")) << all(d.guesses);
  auto loaded = spec::parse_spec("draft.json", d.spec.dump(2));
  ASSERT_TRUE(loaded) << loaded.error().format();
  EXPECT_EQ(loaded->conventions_for(spec::LightKind::Spot).attenuation_law,
            model::AttenuationLaw::kNone);
  EXPECT_EQ(loaded->conventions_for(spec::LightKind::Point).attenuation_law,
            model::AttenuationLaw::kQuadratic);
}

TEST(Draft, LikeLearnOpenGLTakesItsConventionsBlock) {
  auto d = draft_files("shaders/learnopengl", "learnopengl");
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const json bundled = json::parse(read("specs/learnopengl.json"));
  EXPECT_EQ(json::parse(d.spec.dump()).at("conventions"), bundled.at("conventions"));
  EXPECT_EQ(json::parse(d.spec.dump()).at("accepted_variants"), bundled.at("accepted_variants"));
}

TEST(Draft, LikeTheWrongCourseSaysWhatIsMissing) {
  // The slides' single attenuation member is not in LearnOpenGL's lights.
  auto d = draft_files("shaders/learnopengl", "cse167");
  EXPECT_FALSE(d.complete());
  EXPECT_TRUE(any_note(d.missing, "lights.point.attenuation")) << all(d.missing);
  EXPECT_TRUE(any_note(d.missing, "constant/linear/quadratic")) << all(d.missing);
}

const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 %POS%;
layout(location = 1) in vec3 %NORMAL%;
%VU%
out vec3 p; out vec3 nn;
void main() { p = %POS%; nn = %NORMAL%; gl_Position = %GLPOS%; }
)";

std::string subst(std::string s, const std::map<std::string, std::string>& m) {
  for (const auto& [k, v] : m) {
    for (size_t at; (at = s.find(k)) != std::string::npos;) s.replace(at, k.size(), v);
  }
  return s;
}

TEST(Draft, SynonymsMapAndLooseOnesAreGuesses) {
  const std::string vert =
      subst(kVert, {{"%POS%", "inPosition"},
                    {"%NORMAL%", "inNormal"},
                    {"%VU%", "uniform mat4 uModel; uniform mat4 uView; uniform mat4 P;"},
                    {"%GLPOS%", "P * uView * uModel * vec4(inPosition, 1.0)"}});
  const std::string frag = R"(#version 330 core
in vec3 p; in vec3 nn;
uniform vec3 cameraPos;
uniform struct { vec3 Ka; vec3 Kd; vec3 Ks; float Ns; } mtl;
uniform struct { bool enabled; vec3 position; vec3 la; vec3 ld; vec3 ls; float atten; } lamp;
out vec4 c;
void main() {
  vec3 r = mtl.Ka * lamp.la + mtl.Kd * lamp.ld + mtl.Ks * lamp.ls * mtl.Ns;
  if (lamp.enabled) r += lamp.position * lamp.atten + cameraPos;
  c = vec4(r + p + nn, 1.0);
}
)";
  DraftOptions o;
  o.fragment_source = frag;
  auto d = draft_spec(reflect(vert, frag), o);
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const auto n = names(json::parse(d.spec.dump()));
  EXPECT_EQ(n.at("attributes.position"), "inPosition");
  EXPECT_EQ(n.at("attributes.normal"), "inNormal");
  EXPECT_EQ(n.at("transforms.model"), "uModel");
  EXPECT_EQ(n.at("transforms.view"), "uView");
  EXPECT_EQ(n.at("transforms.projection"), "P");
  EXPECT_EQ(n.at("transforms.eye"), "cameraPos");
  EXPECT_EQ(n.at("material"), "mtl");
  EXPECT_EQ(n.at("material.shininess"), "Ns");
  EXPECT_EQ(n.at("lights.point"), "lamp");
  EXPECT_EQ(n.at("lights.point.on"), "enabled");
  EXPECT_EQ(n.at("lights.point.attenuation"), "atten");
  EXPECT_EQ(n.count("lights.spot"), 0u);
  // A single letter is a guess; uModel is not.
  EXPECT_TRUE(any_note(d.guesses, "transforms.projection is 'P'")) << all(d.guesses);
  EXPECT_FALSE(any_note(d.guesses, "uModel")) << all(d.guesses);
  EXPECT_TRUE(spec::parse_spec("draft.json", d.spec.dump(2)));
}

std::string frag_with(const std::string& decls, const std::string& body = "") {
  return "#version 330 core\nin vec3 p; in vec3 nn;\n" + decls +
         "\nout vec4 c;\nvoid main() { vec3 r = p + nn;\n" + body + "\nc = vec4(r, 1.0); }\n";
}
std::string plain_vert() {
  return subst(kVert, {{"%POS%", "position"},
                       {"%NORMAL%", "normal"},
                       {"%VU%", "uniform mat4 model; uniform mat4 view; uniform mat4 projection;"},
                       {"%GLPOS%", "projection * view * model * vec4(position, 1.0)"}});
}
const char* kMaterial =
    "uniform struct { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;";
const char* kDir =
    "uniform struct { vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; } dirLight;";

TEST(Draft, TypeMismatchesAreNotMappedAndSaySo) {
  const std::string vert =
      subst(kVert, {{"%POS%", "position"},
                    {"%NORMAL%", "normal"},
                    {"%VU%", "uniform mat4 model; uniform mat3 view; uniform mat4 projection;"},
                    {"%GLPOS%", "projection * mat4(view) * model * vec4(position, 1.0)"}});
  const std::string frag = frag_with(
      std::string("uniform vec3 eye;\n") +
      "uniform struct { vec3 ambient; vec3 diffuse; vec3 specular; vec2 shininess; } material;\n" +
      kDir);
  auto d = draft_spec(reflect(vert, frag), {});
  EXPECT_FALSE(d.complete());
  EXPECT_TRUE(any_note(d.missing, "transforms.view")) << all(d.missing);
  // The shininess uniform of the wrong type is left out: the draft falls back to a constant.
  EXPECT_TRUE(any_note(d.guesses, "material.shininess is the constant")) << all(d.guesses);
  EXPECT_TRUE(any_note(
      d.unmapped,
      "uniform view (mat3) — named like the view matrix, but the model needs a mat4, not a mat3"))
      << all(d.unmapped);
  EXPECT_TRUE(any_note(
      d.unmapped,
      "material.shininess (vec2) — named like the shininess member, but the model needs a float"))
      << all(d.unmapped);
}

TEST(Draft, ArraysOfLightsWithACount) {
  const std::string frag = frag_with(
      std::string("uniform vec3 eye;\n") + kMaterial +
      "\nstruct P { vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };\n"
      "uniform P lights[8];\nuniform int nrPointLights;\n"
      "struct S { vec3 pos; vec3 dir; float cosCutoff; float spotExponent; vec3 ambient; vec3 "
      "diffuse; "
      "vec3 specular; float attenuation; };\nuniform S spots[2];\nuniform int numSpots;\n");
  auto d = draft_spec(reflect(plain_vert(), frag), {});
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const auto n = names(json::parse(d.spec.dump()));
  EXPECT_EQ(n.at("lights.point"), "lights");
  EXPECT_EQ(n.at("lights.point.size"), "8");
  EXPECT_EQ(n.at("lights.point.count"), "nrPointLights");
  EXPECT_EQ(n.at("lights.spot"), "spots");
  EXPECT_EQ(n.at("lights.spot.size"), "2");
  EXPECT_EQ(n.at("lights.spot.count"), "numSpots");
  EXPECT_EQ(n.at("lights.spot.cutoff"), "cosCutoff");
  EXPECT_EQ(n.at("lights.spot.exponent"), "spotExponent");
  EXPECT_TRUE(spec::parse_spec("draft.json", d.spec.dump(2)));
}

TEST(Draft, AStructThatIsNoLightIsNotMapped) {
  const std::string frag =
      frag_with(std::string("uniform vec3 eye;\n") + kMaterial + "\n" + kDir +
                "\nuniform struct { vec3 color; float density; } fog;\nuniform float time;");
  auto d = draft_spec(reflect(plain_vert(), frag), {});
  ASSERT_TRUE(d.complete()) << all(d.missing);
  EXPECT_TRUE(any_note(
      d.unmapped,
      "uniform fog (struct) — a struct with no position, direction or cutoff member is no light"))
      << all(d.unmapped);
  EXPECT_TRUE(any_note(d.unmapped, "uniform time (float) — no semantic")) << all(d.unmapped);
  const auto s = json::parse(d.spec.dump());
  EXPECT_EQ(s.at("lights").size(), 1u);
  EXPECT_EQ(s.at("lights").at("directional").at("members").at("direction").at("name"), "dir");
}

TEST(Draft, AmbiguousNamesAreReportedAsGuesses) {
  const std::string frag =
      frag_with(std::string("uniform vec3 camPos;\nuniform vec3 eye;\n") + kMaterial + "\n" + kDir +
                "\nuniform struct { vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float "
                "attenuation; } lampA;"
                "\nuniform struct { vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float "
                "attenuation; } pointLight;");
  auto d = draft_spec(reflect(plain_vert(), frag), {});
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const auto n = names(json::parse(d.spec.dump()));
  EXPECT_EQ(n.at("transforms.eye"), "eye");  // the semantic's own name beats a synonym
  EXPECT_TRUE(any_note(d.guesses, "transforms.eye is 'eye', not 'camPos'")) << all(d.guesses);
  EXPECT_EQ(n.at("lights.point"), "pointLight");  // the name that says its kind
  EXPECT_TRUE(any_note(d.guesses, "two point lights: took 'pointLight', left out 'lampA'"))
      << all(d.guesses);
  EXPECT_TRUE(any_note(d.unmapped, "uniform camPos (vec3)")) << all(d.unmapped);
  EXPECT_TRUE(any_note(d.unmapped, "uniform lampA (struct) — a second point light"))
      << all(d.unmapped);
}

TEST(Draft, AnUnmappableSolutionSaysWhatIsMissing) {
  const std::string vert = subst(kVert, {{"%POS%", "vin"},
                                         {"%NORMAL%", "stuff"},
                                         {"%VU%", "uniform mat4 mvp;"},
                                         {"%GLPOS%", "mvp * vec4(vin, 1.0)"}});
  const std::string frag = frag_with("uniform vec3 tint;", "r *= tint;");
  auto d = draft_spec(reflect(vert, frag), {});
  EXPECT_FALSE(d.complete());
  for (const char* what : {"transforms.eye", "material:", "lights:"})
    EXPECT_TRUE(any_note(d.missing, what)) << what << "\n" << all(d.missing);
  // The MVP product reaches clip space: model, view and projection are not needed.
  for (const char* what : {"transforms.model", "transforms.view", "transforms.projection"})
    EXPECT_FALSE(any_note(d.missing, what)) << what << "\n" << all(d.missing);
  EXPECT_EQ(d.spec["transforms"]["mvp"]["name"], "mvp");
  // The two vec3 inputs at locations 0 and 1 are taken as position and normal, as guesses.
  EXPECT_TRUE(any_note(d.guesses, "attributes.position is 'vin'")) << all(d.guesses);
  EXPECT_TRUE(any_note(d.unmapped, "uniform tint (vec3)")) << all(d.unmapped);
  EXPECT_FALSE(spec::parse_spec("draft.json", d.spec.dump(2)));
}

// Plain uniforms: a flat material (ka, kd, ks, shininess) and a flat point light array with one
// colour per light and a count; the draft names each uniform and loads.
TEST(Draft, FlatUniformsAndFlatLightArrays) {
  const std::string frag = frag_with(
      "uniform vec3 eye;\nuniform vec3 ka; uniform vec3 kd; uniform vec3 ks; uniform float "
      "shininess;\nuniform vec3 lightPositions[3]; uniform vec3 lightColors[3]; uniform vec3 "
      "lightAmbient[3]; uniform float lightAttenuation[3]; uniform int numLights;",
      "for (int i = 0; i < numLights; ++i) r += ka * lightAmbient[i] + kd * lightColors[i] * "
      "dot(lightPositions[i], vec3(lightAttenuation[i])) + ks * shininess;");
  auto d = draft_spec(reflect(plain_vert(), frag), {});
  EXPECT_TRUE(d.complete()) << all(d.missing);
  const auto& m = d.spec["material"];
  EXPECT_FALSE(m.contains("name"));
  EXPECT_EQ(m["members"]["diffuse"]["name"], "kd");
  EXPECT_EQ(m["members"]["shininess"]["name"], "shininess");
  const auto& p = d.spec["lights"]["point"];
  EXPECT_FALSE(p.contains("name"));
  EXPECT_EQ(p["array"]["size"], 3);
  EXPECT_EQ(p["array"]["count"]["name"], "numLights");
  EXPECT_EQ(p["members"]["position"]["name"], "lightPositions");
  EXPECT_EQ(p["members"]["diffuse"]["name"], "lightColors");
  EXPECT_EQ(p["members"]["specular"]["name"], "lightColors");  // one colour per light
  EXPECT_TRUE(any_note(d.guesses, "the diffuse colour: the light has no specular colour"))
      << all(d.guesses);
  auto loaded = spec::parse_spec("draft.json", d.spec.dump(2));
  EXPECT_TRUE(loaded.ok()) << loaded.error().format();
  // Each guessed entry carries its guess, which the loader ignores.
  ASSERT_TRUE(p["members"]["specular"].contains("$guess"));
  EXPECT_NE(p["members"]["specular"]["$guess"].get<std::string>().find("no specular colour"),
            std::string::npos);
  EXPECT_TRUE(m.contains("$guess"));
  EXPECT_FALSE(p["members"]["position"].contains("$guess"));  // lightPositions: a sure name
}

TEST(Draft, EachGuessSaysHowSureItIs) {
  EXPECT_STREQ(
      guess_confidence({"conventions.x = 1, not 0: ... passes under this one (checked)", {}}),
      "checked");
  EXPECT_STREQ(guess_confidence({"transforms.projection is 'P' (a loose synonym)", {}}), "low");
  EXPECT_STREQ(guess_confidence({"material.shininess is 'Ns'", {}}), "medium");
  // The marks in the draft carry it too.
  const std::string frag = frag_with(std::string("uniform vec3 eye;\n") + kMaterial + kDir);
  auto d = draft_spec(reflect(plain_vert(), frag), {});
  bool marked = false;
  for (const auto& [k, v] : d.spec["conventions"].items())
    if (k == "$guess")
      marked = v.get<std::string>().find("] ") != std::string::npos ||
               v.get<std::string>().back() == ']';
  EXPECT_TRUE(marked) << d.spec["conventions"].dump();
}

TEST(Draft, GlobalAmbientWhenTheLightsHaveNone) {
  const std::string frag =
      frag_with(std::string("uniform vec3 eye;\nuniform vec3 ambientLight;\n") + kMaterial +
                "\nuniform struct { vec3 direction; vec3 diffuse; vec3 specular; } sun;");
  auto d = draft_spec(reflect(plain_vert(), frag), {});
  ASSERT_TRUE(d.complete()) << all(d.missing);
  const auto s = json::parse(d.spec.dump());
  EXPECT_EQ(s.at("conventions").at("ambient"), "global");
  EXPECT_EQ(s.at("global_ambient").at("name"), "ambientLight");
  EXPECT_TRUE(any_note(d.guesses, "conventions.ambient = global")) << all(d.guesses);
  EXPECT_TRUE(spec::parse_spec("draft.json", d.spec.dump(2)));
}

TEST(Draft, FormatSpecIsTheBundledStyleAndTheSameJson) {
  auto d = draft_files("shaders/reference", "cse167");
  const std::string text = format_spec(d.spec);
  EXPECT_EQ(json::parse(text), json::parse(d.spec.dump()));
  EXPECT_NE(
      text.find("\"position\": { \"name\": \"position\", \"type\": \"vec3\", \"location\": 0 }"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("\"versions\": [330, 400, 410, 420, 430, 440, 450, 460]"), std::string::npos)
      << text;
  EXPECT_TRUE(spec::parse_spec("draft.json", text));
}

TEST(Draft, NormalizeName) {
  EXPECT_EQ(normalize_name("uModel"), "model");
  EXPECT_EQ(normalize_name("u_model"), "model");
  EXPECT_EQ(normalize_name("modelMatrix"), "model");
  EXPECT_EQ(normalize_name("aPos"), "pos");
  EXPECT_EQ(normalize_name("inPosition"), "position");
  EXPECT_EQ(normalize_name("Ka"), "ka");
  EXPECT_EQ(normalize_name("ambient"), "ambient");
  EXPECT_EQ(normalize_name("intensity"), "intensity");
  EXPECT_EQ(normalize_name("material"), "material");
}

TEST(SourceHints, ReadsTheConventionsFromTheText) {
  HintNames n;
  n.ambient = {"ambient"};
  n.attenuation = {"constant", "linear", "quadratic"};
  n.cone = {"cutoff"};
  n.cutoff = {"cutoff"};
  n.directional = "sun";
  n.direction = "direction";
  n.other_lights = {"spot"};
  const std::string blinn = R"(
    vec3 f(vec3 l, vec3 v, vec3 n) {
      vec3 h = normalize(l + v);
      float s = pow(max(dot(n, h), 0.0), 8.0);
      vec3 L = sun.direction;            // toward the light
      float att = 1.0 / (spot.constant + spot.linear * d);
      vec3 amb = spot.ambient;
      if (dot(l, spot.dir) > cos(radians(spot.cutoff))) { amb *= 1.0; }
      return amb + s * att;
    })";
  auto h = read_source_hints(blinn, n);
  ASSERT_TRUE(h.blinn_phong.has_value());
  EXPECT_TRUE(*h.blinn_phong);
  ASSERT_TRUE(h.dir_toward_scene.has_value());
  EXPECT_FALSE(*h.dir_toward_scene);
  ASSERT_TRUE(h.cutoff_units.has_value());
  EXPECT_EQ(*h.cutoff_units, "degrees");
  ASSERT_TRUE(h.ambient_attenuated.has_value());
  EXPECT_FALSE(*h.ambient_attenuated);
  ASSERT_TRUE(h.ambient_cut_by_cone.has_value());
  EXPECT_TRUE(*h.ambient_cut_by_cone);  // inside the cone's if

  const std::string phong = R"(
    vec3 g(vec3 l, vec3 n) {
      vec3 r = reflect(-l, n);
      vec3 a = -sun.direction;
      float attenuation = 1.0 / (spot.constant + spot.quadratic * d * d);
      vec3 ambient = spot.ambient;
      ambient *= attenuation;
      return ambient;
    })";
  h = read_source_hints(phong, n);
  EXPECT_EQ(h.blinn_phong, std::optional<bool>(false));
  EXPECT_EQ(h.dir_toward_scene, std::optional<bool>(true));
  EXPECT_EQ(h.ambient_attenuated, std::optional<bool>(true));
  EXPECT_FALSE(h.cutoff_units.has_value());
}

}  // namespace
}  // namespace fiatlux::draft
