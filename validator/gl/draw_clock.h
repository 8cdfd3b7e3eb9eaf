// The time the GL driver spends on a program, counted across a check: building it (the driver's
// compile and link, where a huge uniform array is allocated) and every draw. What `fiatlux grade
// --timeout` limits (docs/GRADING.md), because it is the student's shader that the driver works
// on then; the rest of the check's work (lint, the reference, the diagnosis) is fiatlux's own.
//
// On a software rasteriser (llvmpipe, softpipe) a draw is CPU work: the clock counts the process's
// CPU time while a draw is in progress, which a loaded machine does not inflate the way it does
// wall time. On a GPU the clock counts wall time between issuing a draw and its readback.
// A draw includes the driver's JIT compile of the shader variant it needs (llvmpipe compiles at the
// first draw), the draw itself and the wait for its pixels.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "gl/backend.h"

namespace fiatlux::gl {

class DrawClock {
 public:
  enum class Measure { ProcessCpu, Wall };

  void set_measure(Measure m) { measure_ = m; }
  Measure measure() const { return measure_; }
  void begin();  // a draw starts (not nested)
  void end();    // it returned
  // Seconds of every finished draw plus the one in progress. Safe to call from another thread
  // while a draw is running: that is how a watchdog sees a draw that never returns.
  double spent_s() const;

 private:
  int64_t now_ns() const;
  Measure measure_ = Measure::ProcessCpu;
  std::atomic<int64_t> done_ns_{0};
  std::atomic<int64_t> started_ns_{-1};  // -1: no draw in progress
};

// The measure that fits a renderer: process CPU for software rasterisers, wall time otherwise.
DrawClock::Measure measure_for(const RendererInfo& info);

// `inner` with every build and draw (build_program, draw, draw_batch) counted on `clock`, which
// must outlive it. Setting uniforms is not counted. The measure is chosen from inner's renderer.
std::unique_ptr<RenderBackend> clocked(std::unique_ptr<RenderBackend> inner, DrawClock& clock);

}  // namespace fiatlux::gl
