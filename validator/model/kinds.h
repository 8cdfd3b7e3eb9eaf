// The model's words that the spec shares, defined once: the kinds of light, the attenuation laws
// and the units of the spot cone's angles. The model uses them in its scene and its per-light
// results (scene.h, reference.h); the spec names the same ones (spec/spec.h takes them as
// spec::LightKind, spec::CutoffUnits and spec::Conventions::attenuation_law), so each has one
// definition and no conversion.
#pragma once

namespace fiatlux::model {

enum class LightKind { Directional, Point, Spot };

// The attenuation laws (specs' "attenuation"; docs/CONVENTIONS.md).
enum class AttenuationLaw {
  kInverseCD2,  // 1/(c·d²) (the slides)
  kInverseCD,   // 1/(c·d)
  kQuadratic,   // 1/(k_c + k_l·d + k_q·d²) (OpenGL's fixed function, most tutorials)
  kNone,        // no attenuation: the factor is 1 (a light whose shader never divides by d)
};

// How the host gives the spot cone's angles (specs' "cutoff_units"), which decides what a shader
// that mishandles them computes.
enum class CutoffUnits { kRadians, kDegrees, kCosine };

}  // namespace fiatlux::model
