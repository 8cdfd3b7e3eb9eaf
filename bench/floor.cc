// Times, in one process each, either the bare driver floor for a shader pair (context, compile,
// link, one draw of one point per pixel, readback) or the full probe harness on the same pair.
// bench/harness_vs_floor.sh runs both modes interleaved and reports medians and the ratio.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "check/check.h"
#include "common/source.h"
#include "gl/backend.h"
#include "gl/environment.h"
#include "harness/capture.h"
#include "harness/harness.h"
#include "probes/catalogue.h"
#include "probes/mesh.h"
#include "spec/spec.h"

using namespace fiatlux;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The bare driver cost: build the pair, set the first probe's uniforms, one draw of one point per
// sample, read back. No transform feedback, no landing check, nothing else. `depth_test`: with
// the depth test (the cheaper state in llvmpipe: one fragment function instead of two), or
// without, as a first GL program would.
int floor_mode(gl::RenderBackend& backend, const spec::Spec& spec, const SourceFile& vs,
               const SourceFile& fs, bool depth_test) {
  auto build = backend.build_program({vs.path, vs.text, fs.path, fs.text, {}});
  if (!build.ok) return 1;
  probes::CatalogueOptions copt;
  copt.lights = check::available_lights(spec);
  const auto probe = probes::catalogue(copt).front();
  for (const auto& [name, value] : harness::uniforms_for(spec, probe))
    backend.set_uniform(build.id, name, value);
  gl::VertexInput pos, nrm;
  const auto* pa = spec.attribute("position");
  const auto* na = spec.attribute("normal");
  for (const auto& a : build.attributes) {
    if (pa && a.name == pa->name) pos.location = a.location;
    if (na && a.name == na->name) nrm.location = a.location;
  }
  const glm::dmat4 inv = glm::inverse(probe.model_matrix);
  for (const auto& smp : probe.samples) {
    const glm::dvec3 po = glm::dvec3(inv * glm::dvec4(smp.p, 1.0));
    for (int k = 0; k < 3; ++k) {
      pos.data.push_back(static_cast<float>(po[k]));
      nrm.data.push_back(static_cast<float>(smp.n[k]));
    }
  }
  gl::DrawCall call;
  call.program = build.id;
  call.width = probe.camera.width;
  call.height = probe.camera.height;
  call.inputs = {pos, nrm};
  call.vertex_count = probe.samples.size();
  call.depth_test = depth_test;
  return backend.draw(call) ? 0 : 3;
}

// Where the harness's time goes: each step's wall time, one line each.
int phases_mode(harness::Harness& h, const harness::DriverProgram& program,
                const std::vector<probes::Probe>& catalogue, const probes::CatalogueOptions& copt,
                Clock::time_point t0) {
  auto lap = [last = t0](const char* what) mutable {
    const auto now = Clock::now();
    std::printf("%s %.3f\n", what, std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
  };
  lap("context+build");
  if (!h.run(program, catalogue.front())) return 3;
  lap("first-point-draw");
  const std::vector<probes::Probe> rest(catalogue.begin() + 1, catalogue.end());
  if (!h.run_all(program, rest)) return 3;
  lap("other-point-draws");
  for (const auto& m : probes::mesh_probes(copt)) {
    if (!h.run_mesh(program, m)) return 3;
    lap(m.id.c_str());
  }
  return 0;
}

// Every point probe in one batch; "harness" and "harness-inline" then draw the mesh probes, with
// the capture pass drawn beside (`beside`) or after the points on this thread.
int harness_mode(harness::Harness& h, const harness::DriverProgram& program,
                 const std::vector<probes::Probe>& catalogue,
                 const std::vector<probes::MeshProbe>& meshes,
                 std::optional<harness::CaptureJob>& beside, const std::string& mode) {
  if (!h.run_all(program, catalogue)) return 3;
  std::vector<gl::Readback> seen;
  if (beside) {
    auto c = beside->take();
    if (!c) return 3;
    seen = std::move(c->seen);
  }
  if (mode == "harness" || mode == "harness-inline")
    for (size_t i = 0; i < meshes.size(); ++i)
      if (!h.run_mesh(program, meshes[i], i < seen.size() ? &seen[i] : nullptr)) return 3;
  return 0;
}

// Every mode but the checks: a backend of its own, then the floor or the harness.
int driver_mode(const std::string& mode, const spec::Spec& spec, const SourceFile& vs,
                const SourceFile& fs, Clock::time_point t0) {
  // "harness" draws the mesh probes' capture pass beside, as the check does (harness/capture.h);
  // "harness-inline" draws it after the points, on this thread.
  probes::CatalogueOptions mopt;
  mopt.lights = check::available_lights(spec);
  const auto meshes = probes::mesh_probes(mopt);
  std::optional<harness::CaptureJob> beside;
  if (mode == "harness") beside.emplace(gl::BackendKind::Egl, meshes);
  auto backend = gl::RenderBackend::create(gl::BackendKind::Egl);
  if (!backend) return 3;
  if (mode == "floor" || mode == "floor-nodepth")
    return floor_mode(**backend, spec, vs, fs, mode == "floor");
  harness::Harness h(**backend, spec);
  DiagnosticSink sink;
  auto program = h.build(vs, fs, sink);
  if (!program.build.ok) return 1;
  probes::CatalogueOptions copt;
  copt.lights = check::available_lights(spec);
  auto catalogue = probes::catalogue(copt);
  if (mode == "phases") return phases_mode(h, program, catalogue, copt, t0);
  return harness_mode(h, program, catalogue, meshes, beside, mode);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(
        stderr,
        "usage: %s floor|floor-nodepth|points|harness|harness-inline|phases|check|check-nocost|"
        "check-serial "
        "SPEC VERT FRAG\n",
        argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  auto spec = spec::load_spec(argv[2]);
  auto vs = load_text_file(argv[3], "vertex shader");
  auto fs = load_text_file(argv[4], "fragment shader");
  if (!spec || !vs || !fs) return 2;
  // The driver environment `fiatlux check` sets (the JIT optimisation off, inline rasterising) for
  // the check modes; the shader cache's policy alone for the others, as RenderBackend::create set.
  const bool checks = mode == "check" || mode == "check-nocost" || mode == "check-serial";
  for (const auto& v : gl::driver_environment(
           checks ? check::driver_policy(check::Quality::Standard) : gl::DriverPolicy{},
           std::getenv))
    ::setenv(v.name.c_str(), v.value.c_str(), /*overwrite=*/0);
  const auto t0 = Clock::now();
  if (checks) {
    check::CheckOptions o;
    o.cost = mode != "check-nocost";
    o.parallel = mode != "check-serial";
    auto r = check::run_check(*spec, *vs, *fs, o);
    if (r.verdict != check::Verdict::Pass) return 1;
  } else if (const int code = driver_mode(mode, *spec, *vs, *fs, t0); code != 0) {
    return code;
  } else if (mode == "phases") {
    return 0;  // its laps are printed
  }
  std::printf("%.3f\n", ms_since(t0));
  return 0;
}
