// GlBackend::time_draws: the cost of one draw, for the informative shader cost of a check.
//
// Each repeat clears, waits for the driver to be idle (glFinish), then issues the same draw inside
// a GL_TIME_ELAPSED query and waits again. The wall time is the caller's clock between the two
// glFinish calls; the time query is the driver's own account. Medians over the repeats; the last
// repeat's image is the call's readback. A state never drawn before pays its JIT compile in the
// first repeat: callers draw it once first (the harness times the mesh probe it has drawn), and
// the median of three drops one such repeat in any case. No occlusion query (GL_SAMPLES_PASSED): llvmpipe compiles a new fragment
// variant for a draw that counts samples (measured: +30 ms of JIT on the first timed draw of a
// Phong pair), so the caller counts covered pixels in the readback instead.
#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

Expected<DrawTiming> GlBackend::time_draws(const DrawCall& call) {
  using Clock = std::chrono::steady_clock;
  DrawTiming out;
  GLuint timer = 0;
  gl_->GenQueries(1, &timer);
  std::vector<double> wall, query;
  const GLbitfield clear = GL_COLOR_BUFFER_BIT | (call.depth_test ? GL_DEPTH_BUFFER_BIT : 0u);
  for (int r = 0; r < call.timed_repeats; ++r) {
    gl_->Clear(clear);
    gl_->Finish();
    const auto t0 = Clock::now();
    // OpenGL ES has no time query (GL_TIME_ELAPSED is desktop GL's): the wall time alone.
    if (!es_) gl_->BeginQuery(GL_TIME_ELAPSED, timer);
    issue_draw(call);
    if (!es_) gl_->EndQuery(GL_TIME_ELAPSED);
    gl_->Finish();
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    GLuint64 ns = 0;
    if (!es_) gl_->GetQueryObjectui64v(timer, GL_QUERY_RESULT, &ns);
    if (ns > 0) query.push_back(static_cast<double>(ns) / 1e6);
  }
  gl_->DeleteQueries(1, &timer);
  // The draws' own errors too: a timed draw that failed is the draw's failure, not "untimed".
  if (Status s = check("the timed draws (glDraw*, GL_TIME_ELAPSED queries)"); !s) return s.error();
  out.repeats = call.timed_repeats;
  out.wall_ms = median(wall);
  out.query_ms = query.size() == wall.size() ? median(query) : -1.0;
  return out;
}

}  // namespace fiatlux::gl
