// Uniform blocks: a member the host sets by its GL name ("Camera.view") is written into the
// block's bytes at the offset and matrix stride the driver reports, and the block's buffer is
// uploaded and bound to a binding point of the program's own before each draw that follows.
#include <glad/gl.h>

#include <algorithm>
#include <cstring>

#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {

bool GlBackend::set_block_member(Program& program, const std::string& name,
                                 const UniformValue& value) {
  auto it = program.block_members.find(name);
  if (it == program.block_members.end()) {
    Program::BlockMember m;
    const char* cname = name.c_str();
    GLuint index = GL_INVALID_INDEX;
    gl_->GetUniformIndices(program.name, 1, &cname, &index);
    // A block without an instance name: GL names its members plainly ("view" for
    // "Camera.view"); the member must then belong to the block the prefix names.
    const size_t dot = name.find('.');
    if (index == GL_INVALID_INDEX && dot != std::string::npos) {
      const std::string plain = name.substr(dot + 1);
      const char* pname = plain.c_str();
      gl_->GetUniformIndices(program.name, 1, &pname, &index);
      GLint block = -1;
      if (index != GL_INVALID_INDEX)
        gl_->GetActiveUniformsiv(program.name, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
      if (block < 0 || gl_->GetUniformBlockIndex(program.name, name.substr(0, dot).c_str()) !=
                           static_cast<GLuint>(block))
        index = GL_INVALID_INDEX;
    }
    if (index != GL_INVALID_INDEX) {
      GLint block = -1, offset = 0, stride = 0;
      gl_->GetActiveUniformsiv(program.name, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
      gl_->GetActiveUniformsiv(program.name, 1, &index, GL_UNIFORM_OFFSET, &offset);
      gl_->GetActiveUniformsiv(program.name, 1, &index, GL_UNIFORM_MATRIX_STRIDE, &stride);
      if (block >= 0) m = {block, offset, stride};
    }
    drain_errors();
    it = program.block_members.emplace(name, m).first;
  }
  const Program::BlockMember& m = it->second;
  if (m.block < 0) return false;
  auto& b = program.blocks[m.block];
  if (b.data.empty()) {
    GLint size = 0;
    gl_->GetActiveUniformBlockiv(program.name, static_cast<GLuint>(m.block),
                                 GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    if (size <= 0) return false;
    b.data.assign(static_cast<size_t>(size), 0);
    b.binding = static_cast<unsigned>(m.block) + 1;  // binding 0 left to no one
    gl_->GenBuffers(1, &b.buffer);
    gl_->UniformBlockBinding(program.name, static_cast<GLuint>(m.block), b.binding);
  }
  const bool ints = value.type == ValueType::Bool || value.type == ValueType::Int;
  const int n = value_type_components(value.type);
  // A matrix is written column by column at the matrix stride; anything else packed.
  const int rows = value.type == ValueType::Mat3 ? 3 : value.type == ValueType::Mat4 ? 4 : n;
  const int columns = n / rows;
  for (int c = 0; c < columns; ++c) {
    const size_t at = static_cast<size_t>(m.offset + c * m.matrix_stride);
    const size_t bytes = static_cast<size_t>(rows) * 4;
    if (at + bytes > b.data.size()) return false;
    const void* from = ints ? static_cast<const void*>(value.i.data() + c * rows)
                            : static_cast<const void*>(value.f.data() + c * rows);
    std::memcpy(b.data.data() + at, from, bytes);
  }
  b.dirty = true;
  return true;
}

void GlBackend::bind_blocks(const Program& program) {
  for (auto& [index, b] : program.blocks) {
    gl_->BindBuffer(GL_UNIFORM_BUFFER, b.buffer);
    if (b.dirty)  // new storage: a draw already issued keeps reading the bytes it was given
      gl_->BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(b.data.size()), b.data.data(),
                      GL_DYNAMIC_DRAW);
    b.dirty = false;
    gl_->BindBufferBase(GL_UNIFORM_BUFFER, b.binding, b.buffer);
  }
}

}  // namespace fiatlux::gl
