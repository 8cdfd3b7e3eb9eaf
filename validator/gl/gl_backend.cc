// GlBackend: context switching, loading, info, uniforms. Programs are in gl_program.cc, drawing
// in gl_draw.cc.
#include "gl/internal/gl_backend.h"
#include "gl/internal/factories.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace fiatlux::gl {
namespace {

// The backend whose context this thread made current last (see gl_backend.h).
thread_local GlBackend* t_current = nullptr;

const char* gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "unknown GL error";
  }
}

std::string gl_string(const GladGLContext& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

bool has_gl_extension(const GladGLContext& gl, const char* name) {
  GLint n = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint k = 0; k < n; ++k) {
    const auto* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, k));
    if (e != nullptr && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

}  // namespace

GlBackend::GlBackend() : gl_(std::make_unique<GladGLContext>()) {}

GlBackend::~GlBackend() {
  // Derived destructors have called shutdown_gl(); this only guards against a dangling pointer.
  if (t_current == this) t_current = nullptr;
}

Status GlBackend::ensure_current() {
  if (t_current == this) return ok_status();
  if (t_current != nullptr) t_current->release_current();
  t_current = nullptr;
  Status s = make_current();
  if (!s) return s;
  t_current = this;
  return ok_status();
}

void GlBackend::drain_errors() {
  // glGetError can hold several flags; a bounded loop in case a lost context keeps reporting.
  for (int i = 0; i < 16 && gl_->GetError() != GL_NO_ERROR; ++i) {
  }
}

Status GlBackend::check(const char* call) {
  GLenum e = gl_->GetError();
  if (e == GL_NO_ERROR) return ok_status();
  drain_errors();
  return make_error(ErrorKind::Internal, std::string(call) + " failed (" + gl_error_name(e) + ")");
}

Status GlBackend::init_gl(RendererInfo base, const char* what, GlProcLoader load) {
  Status s = ensure_current();
  if (!s) return s;
  int version = gladLoadGLContext(gl_.get(), load);
  if (version == 0) {
    return make_error(ErrorKind::Unavailable,
                      std::string(what) + ": could not load the GL entry points (glGetString)");
  }
  int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
  es_ = base.api == ContextApi::ES;
  if (major * 10 + minor < (es_ ? 30 : 33)) {
    // glad left the 3.x entry points NULL: shutdown_gl must not call them.
    return make_error(ErrorKind::Unavailable,
                      std::string(what) + ": got OpenGL " + std::string(es_ ? "ES " : "") +
                          std::to_string(major) + "." + std::to_string(minor) + ", need " +
                          context_api_words(base.api));
  }
  // glad loads by the context's version number: an ES 3.x context leaves the desktop 4.1 entry
  // point glClearDepthf, which ES 3.0 has, unloaded.
  if (gl_->ClearDepthf == nullptr)
    gl_->ClearDepthf = reinterpret_cast<PFNGLCLEARDEPTHFPROC>(load("glClearDepthf"));
  loaded_ = true;
  info_ = std::move(base);
  info_.vendor = gl_string(*gl_, GL_VENDOR);
  info_.renderer = gl_string(*gl_, GL_RENDERER);
  info_.version = gl_string(*gl_, GL_VERSION);

  GLint tex = 0, rb = 0, dims[2] = {0, 0}, draw_buffers = 0, attachments = 0;
  gl_->GetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
  gl_->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
  gl_->GetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  gl_->GetIntegerv(GL_MAX_DRAW_BUFFERS, &draw_buffers);
  gl_->GetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &attachments);
  gl_->GetIntegerv(GL_MAX_VERTEX_ATTRIBS, &max_attribs_);
  gl_->GetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &max_units_);
  max_size_ = std::min({tex, rb, dims[0], dims[1]});
  // 32: draw() keeps its glDrawBuffers list on the stack; no driver offers more than 8 today.
  max_attachments_ = std::min({draw_buffers, attachments, 32});

  if (es_ && !has_gl_extension(*gl_, "GL_EXT_color_buffer_float")) {
    return make_error(ErrorKind::Unavailable,
                      std::string(what) +
                          ": this OpenGL ES context cannot render to float framebuffers (no "
                          "GL_EXT_color_buffer_float)");
  }
  // State that never changes afterwards, set once so draws change as little as possible.
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 4);
  if (!es_) {
    // ES reads float framebuffers unclamped and draws points of the size the shader writes
    // (one pixel when it writes none, as Mesa does); desktop GL needs telling.
    gl_->ClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);  // read back negative and > 1 unchanged
    gl_->PointSize(1.0f);                            // one pixel per point: one sample per vertex
    gl_->Disable(GL_PROGRAM_POINT_SIZE);             // a shader's gl_PointSize must not change that
  }
  gl_->Disable(GL_DITHER);
  gl_->Disable(GL_BLEND);
  gl_->Disable(GL_CULL_FACE);           // student meshes may wind either way
  gl_->Disable(GL_RASTERIZER_DISCARD);  // feedback capture still rasterises the colour
  // LEQUAL, not LESS: a point probe drawn with the depth test (see DrawCall::depth_test) at the
  // far plane (window z = 1, the cleared depth) still lands.
  gl_->DepthFunc(GL_LEQUAL);
  gl_->GenVertexArrays(1, &vao_);
  gl_->BindVertexArray(vao_);
  gl_->GenBuffers(1, &index_buffer_);
  gl_->GenBuffers(1, &feedback_buffer_);
  gl_->GenQueries(1, &feedback_query_);
  vbos_.assign(static_cast<size_t>(std::max(max_attribs_, 0)), 0);
  enabled_.assign(vbos_.size(), false);
  Status c = check("initial GL state");
  if (!c) {
    return make_error(ErrorKind::Unavailable, std::string(what) + ": " + c.error().message);
  }
  return ok_status();
}

void GlBackend::shutdown_gl() {
  if (loaded_ && ensure_current()) {
    for (auto& [id, p] : programs_) gl_->DeleteProgram(p.name);
    for (Target& t : targets_) destroy_target(t);
    for (unsigned b : vbos_) {
      if (b != 0) gl_->DeleteBuffers(1, &b);
    }
    for (unsigned b : {fixed_vertex_buffer_, fixed_normal_buffer_})
      if (b != 0) gl_->DeleteBuffers(1, &b);
    gl_->DeleteBuffers(1, &index_buffer_);
    gl_->DeleteBuffers(1, &feedback_buffer_);
    gl_->DeleteQueries(1, &feedback_query_);
    gl_->DeleteVertexArrays(1, &vao_);
    for (const auto& [key, tex] : textures_) gl_->DeleteTextures(1, &tex);
    for (auto& [id, p] : programs_)
      for (auto& [index, b] : p.blocks) gl_->DeleteBuffers(1, &b.buffer);
  }
  programs_.clear();
  targets_.clear();
  textures_.clear();
  loaded_ = false;
  if (t_current == this) {
    release_current();
    t_current = nullptr;
  }
}

void GlBackend::use_program(unsigned name) {
  if (current_program_ == name) return;
  gl_->UseProgram(name);
  current_program_ = name;
}

int GlBackend::uniform_location(Program& program, const std::string& name) {
  auto it = program.locations.find(name);
  if (it != program.locations.end()) return it->second;
  int loc = gl_->GetUniformLocation(program.name, name.c_str());
  program.locations.emplace(name, loc);
  return loc;
}

bool GlBackend::set_uniform(ProgramId id, const std::string& name, const UniformValue& value) {
  auto it = programs_.find(id);
  if (it == programs_.end() || value.count < 1 || !ensure_current()) return false;
  const bool ints = value.type == ValueType::Bool || value.type == ValueType::Int;
  const size_t needed =
      static_cast<size_t>(value_type_components(value.type)) * static_cast<size_t>(value.count);
  if ((ints ? value.i.size() : value.f.size()) < needed) return false;
  drain_errors();
  // Derived by a compatibility context from the two matrices it loads: nothing to send.
  if (name == "gl_NormalMatrix" || name == "gl_ModelViewProjectionMatrix")
    return info_.api == ContextApi::Compatibility;
  // The fixed-function lights, material and light model (gl_fixed_function.cc).
  bool fixed_function = false;
  const bool fixed_set = set_fixed_function(name, value, &fixed_function);
  if (fixed_function) return fixed_set;
  if (name == kModelViewMatrix || name == kProjectionMatrix) {
    if (info_.api != ContextApi::Compatibility || value.type != ValueType::Mat4) return false;
    gl_->MatrixMode(name == kModelViewMatrix ? GL_MODELVIEW : GL_PROJECTION);
    gl_->LoadMatrixf(value.f.data());
    if (gl_->GetError() == GL_NO_ERROR) return true;
    drain_errors();
    return false;
  }
  const int loc = uniform_location(it->second, name);
  if (loc < 0) return set_block_member(it->second, name, value);  // or no uniform at all
  if (value.type == ValueType::Sampler2D || value.type == ValueType::SamplerCube ||
      value.type == ValueType::Sampler2DShadow)
    return set_sampler(it->second, loc, value);
  use_program(it->second.name);
  const GLsizei n = value.count;
  const GLint* iv = value.i.data();
  const GLfloat* fv = value.f.data();
  switch (value.type) {
    case ValueType::Bool:  // GLSL bools are set through the int entry point
    case ValueType::Int: gl_->Uniform1iv(loc, n, iv); break;
    case ValueType::Float: gl_->Uniform1fv(loc, n, fv); break;
    case ValueType::Vec2: gl_->Uniform2fv(loc, n, fv); break;
    case ValueType::Vec3: gl_->Uniform3fv(loc, n, fv); break;
    case ValueType::Vec4: gl_->Uniform4fv(loc, n, fv); break;
    case ValueType::Mat3: gl_->UniformMatrix3fv(loc, n, GL_FALSE, fv); break;  // column-major
    case ValueType::Mat4: gl_->UniformMatrix4fv(loc, n, GL_FALSE, fv); break;
    case ValueType::Sampler2D:
    case ValueType::SamplerCube:
    case ValueType::Sampler2DShadow: break;  // set_sampler above
  }
  if (gl_->GetError() == GL_NO_ERROR) return true;
  drain_errors();
  return false;
}

Status GlBackend::read_buffer(unsigned target, size_t bytes, void* into, const char* what) {
  if (!es_) {
    gl_->GetBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), into);
    return check(what);
  }
  void* mapped = gl_->MapBufferRange(target, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_READ_BIT);
  if (mapped != nullptr) std::memcpy(into, mapped, bytes);
  gl_->UnmapBuffer(target);
  return check(what);
}

}  // namespace fiatlux::gl
