// Times, in one process each, either the bare driver floor for a shader pair (context, compile,
// link, one draw of one point per pixel, readback) or the full probe harness on the same pair.
// bench/harness_vs_floor.sh runs both modes interleaved and reports medians and the ratio.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "check/check.h"
#include "common/source.h"
#include "gl/backend.h"
#include "harness/harness.h"
#include "probes/catalogue.h"
#include "probes/mesh.h"
#include "spec/spec.h"

using namespace fiatlux;

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s floor|harness|check SPEC VERT FRAG\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  auto spec = spec::load_spec(argv[2]);
  auto vs = load_text_file(argv[3], "vertex shader");
  auto fs = load_text_file(argv[4], "fragment shader");
  if (!spec || !vs || !fs) return 2;
  const auto t0 = std::chrono::steady_clock::now();
  if (mode == "check" || mode == "check-nocost") {
    check::CheckOptions o;
    o.cost = mode == "check";
    auto r = check::run_check(*spec, *vs, *fs, o);
    if (r.verdict != "pass") return 1;
  } else {
    auto backend = gl::RenderBackend::create(gl::BackendKind::Egl);
    if (!backend) return 3;
    harness::Harness h(**backend, *spec);
    DiagnosticSink sink;
    auto program = h.build(*vs, *fs, sink);
    if (!program.build.ok) return 1;
    probes::CatalogueOptions copt;
    copt.lights = check::available_lights(*spec);
    auto catalogue = probes::catalogue(copt);
    if (mode == "floor") {
      // One draw of one probe: the least a driver must do to show the pair anything.
      auto r = h.run(program, catalogue.front());
      if (!r) return 3;
    } else {
      for (const auto& p : catalogue)
        if (!h.run(program, p)) return 3;
      if (mode == "harness")
        for (const auto& m : probes::mesh_probes(copt))
          if (!h.run_mesh(program, m)) return 3;
    }
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.3f\n", ms);
  return 0;
}
