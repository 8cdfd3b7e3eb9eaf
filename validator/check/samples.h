// Per-sample records for the reports that show pictures (the HTML report, PrairieLearn's images):
// for every probe, each landed sample's sweep quantity with the expected and measured colour, and a
// render of a lit sphere on a plane drawn through the mesh-probe machinery, reference and student
// side by side. Filled by run_check only when CheckOptions::keep_samples is set; nothing here
// changes how a term is scored.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "check/evaluate.h"
#include "probes/catalogue.h"
#include "probes/mesh.h"

namespace fiatlux::spec {
struct Spec;
}

namespace fiatlux::check {

struct Observation;

// One sample of a probe, against the hypothesis that decided its term (the exact model, or the
// accepted variant that matched).
struct PlotSample {
  double x = 0.0;  // the probe's sweep quantity (PlotSeries::x_quantity)
  glm::dvec3 expected{0.0}, got{0.0};
  glm::dvec3 ambient{0.0};  // the model's ambient share of `expected`
  bool decidable = true;
  bool pass = true;
};

struct PlotSeries {
  std::string probe, term, description;
  // What x is: "n_dot_l" (diffuse), "angle_from_r" (specular, degrees), "distance" (attenuation,
  // world units), "spot_angle" (degrees from the spot axis), "expected" (the expected luminance:
  // terms with no single sweep quantity are plotted measured against expected).
  std::string x_quantity;
  double x_mark = NAN;  // a reference line at this x (the spot cutoff, degrees); NaN: none
  std::vector<PlotSample> samples;
};

// An image of the reference and of the student's program, pixel by pixel (row 0 at the bottom).
struct RenderImage {
  enum Pixel : std::uint8_t { kBackground, kDecided, kUndecidable };
  std::string id, description;
  int width = 0, height = 0;
  std::vector<std::uint8_t> state;       // Pixel, per pixel
  std::vector<glm::vec3> expected, got;  // per pixel (zero on the background)
  std::vector<float> ratio;  // max over channels of |got − expected| / bound (decided pixels)
  std::vector<std::uint8_t> failed;  // per pixel: outside the bound
};

// The plot series of every observation (point and mesh probes alike).
std::vector<PlotSeries> plot_series(const spec::Spec& spec, const std::vector<Observation>& obs,
                                    const EvalSettings& settings);

// The mesh probe the renders are drawn with: a unit sphere resting on a plane under every light
// the spec has, width × height pixels.
probes::MeshProbe render_probe(const probes::Available& lights, int width, int height);

// Compares a rendered mesh probe with the exact model, pixel by pixel.
RenderImage render_image(const probes::MeshProbe& probe, const harness::MeshResult& result,
                         const EvalSettings& settings);

}  // namespace fiatlux::check
