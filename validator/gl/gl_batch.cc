// GlBackend::draw_batch: a batch of point draws of one size drawn into tiles of one framebuffer,
// each with its own viewport and scissor, then read back once.
//
// Each draw() ends in glFinish and glReadPixels, and on llvmpipe each of those flushes the scene
// and waits for the rasteriser threads. A check draws a dozen or more point probes with one
// program and one state; in tiles they share one flush and one readback. What a tile receives is
// what a framebuffer of its own would: the viewport maps the clip volume onto the tile, the
// scissor drops what a point exactly on the tile's near edge (x_w = 0 or y_w = 0, between two
// pixel centres) would write into the neighbouring tile where a framebuffer of its own has no
// pixel (tests/unit/gl/gl_batch_test.cc), and every tile starts from the same cleared colour and
// depth. Only gl_FragCoord differs (by the tile's offset), so the caller turns
// tiles off for a shader that reads it.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

constexpr size_t kMaxPointsPerRound = 16384;  // a standard check's 16 probes of 32x32: one round

// Draws that can share one framebuffer: points of one size, state and clear colour, one
// attachment, nothing timed.
bool tileable(const std::vector<BatchDraw>& draws) {
  const DrawCall& first = draws.front().call;
  for (const BatchDraw& d : draws) {
    const DrawCall& c = d.call;
    if (c.primitive != Primitive::Points || !c.indices.empty() || c.color_attachments != 1 ||
        c.timed_repeats != 0 || c.width != first.width || c.height != first.height ||
        c.depth_test != first.depth_test || c.clear_color != first.clear_color ||
        c.capture_feedback != first.capture_feedback)
      return false;
  }
  return true;
}

std::string which(size_t k, size_t n) {
  return "draw " + std::to_string(k + 1) + " of " + std::to_string(n) + ": ";
}

}  // namespace

Expected<std::vector<BatchResult>> GlBackend::draw_batch(const std::vector<BatchDraw>& draws,
                                                         bool tiles, size_t* failed) {
  if (!tiles || draws.size() < 2 || !tileable(draws))
    return RenderBackend::draw_batch(draws, tiles, failed);
  const int w = draws.front().call.width, h = draws.front().call.height;
  for (size_t k = 0; k < draws.size(); ++k) {
    auto it = programs_.find(draws[k].call.program);
    Status s =
        it == programs_.end()
            ? Status(make_error(ErrorKind::Internal, "draw: unknown program id " +
                                                         std::to_string(draws[k].call.program)))
            : validate(draws[k].call, it->second);
    if (!s) {
      if (failed != nullptr) *failed = k;
      Error e = s.error();
      e.message = which(k, draws.size()) + e.message;
      return e;
    }
  }
  if (Status s = ensure_current(); !s) return s.error();
  // As many tiles as fit the largest framebuffer, nearly square; more draws take more rounds.
  const size_t per_row = static_cast<size_t>(max_size_ / w);
  const size_t per_col = static_cast<size_t>(max_size_ / h);
  // And few enough points per round that llvmpipe's scene (which holds every binned point's
  // set-up until the flush) stays small: one round of a thorough check's ~60 probes of 4096 points
  // raised its peak memory by 60 MB, for a saving measured in milliseconds.
  size_t most = 1;
  for (const BatchDraw& d : draws) most = std::max(most, d.call.vertex_count);
  const size_t per_round =
      std::min(per_row * per_col, std::max<size_t>(1, kMaxPointsPerRound / most));
  std::vector<BatchResult> out(draws.size());
  try {
    for (size_t begin = 0; begin < draws.size(); begin += per_round) {
      const size_t count = std::min(per_round, draws.size() - begin);
      size_t cols = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
      cols = std::clamp(cols, (count + per_col - 1) / per_col, per_row);
      if (Status s = draw_tiles(draws, begin, count, static_cast<int>(cols), out, failed); !s)
        return s.error();
    }
  } catch (const std::bad_alloc&) {
    return make_error(ErrorKind::Unavailable, "draw: out of memory for the batch's readback");
  }
  return out;
}

namespace {

// Each tile back into an image of its own, row 0 at the bottom as draw() returns it, with its
// range of the batch's transform feedback.
void split_tiles(const std::vector<float>& image, int width, int w, int h, int cols,
                 const std::vector<float>& feedback, const std::vector<size_t>& feedback_at,
                 size_t begin, size_t count, std::vector<BatchResult>& out) {
  const size_t row = static_cast<size_t>(w) * 4;
  for (size_t j = 0; j < count; ++j) {
    Readback& r = out[begin + j].readback;
    r.width = w;
    r.height = h;
    r.attachments.assign(1, std::vector<float>(row * static_cast<size_t>(h)));
    const size_t ox = (j % static_cast<size_t>(cols)) * static_cast<size_t>(w);
    const size_t oy = (j / static_cast<size_t>(cols)) * static_cast<size_t>(h);
    for (size_t y = 0; y < static_cast<size_t>(h); ++y)
      std::copy_n(&image[((oy + y) * static_cast<size_t>(width) + ox) * 4], row,
                  &r.attachments[0][y * row]);
    r.feedback.assign(feedback.begin() + static_cast<std::ptrdiff_t>(feedback_at[j]),
                      feedback.begin() + static_cast<std::ptrdiff_t>(feedback_at[j + 1]));
  }
}

}  // namespace

std::vector<size_t> GlBackend::feedback_layout(const std::vector<BatchDraw>& draws, size_t begin,
                                               size_t count, size_t* captured_vertices) {
  std::vector<size_t> feedback_at(count + 1, 0);
  *captured_vertices = 0;
  for (size_t j = 0; j < count; ++j) {
    const DrawCall& c = draws[begin + j].call;
    const size_t floats =
        c.capture_feedback && c.vertex_count > 0
            ? static_cast<size_t>(programs_.at(c.program).feedback_floats) * c.vertex_count
            : 0;
    if (floats > 0) *captured_vertices += c.vertex_count;
    feedback_at[j + 1] = feedback_at[j] + floats;
  }
  return feedback_at;
}

Status GlBackend::draw_tile(const BatchDraw& draw, int ox, int oy, size_t feedback_from,
                            size_t floats, BatchResult& out) {
  const DrawCall& c = draw.call;
  Program& program = programs_.at(c.program);
  for (const auto& [name, value] : draw.uniforms)
    if (!set_uniform(c.program, name, value)) out.unset.push_back(name);
  use_program(program.name);
  bind_textures(program);
  bind_blocks(program);
  if (Status s = bind_inputs(c); !s) return s;
  gl_->Viewport(ox, oy, c.width, c.height);
  gl_->Scissor(ox, oy, c.width, c.height);
  if (c.vertex_count == 0) return ok_status();  // the cleared tile is the answer
  if (floats > 0) {
    gl_->BindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_buffer_,
                         static_cast<GLintptr>(feedback_from * sizeof(float)),
                         static_cast<GLsizeiptr>(floats * sizeof(float)));
    gl_->BeginTransformFeedback(GL_POINTS);
  }
  issue_draw(c);
  if (floats > 0) gl_->EndTransformFeedback();
  return check("glDrawArrays (in tiles)");
}

Status GlBackend::read_feedback(size_t captured_vertices, std::vector<float>& feedback) {
  GLuint written = 0;
  gl_->GetQueryObjectuiv(feedback_query_, GL_QUERY_RESULT, &written);
  if (written != captured_vertices) {
    return make_error(ErrorKind::Internal, "transform feedback wrote " + std::to_string(written) +
                                               " of " + std::to_string(captured_vertices) +
                                               " vertices");
  }
  gl_->BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_buffer_);
  return read_buffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback.size() * sizeof(float), feedback.data(),
                     "reading the transform feedback");
}

Status GlBackend::draw_tiles(const std::vector<BatchDraw>& draws, size_t begin, size_t count,
                             int cols, std::vector<BatchResult>& out, size_t* failed) {
  const DrawCall& first = draws[begin].call;
  const int w = first.width, h = first.height;
  const int rows =
      static_cast<int>((count + static_cast<size_t>(cols) - 1) / static_cast<size_t>(cols));
  const int width = cols * w, height = rows * h;
  // However this returns (an error, or bad_alloc from a uniform's bookkeeping), the scissor goes
  // off and the feedback query ends: draw() assumes neither.
  struct Restore {
    GlBackend& self;
    bool query = false;
    ~Restore() {
      self.gl_->Disable(GL_SCISSOR_TEST);
      if (query) self.gl_->EndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    }
  } restore{*this};
  auto fail = [&](size_t k, Status s) {
    if (failed != nullptr) *failed = k;
    Error e = s.error();
    e.message = which(k, draws.size()) + e.message;
    drain_errors();
    return Status(e);
  };
  drain_errors();
  gl_->Disable(GL_SCISSOR_TEST);  // glClear obeys the scissor: clear every tile first
  if (Status s = bind_and_clear(width, height, first); !s) return fail(begin, s);

  // Transform feedback: one buffer, each draw capturing into its own range of it.
  size_t captured_vertices = 0;
  const std::vector<size_t> feedback_at = feedback_layout(draws, begin, count, &captured_vertices);
  if (feedback_at[count] > 0) {
    gl_->BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_buffer_);
    gl_->BufferData(GL_TRANSFORM_FEEDBACK_BUFFER,
                    static_cast<GLsizeiptr>(feedback_at[count] * sizeof(float)), nullptr,
                    GL_STREAM_READ);
    gl_->BeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, feedback_query_);
    restore.query = true;
  }
  gl_->Enable(GL_SCISSOR_TEST);
  for (size_t j = 0; j < count; ++j) {
    const int ox = static_cast<int>(j % static_cast<size_t>(cols)) * w;
    const int oy = static_cast<int>(j / static_cast<size_t>(cols)) * h;
    if (Status s = draw_tile(draws[begin + j], ox, oy, feedback_at[j],
                             feedback_at[j + 1] - feedback_at[j], out[begin + j]);
        !s)
      return fail(begin + j, s);
  }
  gl_->Disable(GL_SCISSOR_TEST);
  if (restore.query) gl_->EndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
  restore.query = false;
  gl_->Finish();

  std::vector<float> image(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  gl_->ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_->ReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, image.data());
  if (Status s = check("glReadPixels"); !s) return fail(begin, s);
  std::vector<float> feedback(feedback_at[count]);
  if (!feedback.empty()) {
    if (Status s = read_feedback(captured_vertices, feedback); !s) return fail(begin, s);
  }
  split_tiles(image, width, w, h, cols, feedback, feedback_at, begin, count, out);
  return ok_status();
}

}  // namespace fiatlux::gl
