// GlBackend::build_program: compile, link (with transform feedback varyings), reflect.
// Student shaders are untrusted input: every failure becomes a log and ok = false.
#include <glad/gl.h>

#include <climits>
#include <string>
#include <vector>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

// Floats (32-bit words) one value of a GL type occupies in a transform feedback buffer.
int type_words(GLenum type) {
  switch (type) {
    case GL_FLOAT:
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_BOOL: return 1;
    case GL_FLOAT_VEC2:
    case GL_INT_VEC2:
    case GL_UNSIGNED_INT_VEC2:
    case GL_DOUBLE: return 2;
    case GL_FLOAT_VEC3:
    case GL_INT_VEC3:
    case GL_UNSIGNED_INT_VEC3: return 3;
    case GL_FLOAT_VEC4:
    case GL_INT_VEC4:
    case GL_UNSIGNED_INT_VEC4:
    case GL_FLOAT_MAT2:
    case GL_DOUBLE_VEC2: return 4;
    case GL_FLOAT_MAT2x3:
    case GL_FLOAT_MAT3x2:
    case GL_DOUBLE_VEC3: return 6;
    case GL_FLOAT_MAT2x4:
    case GL_FLOAT_MAT4x2:
    case GL_DOUBLE_VEC4:
    case GL_DOUBLE_MAT2: return 8;
    case GL_FLOAT_MAT3: return 9;
    case GL_FLOAT_MAT3x4:
    case GL_FLOAT_MAT4x3:
    case GL_DOUBLE_MAT2x3:
    case GL_DOUBLE_MAT3x2: return 12;
    case GL_FLOAT_MAT4:
    case GL_DOUBLE_MAT2x4:
    case GL_DOUBLE_MAT4x2: return 16;
    case GL_DOUBLE_MAT3: return 18;
    case GL_DOUBLE_MAT3x4:
    case GL_DOUBLE_MAT4x3: return 24;
    case GL_DOUBLE_MAT4: return 32;
    default: return 0;
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

unsigned GlBackend::compile_shader(unsigned stage, const std::string& text, bool* compiled,
                                   std::string* log) {
  *compiled = false;
  if (text.size() > static_cast<size_t>(INT_MAX)) {
    *log = "fiatlux: shader source too large for glShaderSource";
    return 0;
  }
  GLuint shader = gl_->CreateShader(stage);
  if (shader == 0) {
    *log = "fiatlux: glCreateShader failed";
    return 0;
  }
  const GLchar* src = text.data();
  const GLint len = static_cast<GLint>(text.size());  // explicit length: NULs are not the end
  gl_->ShaderSource(shader, 1, &src, &len);
  gl_->CompileShader(shader);
  GLint status = GL_FALSE, log_len = 0;
  gl_->GetShaderiv(shader, GL_COMPILE_STATUS, &status);
  gl_->GetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_len);
  if (log_len > 0) {
    std::vector<GLchar> buf(static_cast<size_t>(log_len) + 1, '\0');
    GLsizei written = 0;
    gl_->GetShaderInfoLog(shader, log_len, &written, buf.data());
    log->assign(buf.data(), static_cast<size_t>(written));
  }
  *compiled = status == GL_TRUE;
  return shader;
}

bool GlBackend::link_program(unsigned program, const std::vector<std::string>& feedback,
                             std::string* log) {
  std::vector<const GLchar*> names;
  for (const std::string& n : feedback) names.push_back(n.c_str());
  // Always set, also to zero varyings: a relink must forget the previous list.
  gl_->TransformFeedbackVaryings(program, static_cast<GLsizei>(names.size()),
                                 names.empty() ? nullptr : names.data(), GL_INTERLEAVED_ATTRIBS);
  gl_->LinkProgram(program);
  GLint status = GL_FALSE, log_len = 0;
  gl_->GetProgramiv(program, GL_LINK_STATUS, &status);
  gl_->GetProgramiv(program, GL_INFO_LOG_LENGTH, &log_len);
  log->clear();
  if (log_len > 0) {
    std::vector<GLchar> buf(static_cast<size_t>(log_len) + 1, '\0');
    GLsizei written = 0;
    gl_->GetProgramInfoLog(program, log_len, &written, buf.data());
    log->assign(buf.data(), static_cast<size_t>(written));
  }
  return status == GL_TRUE;
}

void GlBackend::reflect(unsigned program, bool feedback, ProgramBuild* out) {
  GLint count = 0, max_len = 0;
  gl_->GetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  gl_->GetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &max_len);
  std::vector<GLchar> name(static_cast<size_t>(max_len > 0 ? max_len : 1) + 1, '\0');
  const GLsizei cap = static_cast<GLsizei>(name.size());
  for (GLint i = 0; i < count; ++i) {
    GLsizei len = 0;
    GLint size = 0;
    GLenum type = 0;
    gl_->GetActiveUniform(program, static_cast<GLuint>(i), cap, &len, &size, &type, name.data());
    ActiveUniform u;
    u.name.assign(name.data(), static_cast<size_t>(len));
    u.gl_type = type;
    u.size = size;
    u.location = gl_->GetUniformLocation(program, u.name.c_str());  // -1 inside uniform blocks
    out->uniforms.push_back(std::move(u));
  }

  gl_->GetProgramiv(program, GL_ACTIVE_ATTRIBUTES, &count);
  gl_->GetProgramiv(program, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, &max_len);
  name.assign(static_cast<size_t>(max_len > 0 ? max_len : 1) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei len = 0;
    GLint size = 0;
    GLenum type = 0;
    gl_->GetActiveAttrib(program, static_cast<GLuint>(i), static_cast<GLsizei>(name.size()), &len,
                         &size, &type, name.data());
    ActiveAttribute a;
    a.name.assign(name.data(), static_cast<size_t>(len));
    a.gl_type = type;
    a.location = gl_->GetAttribLocation(program, a.name.c_str());  // -1 for gl_VertexID & co.
    out->attributes.push_back(std::move(a));
  }

  if (!feedback) return;
  gl_->GetProgramiv(program, GL_TRANSFORM_FEEDBACK_VARYINGS, &count);
  gl_->GetProgramiv(program, GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH, &max_len);
  name.assign(static_cast<size_t>(max_len > 0 ? max_len : 1) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei len = 0, size = 0;
    GLenum type = 0;
    gl_->GetTransformFeedbackVarying(program, static_cast<GLuint>(i),
                                     static_cast<GLsizei>(name.size()), &len, &size, &type,
                                     name.data());
    out->feedback_components.push_back(size * type_words(type));
  }
}

ProgramBuild GlBackend::build_program(const ProgramSource& source) {
  ProgramBuild out;
  if (Status s = ensure_current(); !s) {
    out.link_log = "fiatlux: " + s.error().message;
    return out;
  }
  drain_errors();
  GLuint vs =
      compile_shader(GL_VERTEX_SHADER, source.vertex_text, &out.vertex_compiled, &out.vertex_log);
  GLuint fs = compile_shader(GL_FRAGMENT_SHADER, source.fragment_text, &out.fragment_compiled,
                             &out.fragment_log);
  GLuint program = 0;
  bool linked = false;
  bool feedback = !source.feedback_varyings.empty();
  if (out.vertex_compiled && out.fragment_compiled) {
    program = gl_->CreateProgram();
    gl_->AttachShader(program, vs);
    gl_->AttachShader(program, fs);
    linked = link_program(program, source.feedback_varyings, &out.link_log);
    if (!linked && feedback) {
      // Most likely a varying the toolkit asked for is not a vertex output of this (student)
      // shader. Link again without feedback: if that works the program can still be drawn.
      std::string first = out.link_log;
      linked = link_program(program, {}, &out.link_log);
      if (linked) {
        out.feedback_dropped = true;
        feedback = false;
        if (!first.empty() && first.back() != '\n') first += '\n';
        out.link_log = first + "fiatlux: linking with transform feedback varyings {" +
                       joined(source.feedback_varyings) +
                       "} failed; linked again without them, so nothing can be captured\n" +
                       out.link_log;
      }
      // Otherwise the shader's own link error is what matters: keep the second log, which
      // the feedback list cannot have influenced.
    }
    gl_->DetachShader(program, vs);
    gl_->DetachShader(program, fs);
  }
  if (vs != 0) gl_->DeleteShader(vs);
  if (fs != 0) gl_->DeleteShader(fs);
  if (!linked) {
    if (program != 0) gl_->DeleteProgram(program);
    if (Status c = check("building the program"); !c) {
      out.link_log += "\nfiatlux: " + c.error().message;
    }
    return out;
  }

  reflect(program, feedback, &out);
  if (Status c = check("glLinkProgram and reflection"); !c) {
    gl_->DeleteProgram(program);
    out.link_log += "fiatlux: " + c.error().message + "\n";
    out.uniforms.clear();
    out.attributes.clear();
    out.feedback_components.clear();
    return out;
  }
  Program p;
  p.name = program;
  for (int c : out.feedback_components) p.feedback_floats += c;
  out.id = next_id_++;
  programs_.emplace(out.id, std::move(p));
  out.ok = true;
  return out;
}

}  // namespace fiatlux::gl
