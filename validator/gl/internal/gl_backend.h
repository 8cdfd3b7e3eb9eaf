// Internal to the GL seam: the GL code the EGL and OSMesa backends share. A derived class owns the
// context (creates it, makes it current, destroys it); GlBackend owns everything inside it:
// the loaded entry points, programs, framebuffers, buffers.
//
// Several backends may live in one thread (tests compare EGL and OSMesa; a caller may fall back).
// libEGL_mesa and libOSMesa share libglapi's per-thread dispatch, so whichever context was made
// current last receives every GL call, whoever makes it. Each public method therefore first makes
// its own context current, releasing the previous owner's first (a full release, so neither
// library can skip the switch as "already current").
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/backend.h"

struct GladGLContext;  // glad's table of GL entry points, one per context

namespace fiatlux::gl {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);  // eglGetProcAddress, OSMesaGetProcAddress

class GlBackend : public RenderBackend {
 public:
  ~GlBackend() override;
  GlBackend(const GlBackend&) = delete;
  GlBackend& operator=(const GlBackend&) = delete;

  const RendererInfo& info() const override { return info_; }
  ProgramBuild build_program(const ProgramSource& source) override;
  bool set_uniform(ProgramId program, const std::string& name, const UniformValue& value) override;
  Expected<Readback> draw(const DrawCall& call) override;
  Expected<std::vector<BatchResult>> draw_batch(const std::vector<BatchDraw>& draws, bool tiles,
                                                size_t* failed) override;

 protected:
  GlBackend();
  // Makes the context current, loads the entry points through `load` and reads the info strings.
  // `base` carries backend and device; `what` prefixes error messages ("EGL", "OSMesa").
  Status init_gl(RendererInfo base, const char* what, GlProcLoader load);
  // Deletes every GL object and releases the context. Derived destructors call it while their
  // context still exists, before destroying it.
  void shutdown_gl();

  virtual Status make_current() = 0;
  virtual void release_current() = 0;

 private:
  struct Program {
    unsigned name = 0;        // the GL program object
    int feedback_floats = 0;  // per vertex; 0: linked without feedback varyings
    std::unordered_map<std::string, int> locations;
    // The program's samplers by location: the texture unit each reads (units from 1 on: unit 0
    // stays empty, for the samplers no one set) and the texture bound there for it.
    struct Sampler {
      int unit = 0;
      unsigned target = 0;  // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP
      unsigned texture = 0;
    };
    std::map<int, Sampler> samplers;
    // Uniform blocks (gl_blocks.cc): each block's bytes as the host last set them, its buffer and
    // binding point; each member's place in its block, by the name set_uniform got.
    struct Block {
      std::vector<unsigned char> data;
      unsigned buffer = 0;
      unsigned binding = 0;
      bool dirty = false;
    };
    struct BlockMember {
      int block = -1;  // -1: not a block member either
      int offset = 0, matrix_stride = 0;
    };
    mutable std::map<int, Block> blocks;  // bind_blocks uploads at draw time
    std::unordered_map<std::string, BlockMember> block_members;
  };
  // A framebuffer of one size; attachments and depth grow on demand and are reused.
  struct Target {
    int width = 0, height = 0;
    unsigned fbo = 0;
    std::vector<unsigned> colors;  // RGBA32F textures
    unsigned depth = 0;            // DEPTH_COMPONENT32F renderbuffer, 0 until a draw needs it
  };

  Status ensure_current();
  Status check(const char* call);  // glGetError after `call`; drains every pending error
  void drain_errors();

  // gl_program.cc
  unsigned compile_shader(unsigned stage, const std::string& text, bool* compiled,
                          std::string* log);
  bool link_program(unsigned program, const std::vector<std::string>& feedback, std::string* log);
  void reflect(unsigned program, bool feedback, ProgramBuild* out);

  int uniform_location(Program& program, const std::string& name);
  void use_program(unsigned name);

  // gl_textures.cc: a sampler's value, a constant texture (RenderBackend's ValueType), bound to
  // the program's own unit for it; and every sampler's texture bound again before a draw.
  bool set_sampler(Program& program, int location, const UniformValue& value);
  // gl_blocks.cc: a uniform block's member ("Camera.view") written into the block's bytes, which
  // bind_blocks uploads (when changed) and binds before a draw. False when `name` is no member.
  bool set_block_member(Program& program, const std::string& name, const UniformValue& value);
  void bind_blocks(const Program& program);
  // gl_fixed_function.cc: a compatibility context's light, material and light-model state
  // (gl_LightSource[i].diffuse, gl_FrontMaterial.shininess, gl_LightModel.ambient) set through
  // glLightfv, glMaterialfv and glLightModelfv. Sets *handled when `name` is such a built-in; false
  // when the context has no such state or GL rejects the value.
  bool set_fixed_function(const std::string& name, const UniformValue& value, bool* handled);
  void bind_textures(const Program& program);
  unsigned constant_texture(const UniformValue& value);

  // gl_draw.cc
  Status validate(const DrawCall& call, const Program& program) const;
  Expected<Target*> target(int width, int height, int attachments, bool depth);
  // Binds a width × height target with `call`'s attachments and depth, the viewport over all of
  // it, and clears it to call.clear_color (depth to 1).
  Status bind_and_clear(int width, int height, const DrawCall& call);
  void destroy_target(Target& target);
  Status bind_inputs(const DrawCall& call);
  // A legacy built-in input (gl_Vertex, gl_Normal) through the fixed-function arrays.
  void bind_fixed_array(const VertexInput& in, size_t vertex_count);
  Expected<Readback> draw_current(const DrawCall& call, const Program& program);
  void issue_draw(const DrawCall& call);  // the glDraw* call alone, inputs already bound

  // gl_batch.cc: draws[begin, begin + count) into tiles of one framebuffer, `cols` per row.
  Status draw_tiles(const std::vector<BatchDraw>& draws, size_t begin, size_t count, int cols,
                    std::vector<BatchResult>& out, size_t* failed);
  // Where each of draws[begin, begin + count) captures into the batch's feedback buffer (in
  // floats, count + 1 offsets), and how many vertices capture.
  std::vector<size_t> feedback_layout(const std::vector<BatchDraw>& draws, size_t begin,
                                      size_t count, size_t* captured_vertices);
  // One draw into its tile at (ox, oy), capturing `floats` at `feedback_from` when it has any.
  Status draw_tile(const BatchDraw& draw, int ox, int oy, size_t feedback_from, size_t floats,
                   BatchResult& out);
  // The feedback buffer read back into `feedback`, checked against the vertices expected.
  Status read_feedback(size_t captured_vertices, std::vector<float>& feedback);

  // gl_timing.cc: DrawCall::timed_repeats, after draw_current left its state bound.
  Expected<DrawTiming> time_draws(const DrawCall& call);

  // Reads `bytes` of the buffer bound to `target` (glGetBufferSubData; ES maps it instead).
  Status read_buffer(unsigned target, size_t bytes, void* into, const char* what);

  std::unique_ptr<GladGLContext> gl_;
  bool loaded_ = false;
  bool es_ = false;  // an OpenGL ES context: no glClampColor, glPointSize, glGetBufferSubData
  RendererInfo info_;
  std::map<ProgramId, Program> programs_;
  ProgramId next_id_ = 1;
  unsigned current_program_ = 0;

  int max_size_ = 0;         // min of GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE, viewport
  int max_attachments_ = 0;  // min of GL_MAX_DRAW_BUFFERS, GL_MAX_COLOR_ATTACHMENTS
  int max_attribs_ = 0;      // GL_MAX_VERTEX_ATTRIBS
  int max_units_ = 0;        // GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS

  std::vector<Target> targets_;  // a few sizes, oldest first
  unsigned vao_ = 0;
  std::vector<unsigned> vbos_;  // by attribute location, created on first use
  std::vector<bool> enabled_;   // attribute arrays enabled in the VAO, by location
  unsigned fixed_vertex_buffer_ = 0, fixed_normal_buffer_ = 0;  // FixedArray inputs
  unsigned index_buffer_ = 0;
  unsigned feedback_buffer_ = 0;
  unsigned feedback_query_ = 0;  // GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN
  // Constant textures by type and texel, made once: a batch of draws each reading its own value
  // never rewrites a texture an earlier draw of the batch still reads.
  std::map<std::pair<int, std::array<float, 4>>, unsigned> textures_;
};

}  // namespace fiatlux::gl
