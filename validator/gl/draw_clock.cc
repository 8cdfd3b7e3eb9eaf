#include "gl/draw_clock.h"

#include <time.h>

#include <string>

namespace fiatlux::gl {
namespace {

class ClockedBackend final : public RenderBackend {
 public:
  ClockedBackend(std::unique_ptr<RenderBackend> inner, DrawClock& clock)
      : inner_(std::move(inner)), clock_(clock) {}

  const RendererInfo& info() const override { return inner_->info(); }
  ProgramBuild build_program(const ProgramSource& source) override {
    Timed t(clock_);
    return inner_->build_program(source);
  }
  bool set_uniform(ProgramId program, const std::string& name, const UniformValue& value) override {
    return inner_->set_uniform(program, name, value);
  }
  Expected<Readback> draw(const DrawCall& call) override {
    Timed t(clock_);
    return inner_->draw(call);
  }
  Expected<std::vector<BatchResult>> draw_batch(const std::vector<BatchDraw>& draws, bool tiles,
                                                size_t* failed) override {
    Timed t(clock_);
    return inner_->draw_batch(draws, tiles, failed);
  }

 private:
  struct Timed {
    explicit Timed(DrawClock& c) : clock(c) { clock.begin(); }
    ~Timed() { clock.end(); }
    DrawClock& clock;
  };
  std::unique_ptr<RenderBackend> inner_;
  DrawClock& clock_;
};

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

int64_t DrawClock::now_ns() const {
  timespec ts{};
  ::clock_gettime(measure_ == Measure::Wall ? CLOCK_MONOTONIC : CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void DrawClock::begin() { started_ns_.store(now_ns()); }

void DrawClock::end() {
  const int64_t started = started_ns_.exchange(-1);
  if (started >= 0) done_ns_.fetch_add(now_ns() - started);
}

double DrawClock::spent_s() const {
  int64_t ns = done_ns_.load();
  const int64_t started = started_ns_.load();
  if (started >= 0) ns += now_ns() - started;
  return static_cast<double>(ns) / 1e9;
}

DrawClock::Measure measure_for(const RendererInfo& info) {
  const bool software = contains(info.renderer, "llvmpipe") ||
                        contains(info.renderer, "softpipe") || info.backend == "stub" ||
                        info.device == "software";
  return software ? DrawClock::Measure::ProcessCpu : DrawClock::Measure::Wall;
}

std::unique_ptr<RenderBackend> clocked(std::unique_ptr<RenderBackend> inner, DrawClock& clock) {
  clock.set_measure(measure_for(inner->info()));
  return std::make_unique<ClockedBackend>(std::move(inner), clock);
}

}  // namespace fiatlux::gl
