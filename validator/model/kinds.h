// The model's words that the spec shares, defined once: the kinds of light and the attenuation
// laws. The model uses them in its scene and its per-light results (scene.h, reference.h); the
// spec names the same ones (spec/spec.h takes them as spec::LightKind and
// spec::Conventions::attenuation_law), so a kind or a law has one definition and no conversion.
#pragma once

namespace fiatlux::model {

enum class LightKind { Directional, Point, Spot };

// The attenuation laws (specs' "attenuation"; docs/CONVENTIONS.md).
enum class AttenuationLaw {
  kInverseCD2,    // 1/(c·d²) (the slides)
  kInverseCD,     // 1/(c·d)
  kQuadratic,     // 1/(k_c + k_l·d + k_q·d²) (OpenGL's fixed function, most tutorials)
};

}  // namespace fiatlux::model
