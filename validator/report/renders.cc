#include "report/renders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fiatlux::report {
namespace {

std::uint8_t byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

// Linear [0, 1] to the sRGB transfer curve the screen expects.
double srgb(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

Rgb8 mix(Rgb8 a, Rgb8 b, double t) {
  auto m = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (y - x) * std::clamp(t, 0.0, 1.0)));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

// A failed pixel at the edge of the failed region (a 4-neighbour is not failed, or is outside).
bool on_outline(const check::RenderImage& image, int x, int y) {
  auto failed = [&](int px, int py) {
    if (px < 0 || py < 0 || px >= image.width || py >= image.height) return false;
    return image.failed[static_cast<size_t>(py) * static_cast<size_t>(image.width) +
                        static_cast<size_t>(px)] != 0;
  };
  if (!failed(x, y)) return false;
  return !failed(x - 1, y) || !failed(x + 1, y) || !failed(x, y - 1) || !failed(x, y + 1);
}

}  // namespace

Rgb8 background_colour() { return {32, 36, 44}; }
Rgb8 undecidable_colour() { return {150, 155, 162}; }

Rgb8 heat_colour(double ratio) {
  // Within tolerance: deep blue (0.01 of the bound or better) to pale teal (at the bound);
  // outside: yellow (just over) to red (100× the bound or worse).
  const double t = std::isnan(ratio) ? 1.0
                   : ratio <= 0.0    ? 0.0
                                     : std::clamp((std::log10(ratio) + 2.0) / 4.0, 0.0, 1.0);
  if (ratio <= 1.0) return mix({31, 59, 115}, {122, 209, 196}, t / 0.5);
  return mix({255, 209, 102}, {193, 18, 31}, (t - 0.5) / 0.5);
}

Rgb8 outline_colour() { return {255, 64, 160}; }

Rgb8 difference_colour(double delta) {
  // Stops of a perceptually ordered ramp (after matplotlib's viridis), at sqrt(|Δ|).
  static const Rgb8 stops[] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double t = std::sqrt(std::clamp(std::isfinite(delta) ? delta : 1.0, 0.0, 1.0)) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  return mix(stops[i], stops[i + 1], t - i);
}

double displayed_delta(const glm::vec3& e, const glm::vec3& g) {
  double d = 0;
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(g[c]) || !std::isfinite(e[c])) return 1.0;
    d = std::max(d, std::abs(srgb(g[c]) - srgb(e[c])));
  }
  return d;
}

std::string css_hex(Rgb8 c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

Rgb8Image render_view(const check::RenderImage& image, RenderView view) {
  Rgb8Image out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.assign(static_cast<size_t>(out.width) * static_cast<size_t>(out.height) * 3, 0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const size_t i =
          static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x);
      const int row = image.height - 1 - y;  // GL's row 0 is the bottom
      Rgb8 c = background_colour();
      if (image.state[i] != check::RenderImage::kBackground) {
        if (view == RenderView::Difference) {
          c = image.state[i] == check::RenderImage::kDecided && on_outline(image, x, y)
                  ? outline_colour()
                  : difference_colour(displayed_delta(image.expected[i], image.got[i]));
        } else if (view == RenderView::Error) {
          c = image.state[i] == check::RenderImage::kDecided ? heat_colour(image.ratio[i])
                                                             : undecidable_colour();
        } else {
          const glm::vec3 v = view == RenderView::Reference ? image.expected[i] : image.got[i];
          const bool finite = std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
          c = finite ? Rgb8{byte(srgb(v.x)), byte(srgb(v.y)), byte(srgb(v.z))}
                     : Rgb8{255, 0, 255};  // NaN or Inf: magenta, as no lighting is
        }
      }
      out.set(x, row, c.r, c.g, c.b);
    }
  }
  return out;
}

RenderStats render_stats(const check::RenderImage& image) {
  RenderStats s;
  for (size_t i = 0; i < image.state.size(); ++i) {
    if (image.state[i] == check::RenderImage::kBackground) continue;
    ++s.pixels;
    if (image.state[i] != check::RenderImage::kDecided) continue;
    ++s.decided;
    if (image.failed[i]) ++s.failed;
    s.max_ratio = std::max(s.max_ratio, static_cast<double>(image.ratio[i]));
  }
  return s;
}

}  // namespace fiatlux::report
