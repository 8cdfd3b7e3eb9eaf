#include "check/internal/cost.h"

#include "check/samples.h"

namespace fiatlux::check {

void time_fragment(harness::Harness& harness, const harness::DriverProgram& program,
                   const probes::MeshProbe& drawn, ShaderCost& cost, int repeats) {
  // The same mesh, camera and state at kCostSize², so the draw's fixed cost is small beside the
  // shading (at the probe's own 64² it is most of the time).
  probes::MeshProbe probe = drawn;
  probe.camera.width = probe.camera.height = kCostSize;
  uint64_t covered = 0;
  auto t = harness.time_mesh(program, probe, repeats, &covered);
  if (!t) {
    cost.not_timed = t.error().message;
    return;
  }
  if (t->repeats == 0 || covered == 0) {
    cost.not_timed =
        t->repeats == 0 ? "the GL backend does not time draws" : "the timed draw shaded no pixel";
    return;
  }
  cost.timed = true;
  cost.width = probe.camera.width;
  cost.height = probe.camera.height;
  cost.repeats = t->repeats;
  cost.pixels = covered;
  const double mpix = static_cast<double>(covered) / 1e6;
  cost.wall_ms_per_mpixel = t->wall_ms / mpix;
  if (t->query_ms >= 0) cost.query_ms_per_mpixel = t->query_ms / mpix;
}

}  // namespace fiatlux::check
