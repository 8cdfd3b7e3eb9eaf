// The inputs of the reference light model: a material, an eye and any number of lights of each of
// the three kinds, all in world space and in double precision. These mirror the default uniform
// interface of shared/MODEL.md (material, eye, dirLight, pointLight, spotLight) but allow several
// lights per kind so that the model can also serve specs that declare light arrays.
//
// Units: positions and distances are in world units; angles are radians; colours are linear RGB
// and may exceed 1 (the model never clamps; see tolerance.h for the shader's optional clamp).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

namespace fiatlux::model {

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
  double attenuation = 1.0;  // c in 1/(c·d²), as for PointLight
};

struct Scene {
  Material material;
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
