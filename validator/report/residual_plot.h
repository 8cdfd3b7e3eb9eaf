// A failing term's residual against the input it follows: the luminance of (yours − the
// reference) over the probe's sweep quantity (the distance for attenuation, on a log axis; n·l for
// diffuse; the angle from r for specular; the angle from the spot's axis), zero marked, samples
// outside the tolerance red. Inline SVG, deterministic, beside plots.h's plot_svg.
#pragma once

#include <string>

#include "check/result.h"
#include "report/plots.h"

namespace fiatlux::report {

// "" when the series has no sample to draw.
std::string residual_svg(const check::PlotSeries& series, const PlotOptions& options = {});

}  // namespace fiatlux::report
