// The light-model spec: which uniforms and attributes a shader pair must declare, by semantic,
// and the conventions, tolerances and accepted variants its check uses. Loaded from JSON
// (specs/*.json, schema in specs/schema/); every element keeps its position in the JSON file so
// that later stages can point at the spec.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/expected.h"
#include "common/location.h"
#include "common/source.h"
#include "model/kinds.h"

namespace fiatlux::spec {

// Sampler2D: a material colour read from a texture (harness/uniforms.cc feeds it a 1×1 texture of
// the probe's value).
enum class GlslType { Bool, Int, Float, Vec2, Vec3, Vec4, Mat3, Mat4, Sampler2D };
const char* glsl_type_name(GlslType t);
std::optional<GlslType> parse_glsl_type(const std::string& s);

// One named, typed uniform (or struct member, or attribute) standing for a semantic of the model.
struct Field {
  std::string semantic;  // what it means to the model: "ambient", "position", "cutoff", ...
  std::string name;      // what the shader calls it: "ambient", "pos", "cutOff", ...
  GlslType type = GlslType::Float;
  std::optional<int> location;  // attributes only: a fixed layout location, if the spec demands one
  // "required": true: the shaders must declare it (lint error uniform-missing, and a check stops
  // before rendering). By default a uniform the shaders do not declare is only a warning: the host
  // setting a name the program lacks is harmless (glGetUniformLocation returns -1), and a correct
  // shader may not need it (a view-space shader never reads the eye position).
  bool required = false;
  Location where;  // the field's object in the spec file
  // "constant": the shaders hard-code the quantity (shininess 32): no uniform (`name` is empty),
  // the value in `constant` (one number, or three for a colour); the reference uses it and the
  // probes do not sweep it. "fit": true (shininess only) has a failing specular term measure it.
  std::optional<std::vector<double>> constant;
  bool fit = false;
  // "scale": a number the shaders multiply the uniform by (0.1 * lightColor as the ambient).
  double scale = 1.0;
  // "times": a float uniform the shaders multiply this one by (lightIntensity * lightColor); the
  // host gives it kIntensity and the colour divided by it.
  std::string times;
  // "component": 0, 1 or 2: the quantity is that component of a vec3 uniform (a light's
  // `vec3 attenuation` holding k_c, k_l, k_q); the members sharing the uniform differ in it.
  int component = -1;
  // Attributes outside the model only ("value": [1, 1, 1]): the constant every vertex gets.
  std::vector<double> value;
  bool is_constant() const { return constant.has_value(); }
};

// The types a course may declare for a quantity the model holds as `model`: a colour as a vec3,
// a vec4 (alpha 1) or, in the material, a sampler2D; a position or direction as a vec3 or a vec4
// (w = 1 or 0); shininess and the spot exponent as a float or an int (the probes then use whole
// numbers); an `on` flag as a bool or an int.
std::vector<GlslType> declarable_types(const std::string& semantic, GlslType model,
                                       bool material);

// The value the host gives every "times" uniform (a light's intensity).
inline constexpr double kIntensity = 2.0;

// A struct uniform (the material or a light): a single instance or an array of them. With no
// instance name it is flat: each member is a top-level uniform of its own name ("kd", "lightPos").
// Colour members (ambient, diffuse, specular) may share one uniform ("color" for both diffuse and
// specular).
// A light struct shared by several kinds (`uniform Light light;` with `light.type` 0, 1, 2): the
// int member that selects the kind, and this kind's value of it.
struct Selector {
  std::string name;  // the member: "type"
  int value = 0;
  Location where;
};

struct StructUniform {
  std::string name;               // instance name: "dirLight", "pointLights"; "" when flat
  std::optional<Selector> selector;  // lights only: the member that says which kind it is
  std::vector<Field> members;     // by semantic
  std::optional<int> array_size;  // set when the uniform is an array of structs
  std::optional<Field> count;     // optional count uniform for arrays ("numPointLights")
  std::optional<int> active;      // a scene's number of lights in use (≤ array_size)
  Location where;

  const Field* member(const std::string& semantic) const;
  bool flat() const { return name.empty(); }
  // The full uniform name of member `m` (of element `index` of an array): "dirLight.dir",
  // "pointLights[2].pos", or, flat, "lightPos".
  std::string uniform_name(const Field& m, int index = -1) const;
};

// The model's kinds of light (model/kinds.h): one definition for the spec and the model.
using LightKind = model::LightKind;
const char* light_kind_name(LightKind k);  // "directional", "point", "spot"

// The model's conventions (docs/MODEL.md "Conventions"; docs/CONVENTIONS.md lists every option and
// what it changes); the defaults are the CSE 167 slides'.
// How the host gives the cone's angles: the model's (model/kinds.h).
using CutoffUnits = model::CutoffUnits;
const char* cutoff_units_name(CutoffUnits u);  // "radians", "degrees", "cosine"
std::optional<CutoffUnits> parse_cutoff_units(const std::string& name);  // nullopt: unknown
// The attenuation laws by their spec names ("inverse_c_d2", "inverse_c_d", "quadratic", "none"), the law
// itself the model's (model/kinds.h).
const char* attenuation_law_name(model::AttenuationLaw law);
std::optional<model::AttenuationLaw> parse_attenuation_law(
    const std::string& name);  // nullopt: unknown
const std::vector<std::string>& attenuation_law_names();
struct Conventions {
  bool dir_light_dir_toward_scene = true;  // l = −normalize(dir); false: l = normalize(dir)
  bool spot_dir_away_from_light = true;    // ŝ points from the light into the scene
  CutoffUnits cutoff_units = CutoffUnits::kRadians;  // how the host gives the cone's angles
  bool cutoff_is_half_angle = true;
  bool smooth_cone = false;  // "cone": "smooth": inner cutoff + outer_cutoff, clamped ramp
  // The attenuation law, read once by the loader; `attenuation` is the same law by its spec name
  // ("inverse_c_d2": 1/(c·d²); "inverse_c_d"; "quadratic"; "none": no attenuation), for code that
  // compares names.
  // set_attenuation sets the two together.
  model::AttenuationLaw attenuation_law = model::AttenuationLaw::kInverseCD2;
  std::string attenuation = "inverse_c_d2";
  void set_attenuation(model::AttenuationLaw law) {
    attenuation_law = law;
    attenuation = attenuation_law_name(law);
  }
  bool ambient_attenuated = false;
  bool ambient_cut_by_cone = false;
  bool final_clamp_allowed = true;    // the shader may clamp its colour to [0, 1]
  bool lights_in_view_space = false;  // "light_space": "view": positions and directions × view
  bool blinn_phong = false;           // "specular": "blinn_phong": n·h, not r·v
  bool global_ambient = false;        // "ambient": "global": one L_a (Spec::global_ambient)
};

// A point or spot light in the spec (at most one per kind). Its own "conventions" object
// overrides the spec-wide keys that concern it ("attenuation", "ambient_attenuated"; a spot's
// "cone", "cutoff_units", "ambient_cut_by_cone" too): `conventions` then holds the spec's
// conventions with those overrides, and Spec::conventions_for gives it. The cone keys concern the
// spot only, so the loader also writes a spot's own into the spec-wide conventions.
struct Light {
  LightKind kind = LightKind::Directional;
  StructUniform uniform;
  std::optional<Conventions> conventions;    // set when the light has its own
  std::vector<std::string> own_conventions;  // the keys it overrides, in the spec's spelling
};

// Feeds the per-sample error bound (validator/model/tolerance.h documents the rule).
struct Tolerance {
  double safety_factor = 4.0;    // multiplies the analytic float32 bound
  double absolute_floor = 1e-6;  // per colour component
  double acos_floor_rad =
      2e-4;  // acos has no precision guarantee: measured llvmpipe figure, doubled
};

// How the host program names its uniforms (`fiatlux lint --host`): the wrapper functions that take
// a uniform's name as their first string argument, besides glGetUniformLocation itself.
struct HostConventions {
  std::vector<std::string> uniform_setters = {"setBool",
                                              "setInt",
                                              "setUInt",
                                              "setFloat",
                                              "setVec2",
                                              "setVec3",
                                              "setVec4",
                                              "setMat2",
                                              "setMat3",
                                              "setMat4",
                                              "setUniform",
                                              "setUniformValue",
                                              "getUniformLocation",
                                              "uniformLocation"};
};

// A value "set" gives a uniform outside the model ("phong": 1, "mode": 3, "tint": [1, 1, 1]):
// numbers (one to four, or a bool as 0/1), sent in the type the shaders declare.
struct FixedUniform {
  std::string name;
  std::vector<double> value;
  bool boolean = false;  // written as true/false
  Location where;
};

// A stage of the assignment: the lights it uses (kind, how many) and, optionally, its terms.
struct Scene {
  std::string name;
  std::string description;
  std::vector<std::pair<LightKind, int>> lights;
  std::vector<std::string> terms;  // empty: every term its lights call for
  std::vector<FixedUniform> set;   // "set": its own values, overriding the spec's
  Location where;
};

// How points are taken (report/score.h says the arithmetic).
struct Scoring {
  // "per_mistake": a named mistake costs its points once, at its own term (check::home_term);
  // "per_term": every failing term costs its points.
  std::string mode = "per_mistake";
  // "none", or "samples": a charged term earns its points times the fraction of its decided
  // samples within tolerance, rounded to a multiple of `round_to` (down, nearest or up).
  std::string partial = "none";
  double round_to = 0.01;
  std::string rounding = "down";
};

struct Spec {
  std::string path;  // the file it was loaded from
  std::string name;
  std::string description;
  std::vector<int> glsl_versions;          // accepted #version numbers
  std::vector<std::string> glsl_profiles;  // accepted profiles ("core"); empty profile = core
  std::string vertex_file = "shader.vert";
  std::string fragment_file = "shader.frag";  // the same name as vertex_file: one file holds both
  std::string extract;  // "files.extract": "js" or "html", the one file's kind (common/embedded.h)
  std::vector<Field> attributes;  // semantics "position", "normal"
  std::vector<Field> transforms;  // semantics "model", "view", "projection", "eye"
  StructUniform material;         // semantics "ambient", "diffuse", "specular", "shininess"
  std::vector<Light> lights;      // at most one entry per kind
  Conventions conventions;
  std::optional<Field> global_ambient;  // the scene's one ambient colour, when "ambient": "global"
  std::vector<FixedUniform> set;        // "set": uniforms outside the model, given fixed values
  // "defines": macros the host defines before compiling ({"NUM_POINT_LIGHTS": 4}), by
  // name; `--define NAME=VALUE` adds or overrides one.
  std::vector<Define> defines;
  Tolerance tolerance;
  std::vector<std::string> accepted_variants;
  HostConventions host;
  // "points": a term id → its weight in the graders' formats (report/score.h's overrides).
  std::map<std::string, double> points;
  // "scoring", "partial", "partial_round_to", "partial_rounding": how the weights are earned
  // (report/score.h).
  Scoring scoring;
  Location versions_where;
  // "highp_terms": term ids a GLSL ES fragment shader must compute at highp (lint
  // highp-term-mediump; the check fails such a term where the 16-bit model misses its tolerance).
  std::vector<std::string> highp_terms;
  Location highp_where;
  std::vector<Scene> scenes;
  // Set by select_scene (spec/scenes.h): the scene in force, its terms, the lights it leaves out.
  std::string scene;
  std::vector<std::string> scene_terms;
  std::vector<std::string> out_of_scene;

  // Two kinds of light share one struct (each with its Selector): a probe lights with one kind.
  bool one_kind_at_a_time() const;
  const Field* attribute(const std::string& semantic) const;
  const Field* transform(const std::string& semantic) const;
  const Light* light(LightKind kind) const;
  // The conventions a light of the kind follows: its own, else the spec-wide ones.
  const Conventions& conventions_for(LightKind kind) const;
};

// The member semantics each struct must define (and the GLSL type the model needs for each), under
// the spec's conventions; `optional` ones may be left out (a light without "on" is always on, a
// spot without "exponent" has no exponent).
struct RequiredMember {
  const char* semantic;
  GlslType type;
  bool optional = false;
};
std::vector<RequiredMember> required_members(LightKind kind, const Conventions& conventions = {});
const std::vector<RequiredMember>& required_material_members();

// The term ids a spec's "points" may weigh: every term `fiatlux check` scores.
const std::vector<std::string>& scored_term_ids();

// Loads and validates a spec. A bad spec (unreadable, a JSON syntax error, an unknown key, a wrong
// type, a missing field, a bad value) is an Error of kind Input whose `where` points into the JSON.
Expected<Spec> load_spec(const std::string& path);
Expected<Spec> parse_spec(const std::string& path, const std::string& text);

}  // namespace fiatlux::spec
