// The render pictures: the reference and the student's colours (clamped to [0, 1], sRGB-encoded for
// the screen); the difference as the eye sees it (the largest channel's |Δ| of the displayed,
// sRGB-encoded colour, 0 to 1, on a perceptually ordered ramp, square-root scaled so that small
// differences show), with every pixel outside the tolerance outlined; and the error heatmap of
// |got − expected| / bound on a log scale, one colour ramp for "within tolerance" (≤ 1) and
// another for "outside" (> 1), grey where the pixel cannot decide.
#pragma once

#include <string>

#include "check/result.h"
#include "report/internal/png.h"

namespace fiatlux::report {

enum class RenderView { Reference, Student, Difference, Error };
Rgb8Image render_view(const check::RenderImage& image, RenderView view);

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};
// The heatmap's colour for error / bound (log scale, 0.01 … 100; ≤ 1 is within tolerance).
Rgb8 heat_colour(double ratio);
Rgb8 undecidable_colour();
// The difference view's colour for a displayed |Δ| in [0, 1] (dark violet at 0 to yellow at 1), and
// the outline drawn round the pixels outside the tolerance.
Rgb8 difference_colour(double delta);
Rgb8 outline_colour();
// The displayed |Δ| of one pixel: max over channels of |srgb(got) − srgb(expected)|, 1 for NaN/Inf.
double displayed_delta(const glm::vec3& expected, const glm::vec3& got);
Rgb8 background_colour();
std::string css_hex(Rgb8 c);  // "#1f3b73"

struct RenderStats {
  int pixels = 0;  // covered by the object
  int decided = 0;
  int failed = 0;  // outside the bound
  double max_ratio = 0.0;
};
RenderStats render_stats(const check::RenderImage& image);

}  // namespace fiatlux::report
