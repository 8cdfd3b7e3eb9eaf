// Float32's range in the tolerance rule (docs/TOLERANCE.md, "Float32's range"): what flushing
// denormals to zero and overflowing past FLT_MAX can do to one light's terms. Internal to
// tolerance.cc, in its own file because it reasons about the order a shader multiplies in, not
// about rounding.
//
// A term is a product of factors (material colour, light colour, n·l or pow(r·v, α), the spot
// factor, the attenuation) which a shader may multiply in any order, the attenuation either as
// its own factor 1/(c·d·d) or as a division by c·d·d. Every partial product lies between the
// smallest and the largest product of a subset of the factors, so:
//  - if some subset's product is below FLT_MIN (1.18e-38) — a denormal input, or an intermediate
//    that underflows — llvmpipe may flush it to 0 and the term with it: the term's own magnitude
//    is added to its error (the sample stays decided, with a bound that covers the flush);
//    likewise when the divisor c·d·d may overflow to inf (the term becomes 0);
//  - if some subset's product exceeds FLT_MAX (3.4e38), or the divisor may flush to 0, the shader
//    may produce inf or NaN where the model has a finite value: the sample is out_of_range.
#pragma once

#include <glm/vec3.hpp>

#include "model/reference.h"
#include "model/scene.h"

namespace fiatlux::model {

struct FloatRangeEffect {
  glm::dvec3 flush_ambient{0.0}, flush_diffuse{0.0}, flush_specular{0.0};  // added to the δs
  bool overflow = false;
};

// `f`: n·l as the shader clamps it; `g`: the specular power (0 when gated off); `spot_factor`: 1
// unless a spot light; `lit`: the diffuse and specular terms are evaluated (in the cone); the
// rest from `t` and the scene.
FloatRangeEffect float_range(const Scene& scene, const LightTerms& t, double f, double g,
                             double spot_factor, bool lit);

}  // namespace fiatlux::model
