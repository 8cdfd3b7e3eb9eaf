// The reference at half precision: the light model of reference.h with every input and every
// operation rounded to IEEE 754 binary16, as a GPU that computes a GLSL ES `mediump float` at 16
// bits does (many phones; desktop browsers compute mediump at 32 bits, and so does fiatlux's
// harness). It does not decide a check: check/precision.cc compares it with the exact model on
// each term's probes and notes the terms a 16-bit GPU would put outside the tolerance.
//
// The shader it stands for is the straightforward one (docs/MODEL.md):
//   n = normalize(n), v = normalize(e − p), l = −normalize(dir) or (pos − p)/d, d = length(pos − p),
//   r = reflect(−l, n) (or h = normalize(l + v)), each product and sum rounded.
// The cone's in-or-out test is taken from the exact cosine, so the note measures the arithmetic,
// not a sample that sits on the cone's edge.
#pragma once

#include <glm/vec3.hpp>

#include "model/scene.h"

namespace fiatlux::model {

// x rounded to the nearest binary16 (ties to even; beyond 65504 it is ±inf, as in a shader).
double to_half(double x);

// shade()'s total colour at half precision. NaN or inf where half's range overflows (a product
// over 65504: pow, a large 1/(c·d²)); the caller compares only finite values.
glm::dvec3 shade_half(const Scene& scene, const Surface& surface);

}  // namespace fiatlux::model
