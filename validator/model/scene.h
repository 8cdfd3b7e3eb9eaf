// The inputs of the reference light model: a material, an eye and any number of lights of each of
// the three kinds, all in world space and in double precision. These mirror the default uniform
// interface of docs/MODEL.md (material, eye, dirLight, pointLight, spotLight) but allow several
// lights per kind so that the model can also serve specs that declare light arrays.
//
// Units: positions and distances are in world units; angles are radians; colours are linear RGB
// and may exceed 1 (the model never clamps; see tolerance.h for the shader's optional clamp).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "model/kinds.h"

namespace fiatlux::model {

// The conventions a course's light model follows where courses differ (specs' "conventions";
// docs/CONVENTIONS.md). The defaults are the CSE 167 slides'. Only what changes the formula is
// here: how the host encodes a value (degrees, a cosine, a direction's sign, view space) is the
// harness's business, and the model always works in world space with angles in radians.
// AttenuationLaw, CutoffUnits: model/kinds.h.
enum class SpecularModel {
  kPhong,       // max(0, r·v)^α, r = reflect(−l, n)
  kBlinnPhong,  // max(0, n·h)^α, h = normalize(l + v)
};
// What a positional light's falloff follows (a spec's per-light "conventions" may give the point
// and the spot light different ones).
struct LightLaw {
  AttenuationLaw attenuation = AttenuationLaw::kInverseCD2;
  bool ambient_attenuated = false;  // the attenuation multiplies the ambient term too

  friend bool operator==(const LightLaw&, const LightLaw&) = default;
};
struct Conventions {
  // Each positional kind's law; a directional light has none.
  LightLaw point, spot;
  SpecularModel specular = SpecularModel::kPhong;
  CutoffUnits cutoff_units = CutoffUnits::kRadians;
  // Hard cone: in when acos(ŝ·(−l)) ≤ cutoff. Smooth: the factor ramps from 1 at the inner cutoff
  // to 0 at the outer one, clamp((ŝ·(−l) − cos outer)/(cos inner − cos outer), 0, 1).
  bool smooth_cone = false;
  bool ambient_in_cone = false;  // the spot factor multiplies the ambient term too
  // One ambient light for the scene (Scene::global_ambient), none per light.
  bool global_ambient = false;
  // The shader lights in view space: the formula is the same (the view matrix is rigid), but
  // positions are relative to the eye, which the tolerance must know.
  bool view_space = false;

  // The law of a kind of light (the point's for a directional light, which never reads it).
  const LightLaw& law(LightKind kind) const { return kind == LightKind::Spot ? spot : point; }
  // Whether some positional light follows `law` (or, for ambient_attenuated, attenuates its
  // ambient): what a mistake of the law needs to be possible at all.
  bool some_law(AttenuationLaw a) const { return point.attenuation == a || spot.attenuation == a; }
  // One law for every light, as a spec without per-light conventions has.
  void set_attenuation(AttenuationLaw a) { point.attenuation = spot.attenuation = a; }
  void set_ambient_attenuated(bool b) { point.ambient_attenuated = spot.ambient_attenuated = b; }

  friend bool operator==(const Conventions&, const Conventions&) = default;
};

// Phong material coefficients k_a, k_d, k_s and the shininess exponent α.
struct Material {
  glm::dvec3 ambient{0.0};   // k_a, multiplies every light's L_a
  glm::dvec3 diffuse{0.0};   // k_d
  glm::dvec3 specular{0.0};  // k_s
  // α in max(0, r·v)^α. α ≤ 0 makes pow(0, α) undefined in GLSL where r·v ≤ 0; the model returns
  // NaN there (see glsl_pow in reference.h) and tolerance.h marks such samples undecidable.
  double shininess = 1.0;
};

// A light at infinity.
struct DirLight {
  bool on = true;  // false: the light adds nothing at all, ambient included
  // The direction the light travels, from the light into the scene; need not be unit length (the
  // model normalises), but hosts should pass unit vectors so that a shader that forgets to
  // normalise is not penalised for it. The light vector is l = −normalize(dir).
  glm::dvec3 dir{0.0, 0.0, -1.0};
  glm::dvec3 ambient{0.0};   // L_a
  glm::dvec3 diffuse{0.0};   // L_d
  glm::dvec3 specular{0.0};  // L_s
};

// A point light with inverse-square attenuation.
struct PointLight {
  bool on = true;
  glm::dvec3 pos{0.0};  // world position; l = normalize(pos − p), d = |pos − p|
  glm::dvec3 ambient{0.0};
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
  // c in 1/(c·d²), applied to the diffuse and specular terms only. c must be > 0; c = 0 gives an
  // infinite factor, as the shader's division would.
  double attenuation = 1.0;
  // k_c, k_l, k_q under AttenuationLaw::kQuadratic (then `attenuation` is unused).
  double constant = 1.0, linear = 0.0, quadratic = 0.0;
};

// A spot light: a point light restricted to a cone around its axis.
struct SpotLight {
  bool on = true;
  glm::dvec3 pos{0.0};
  // The cone's axis ŝ, pointing away from the light into the scene (normalised by the model; pass
  // unit vectors, as for DirLight::dir). A sample is in the cone when acos(ŝ·(−l)) ≤ cutoff.
  glm::dvec3 dir{0.0, 0.0, -1.0};
  double cutoff = 0.5;      // the cone's half-angle in radians
  double exponent = 1.0;    // spot_exp in (ŝ·(−l))^spot_exp
  glm::dvec3 ambient{0.0};  // added whenever the light is on: not attenuated, not cut by the cone
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
  double attenuation = 1.0;                              // c in 1/(c·d²), as for PointLight
  double constant = 1.0, linear = 0.0, quadratic = 0.0;  // as for PointLight
  // The smooth cone's outer half-angle (radians, > cutoff); `cutoff` is then the inner one.
  double outer_cutoff = 0.6;
  // False when the spec's spot light has no exponent: the factor is the cone's alone.
  bool has_exponent = true;
};

struct Scene {
  Conventions conventions;
  Material material;
  // L_a of the one ambient light under Conventions::global_ambient (k_a·L_a is added once).
  glm::dvec3 global_ambient{0.0};
  glm::dvec3 eye{0.0, 0.0, 5.0};  // camera position e, world space
  std::vector<DirLight> dir_lights;
  std::vector<PointLight> point_lights;
  std::vector<SpotLight> spot_lights;
};

// One shaded point.
struct Surface {
  glm::dvec3 p{0.0};  // world position
  // World normal, unit length for the exact model (the caller's responsibility). shade() uses it as
  // given, so passing an unnormalised normal evaluates the no_normalize_normal mistake.
  glm::dvec3 n{0.0, 0.0, 1.0};
};

}  // namespace fiatlux::model
