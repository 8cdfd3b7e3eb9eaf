// The mesh probes' first pass: what each pixel's fragment sees (interpolated world position,
// perspective-correct barycentrics and the triangle), drawn by the toolkit's own shader. It
// depends on the probe alone, never on the student's program, so CaptureJob can draw it in a GL
// context of its own on a thread of its own while the caller's thread compiles and draws the
// student's pair: on llvmpipe each program's first draw is a JIT compile that runs on the calling
// thread, and the capture shader's compile then overlaps the student's instead of following it
// (docs/BENCHMARKS.md measures the difference).
#pragma once

#include <atomic>
#include <future>
#include <memory>
#include <vector>

#include "common/expected.h"
#include "gl/backend.h"
#include "probes/mesh.h"

namespace fiatlux::harness {

// Builds the capture shader on `backend`.
Expected<gl::ProgramId> build_capture_program(gl::RenderBackend& backend);

// Draws `probe`'s mesh with the capture program. The readback holds two attachments: the world
// position with alpha 1 where a triangle covers the pixel (0 elsewhere), and the barycentrics
// with the triangle's index + 1 in alpha.
Expected<gl::Readback> draw_capture(gl::RenderBackend& backend, gl::ProgramId capture,
                                    const probes::MeshProbe& probe);

struct Captures {
  gl::RendererInfo renderer;       // who drew them: a caller on another renderer draws its own
  std::vector<gl::Readback> seen;  // one per probe, in the order given
};

// Draws every probe's capture on a new backend of `kind` on a thread of its own. The thread starts
// in the constructor; take() waits for it. The destructor cancels what has not started and waits.
class CaptureJob {
 public:
  CaptureJob(gl::BackendKind kind, std::vector<probes::MeshProbe> probes);
  ~CaptureJob();
  CaptureJob(const CaptureJob&) = delete;
  CaptureJob& operator=(const CaptureJob&) = delete;

  // Waits, then hands over the captures or the error that stopped the job. Once only.
  Expected<Captures> take();

 private:
  std::shared_ptr<std::atomic<bool>> cancelled_;
  std::future<Expected<Captures>> result_;
};

}  // namespace fiatlux::harness
