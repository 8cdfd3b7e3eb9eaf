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
#include "check/result.h"
#include "probes/catalogue.h"
#include "probes/mesh.h"

namespace fiatlux::spec {
struct Spec;
}

namespace fiatlux::check {

struct Observation;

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
