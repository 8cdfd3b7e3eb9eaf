// gl::DrawClock and gl::clocked(): the time spent in draws, counted around every draw of any
// backend and readable from another thread while a draw runs (the grade child's watchdog).
#include <gtest/gtest.h>

#include <time.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "gl/draw_clock.h"
#include "gl/stub_backend.h"

namespace fiatlux::gl {
namespace {

double thread_cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) / 1e9;
}

// A stub program that burns `busy_ms` of CPU time per vertex (a shader that is slow to finish):
// CPU time, so that a loaded machine does not make the draw count for less.
StubShader busy_shader(int busy_ms, std::atomic<bool>* started = nullptr) {
  return [busy_ms, started](const StubUniforms&, const StubAttributes&) {
    if (started) *started = true;
    const double until = thread_cpu_s() + busy_ms / 1000.0;
    volatile double x = 0;
    while (thread_cpu_s() < until) x = x + 1;
    return StubVertex{};
  };
}

DrawCall one_point(ProgramId program) {
  DrawCall call;
  call.program = program;
  call.width = call.height = 4;
  call.vertex_count = 1;
  call.inputs = {VertexInput{0, 3, {0.0f, 0.0f, 0.0f}}};
  return call;
}

TEST(DrawClock, CountsTheBuildsAndTheDraws) {
  DrawClock clock;
  auto backend = clocked(make_stub_backend(busy_shader(30)), clock);
  EXPECT_EQ(clock.measure(), DrawClock::Measure::ProcessCpu);  // the stub is software
  const auto build = backend->build_program({});
  ASSERT_TRUE(build.ok);
  const double built = clock.spent_s();  // the build counts; setting uniforms does not
  UniformValue one_float;
  one_float.f = {1.0f};
  EXPECT_TRUE(backend->set_uniform(build.id, "x", one_float));
  EXPECT_EQ(clock.spent_s(), built);
  ASSERT_TRUE(backend->draw(one_point(build.id)).ok());
  const double one = clock.spent_s() - built;
  EXPECT_GE(one, 0.03);
  EXPECT_LT(one, 5.0);
  std::vector<BatchDraw> batch(2);
  for (auto& b : batch) b.call = one_point(build.id);
  ASSERT_TRUE(backend->draw_batch(batch, true).ok());
  EXPECT_GE(clock.spent_s(), built + one + 0.06);  // both draws of the batch, once each
  EXPECT_EQ(backend->info().backend, "stub");
}

TEST(DrawClock, ADrawInProgressIsSeenFromAnotherThread) {
  DrawClock clock;
  std::atomic<bool> started{false};
  auto backend = clocked(make_stub_backend(busy_shader(400, &started)), clock);
  const auto build = backend->build_program({});
  double seen = 0;
  std::thread watcher([&] {
    while (!started) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    seen = clock.spent_s();  // the draw has not returned yet
  });
  ASSERT_TRUE(backend->draw(one_point(build.id)).ok());
  watcher.join();
  EXPECT_GT(seen, 0.05);
  EXPECT_LT(seen, clock.spent_s());
}

TEST(DrawClock, TheMeasureFollowsTheRenderer) {
  RendererInfo info;
  info.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  EXPECT_EQ(measure_for(info), DrawClock::Measure::ProcessCpu);
  info.renderer = "NVIDIA H100 80GB HBM3/PCIe/SSE2";
  info.backend = "egl-device";
  EXPECT_EQ(measure_for(info), DrawClock::Measure::Wall);
}

}  // namespace
}  // namespace fiatlux::gl
