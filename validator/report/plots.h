// Inline SVG plots of one probe's samples, measured against the reference: diffuse against n·l,
// specular against the angle from r, intensity against distance on log-log axes, intensity across
// the spot cone's edge, and measured against expected for the terms with no single sweep
// quantity. Failing samples are red. Deterministic: the same series gives the same bytes.
#pragma once

#include <cstddef>
#include <string>

#include "check/result.h"

namespace fiatlux::report {

struct PlotOptions {
  int width = 360, height = 230;
  size_t max_points = 400;  // passing samples drawn at most (every failing one is drawn)
  bool standalone = false;  // an SVG file of its own (xmlns, its own style): for an <img>
};

// The plots' style (classes frame, grid, tick, label, diagonal, mark, dots expected/got/failed),
// scoped to svg.plot: the HTML page includes it once, a standalone plot carries it.
const char* plot_css();

std::string plot_svg(const check::PlotSeries& series, const PlotOptions& options = {});

std::string plot_x_label(const std::string& x_quantity);  // "n·l", "distance to the light", ...
std::string plot_y_label(const std::string& x_quantity);

// Samples outside the tolerance, and samples that cannot be drawn (NaN or Inf).
struct PlotCounts {
  int drawn = 0, failed = 0, not_finite = 0;
};
PlotCounts plot_counts(const check::PlotSeries& series);

}  // namespace fiatlux::report
