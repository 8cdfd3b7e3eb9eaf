// GlBackend::draw: one draw into RGBA32F attachments and its readback.
//
// llvmpipe compiles a new variant of the pipeline for each new combination of program and state,
// which costs far more than the draw itself. So the objects (VAO, buffers, framebuffers) live as
// long as the backend, buffers are refilled rather than recreated, and the fixed state is set
// once in init_gl; a draw only sets what DrawCall varies.
#include <glad/gl.h>

#include <algorithm>
#include <new>
#include <string>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

constexpr size_t kMaxTargets = 4;  // framebuffer sizes kept alive at once

Error bad_call(const std::string& what) {
  // A malformed DrawCall is the toolkit's bug, not the user's.
  return make_error(ErrorKind::Internal, "draw: " + what);
}

}  // namespace

Status GlBackend::validate(const DrawCall& call, const Program& program) const {
  if (call.width <= 0 || call.height <= 0 || call.width > max_size_ || call.height > max_size_) {
    return bad_call("framebuffer size " + std::to_string(call.width) + "x" +
                    std::to_string(call.height) + " outside 1.." + std::to_string(max_size_));
  }
  if (call.color_attachments < 1 || call.color_attachments > max_attachments_) {
    return bad_call(std::to_string(call.color_attachments) +
                    " colour attachments, the driver "
                    "allows 1.." +
                    std::to_string(max_attachments_));
  }
  for (const VertexInput& in : call.inputs) {
    if (in.location < 0) continue;
    if (in.location >= max_attribs_) {
      return bad_call("attribute location " + std::to_string(in.location) + " beyond " +
                      "GL_MAX_VERTEX_ATTRIBS");
    }
    if (in.components < 1 || in.components > 4) {
      return bad_call("attribute location " + std::to_string(in.location) + " has " +
                      std::to_string(in.components) + " components");
    }
    if (in.data.size() < static_cast<size_t>(in.components) * call.vertex_count) {
      return bad_call("attribute location " + std::to_string(in.location) + " has data for " +
                      "fewer than " + std::to_string(call.vertex_count) + " vertices");
    }
  }
  for (uint32_t i : call.indices) {
    if (i >= call.vertex_count) return bad_call("index " + std::to_string(i) + " out of range");
  }
  if (!call.indices.empty() && call.primitive != Primitive::Triangles) {
    return bad_call("indices are for triangles only");
  }
  if (call.capture_feedback) {
    if (call.timed_repeats > 0) return bad_call("a timed draw cannot capture feedback");
    if (call.primitive != Primitive::Points || !call.indices.empty()) {
      return bad_call("feedback capture needs points without indices");
    }
    if (program.feedback_floats == 0) {
      return bad_call("feedback capture asked of a program linked without feedback varyings");
    }
  }
  if (call.vertex_count > static_cast<size_t>(INT32_MAX) ||
      call.indices.size() > static_cast<size_t>(INT32_MAX)) {
    return bad_call("too many vertices");
  }
  return ok_status();
}

void GlBackend::destroy_target(Target& t) {
  if (!t.colors.empty()) {
    gl_->DeleteTextures(static_cast<GLsizei>(t.colors.size()), t.colors.data());
  }
  if (t.depth != 0) gl_->DeleteRenderbuffers(1, &t.depth);
  gl_->DeleteFramebuffers(1, &t.fbo);
  t = Target{};
}

Expected<GlBackend::Target*> GlBackend::target(int width, int height, int attachments, bool depth) {
  auto it = std::find_if(targets_.begin(), targets_.end(),
                         [&](const Target& t) { return t.width == width && t.height == height; });
  if (it == targets_.end()) {
    if (targets_.size() >= kMaxTargets) {
      destroy_target(targets_.front());
      targets_.erase(targets_.begin());
    }
    Target t;
    t.width = width;
    t.height = height;
    gl_->GenFramebuffers(1, &t.fbo);
    targets_.push_back(t);
    it = targets_.end() - 1;
  }
  Target& t = *it;
  gl_->BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  bool changed = false;
  while (static_cast<int>(t.colors.size()) < attachments) {
    GLuint tex = 0;
    gl_->GenTextures(1, &tex);
    gl_->BindTexture(GL_TEXTURE_2D, tex);
    gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    const GLenum point = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(t.colors.size());
    gl_->FramebufferTexture2D(GL_FRAMEBUFFER, point, GL_TEXTURE_2D, tex, 0);
    t.colors.push_back(tex);
    changed = true;
  }
  if (depth && t.depth == 0) {
    gl_->GenRenderbuffers(1, &t.depth);
    gl_->BindRenderbuffer(GL_RENDERBUFFER, t.depth);
    gl_->RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    gl_->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    changed = true;
  }
  Status s = check("creating the framebuffer (glTexImage2D, glRenderbufferStorage)");
  if (s && changed) {
    GLenum status = gl_->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      s = make_error(ErrorKind::Internal, "glCheckFramebufferStatus: framebuffer incomplete (" +
                                              std::to_string(status) + ")");
    }
  }
  if (!s) {
    // Half-made (out of memory, most likely): forget it so the next draw starts afresh.
    destroy_target(t);
    targets_.erase(it);
    return s.error();
  }
  return &t;
}

Status GlBackend::bind_inputs(const DrawCall& call) {
  // The VAO stays bound for the backend's life; attribute arrays a previous draw enabled and
  // this one does not feed fall back to the generic value (0,0,0,1).
  std::vector<bool> used(enabled_.size(), false);
  bool vertex_array = false, normal_array = false;
  for (const VertexInput& in : call.inputs) {
    if (in.fixed != FixedArray::None) {
      if (info_.api != ContextApi::Compatibility) continue;  // no such input outside legacy GLSL
      bind_fixed_array(in, call.vertex_count);
      (in.fixed == FixedArray::Vertex ? vertex_array : normal_array) = true;
      continue;
    }
    if (in.location < 0) continue;  // the program has no such attribute
    const size_t loc = static_cast<size_t>(in.location);
    if (vbos_[loc] == 0) gl_->GenBuffers(1, &vbos_[loc]);
    gl_->BindBuffer(GL_ARRAY_BUFFER, vbos_[loc]);
    const size_t floats = static_cast<size_t>(in.components) * call.vertex_count;
    gl_->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats * sizeof(float)),
                    in.data.data(), GL_STREAM_DRAW);
    gl_->VertexAttribPointer(static_cast<GLuint>(loc), in.components, GL_FLOAT, GL_FALSE, 0,
                             nullptr);
    if (!enabled_[loc]) gl_->EnableVertexAttribArray(static_cast<GLuint>(loc));
    used[loc] = enabled_[loc] = true;
  }
  for (size_t loc = 0; loc < enabled_.size(); ++loc) {
    if (enabled_[loc] && !used[loc]) {
      gl_->DisableVertexAttribArray(static_cast<GLuint>(loc));
      enabled_[loc] = false;
    }
  }
  if (info_.api == ContextApi::Compatibility) {
    if (!vertex_array) gl_->DisableClientState(GL_VERTEX_ARRAY);
    if (!normal_array) gl_->DisableClientState(GL_NORMAL_ARRAY);
  }
  if (Status s = check("uploading vertex inputs (glBufferData, glVertexAttribPointer)"); !s) {
    return s;
  }
  if (!call.indices.empty()) {
    gl_->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
    gl_->BufferData(GL_ELEMENT_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(call.indices.size() * sizeof(uint32_t)),
                    call.indices.data(), GL_STREAM_DRAW);
    if (Status s = check("uploading indices (glBufferData)"); !s) return s;
  }
  return ok_status();
}

void GlBackend::bind_fixed_array(const VertexInput& in, size_t vertex_count) {
  const bool vertex = in.fixed == FixedArray::Vertex;
  unsigned& buffer = vertex ? fixed_vertex_buffer_ : fixed_normal_buffer_;
  if (buffer == 0) gl_->GenBuffers(1, &buffer);
  gl_->BindBuffer(GL_ARRAY_BUFFER, buffer);
  const size_t floats = static_cast<size_t>(in.components) * vertex_count;
  gl_->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats * sizeof(float)), in.data.data(),
                  GL_STREAM_DRAW);
  if (vertex) {
    gl_->VertexPointer(in.components, GL_FLOAT, 0, nullptr);
    gl_->EnableClientState(GL_VERTEX_ARRAY);
  } else {
    gl_->NormalPointer(GL_FLOAT, 0, nullptr);  // gl_Normal has three components
    gl_->EnableClientState(GL_NORMAL_ARRAY);
  }
}

Expected<Readback> GlBackend::draw(const DrawCall& call) {
  auto it = programs_.find(call.program);
  if (it == programs_.end()) {
    return bad_call("unknown program id " + std::to_string(call.program));
  }
  if (Status s = validate(call, it->second); !s) return s.error();
  if (Status s = ensure_current(); !s) return s.error();
  drain_errors();
  try {
    return draw_current(call, it->second);
  } catch (const std::bad_alloc&) {
    // Readback of a large framebuffer is the one big allocation; no exception may escape.
    return make_error(ErrorKind::Unavailable, "draw: out of memory for " +
                                                  std::to_string(call.width) + "x" +
                                                  std::to_string(call.height) + " readback");
  }
}

Status GlBackend::bind_and_clear(int width, int height, const DrawCall& call) {
  Expected<Target*> t = target(width, height, call.color_attachments, call.depth_test);
  if (!t) return t.error();
  GLenum buffers[32];
  const int n = std::min(call.color_attachments, 32);
  for (int k = 0; k < n; ++k) buffers[k] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k);
  gl_->DrawBuffers(n, buffers);
  gl_->Viewport(0, 0, width, height);
  if (call.depth_test) {
    gl_->Enable(GL_DEPTH_TEST);
    gl_->DepthMask(GL_TRUE);
  } else {
    gl_->Disable(GL_DEPTH_TEST);
  }
  gl_->ClearColor(call.clear_color[0], call.clear_color[1], call.clear_color[2],
                  call.clear_color[3]);
  gl_->ClearDepthf(1.0f);
  gl_->Clear(GL_COLOR_BUFFER_BIT | (call.depth_test ? GL_DEPTH_BUFFER_BIT : 0u));
  return check("clearing the framebuffer (glDrawBuffers, glClear)");
}

Expected<Readback> GlBackend::draw_current(const DrawCall& call, const Program& program) {
  if (Status s = bind_and_clear(call.width, call.height, call); !s) return s.error();

  use_program(program.name);
  bind_textures(program);
  bind_blocks(program);
  if (Status s = bind_inputs(call); !s) return s.error();

  // Nothing to draw: the cleared image (and an empty capture) is the answer. GL would reject
  // transform feedback into a zero-sized buffer.
  const bool empty = call.vertex_count == 0;
  const bool capture = call.capture_feedback && !empty;
  const size_t feedback_floats =
      capture ? static_cast<size_t>(program.feedback_floats) * call.vertex_count : 0;
  if (capture) {
    gl_->BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_buffer_);
    gl_->BufferData(GL_TRANSFORM_FEEDBACK_BUFFER,
                    static_cast<GLsizeiptr>(feedback_floats * sizeof(float)), nullptr,
                    GL_STREAM_READ);
    gl_->BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_buffer_);
    gl_->BeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, feedback_query_);
    gl_->BeginTransformFeedback(GL_POINTS);
    if (Status s = check("glBeginTransformFeedback"); !s) {
      gl_->EndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
      drain_errors();
      return s.error();
    }
  }
  // A timed call is drawn timed_repeats times, each timed (gl_timing.cc); the readback holds the
  // last. validate() keeps feedback capture and timing apart.
  DrawTiming timing;
  if (call.timed_repeats > 0 && !empty && !capture) {
    auto timed = time_draws(call);
    if (!timed) return timed.error();
    timing = *timed;
  } else if (!empty) {
    issue_draw(call);
  }
  Status drawn = check(call.indices.empty() ? "glDrawArrays" : "glDrawElements");
  if (capture) {
    gl_->EndTransformFeedback();
    gl_->EndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    if (drawn) drawn = check("glEndTransformFeedback");
  }
  if (!drawn) return drawn.error();
  gl_->Finish();

  Readback out;
  out.width = call.width;
  out.height = call.height;
  const size_t pixels = static_cast<size_t>(call.width) * static_cast<size_t>(call.height);
  out.attachments.resize(static_cast<size_t>(call.color_attachments));
  for (int k = 0; k < call.color_attachments; ++k) {
    std::vector<float>& px = out.attachments[static_cast<size_t>(k)];
    px.resize(pixels * 4);
    gl_->ReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k));
    gl_->ReadPixels(0, 0, call.width, call.height, GL_RGBA, GL_FLOAT, px.data());
  }
  if (Status s = check("glReadPixels"); !s) return s.error();

  if (capture) {
    GLuint written = 0;
    gl_->GetQueryObjectuiv(feedback_query_, GL_QUERY_RESULT, &written);
    if (written != call.vertex_count) {
      return make_error(ErrorKind::Internal, "transform feedback wrote " + std::to_string(written) +
                                                 " of " + std::to_string(call.vertex_count) +
                                                 " vertices");
    }
    out.feedback.resize(feedback_floats);
    if (Status s = read_buffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_floats * sizeof(float),
                               out.feedback.data(), "reading the transform feedback");
        !s)
      return s.error();
  }
  out.timing = timing;
  return out;
}

void GlBackend::issue_draw(const DrawCall& call) {
  const GLsizei count = static_cast<GLsizei>(call.vertex_count);
  if (call.primitive == Primitive::Points) {
    gl_->DrawArrays(GL_POINTS, 0, count);
  } else if (call.indices.empty()) {
    gl_->DrawArrays(GL_TRIANGLES, 0, count);
  } else {
    gl_->DrawElements(GL_TRIANGLES, static_cast<GLsizei>(call.indices.size()), GL_UNSIGNED_INT,
                      nullptr);
  }
}

}  // namespace fiatlux::gl
