// Samplers: each sampler uniform a program is given reads a constant texture (one texel, nearest
// filtering, so every read returns the value sent), on a texture unit of the program's own.
#include <glad/gl.h>

#include <algorithm>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

// Distinct constant textures a context keeps at most; a check needs a few per probe.
constexpr size_t kMaxTextures = 65536;

unsigned texture_target(ValueType t) {
  return t == ValueType::SamplerCube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
}

}  // namespace

unsigned GlBackend::constant_texture(const UniformValue& value) {
  std::array<float, 4> texel = {0.0f, 0.0f, 0.0f, 1.0f};
  const size_t n =
      std::min<size_t>(value.f.size(), value.type == ValueType::Sampler2DShadow ? 1 : 4);
  std::copy_n(value.f.begin(), n, texel.begin());
  const auto key = std::make_pair(static_cast<int>(value.type), texel);
  if (auto it = textures_.find(key); it != textures_.end()) return it->second;
  if (textures_.size() >= kMaxTextures) return 0;
  const unsigned target = texture_target(value.type);
  unsigned tex = 0;
  gl_->GenTextures(1, &tex);
  gl_->ActiveTexture(GL_TEXTURE0);
  gl_->BindTexture(target, tex);
  gl_->TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_->TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  if (value.type == ValueType::Sampler2DShadow) {
    gl_->TexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl_->TexParameteri(target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl_->TexImage2D(target, 0, GL_DEPTH_COMPONENT32F, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                    texel.data());
  } else if (value.type == ValueType::SamplerCube) {
    for (int face = 0; face < 6; ++face)
      gl_->TexImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GL_RGBA32F, 1,
                      1, 0, GL_RGBA, GL_FLOAT, texel.data());
  } else {
    gl_->TexImage2D(target, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, texel.data());
  }
  gl_->BindTexture(target, 0);
  if (gl_->GetError() != GL_NO_ERROR) {
    drain_errors();
    gl_->DeleteTextures(1, &tex);
    return 0;
  }
  textures_.emplace(key, tex);
  return tex;
}

bool GlBackend::set_sampler(Program& program, int location, const UniformValue& value) {
  auto it = program.samplers.find(location);
  if (it == program.samplers.end()) {
    const int unit = static_cast<int>(program.samplers.size()) + 1;
    if (unit >= max_units_) return false;
    it = program.samplers.emplace(location, Program::Sampler{unit, 0, 0}).first;
  }
  const unsigned tex = constant_texture(value);
  if (tex == 0) return false;
  it->second.target = texture_target(value.type);
  it->second.texture = tex;
  use_program(program.name);
  gl_->Uniform1i(location, it->second.unit);
  gl_->ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + it->second.unit));
  gl_->BindTexture(it->second.target, tex);
  gl_->ActiveTexture(GL_TEXTURE0);
  if (gl_->GetError() == GL_NO_ERROR) return true;
  drain_errors();
  return false;
}

void GlBackend::bind_textures(const Program& program) {
  if (program.samplers.empty()) return;
  for (const auto& [location, s] : program.samplers) {
    gl_->ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + s.unit));
    gl_->BindTexture(s.target, s.texture);
  }
  gl_->ActiveTexture(GL_TEXTURE0);
}

}  // namespace fiatlux::gl
