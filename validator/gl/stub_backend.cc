// The stub backend: see stub_backend.h for its contract.
#include "gl/stub_backend.h"

#include <cmath>
#include <new>
#include <utility>

namespace fiatlux::gl {
namespace {

class StubBackend final : public RenderBackend {
 public:
  StubBackend(StubShader shader, StubOptions options)
      : shader_(std::move(shader)), options_(std::move(options)) {
    info_.backend = "stub";
    info_.vendor = "fiatlux";
    info_.renderer = "stub rasteriser";
    info_.version = "none";
  }

  const RendererInfo& info() const override { return info_; }

  ProgramBuild build_program(const ProgramSource& source) override {
    ProgramBuild out;
    out.ok = out.vertex_compiled = out.fragment_compiled = true;
    out.id = next_id_++;
    out.feedback_components.assign(source.feedback_varyings.size(), 4);
    programs_[out.id] = Program{source.feedback_varyings, {}};
    return out;
  }

  bool set_uniform(ProgramId id, const std::string& name, const UniformValue& value) override {
    auto it = programs_.find(id);
    if (it == programs_.end() || options_.absent_uniforms.count(name) != 0) return false;
    it->second.uniforms[name] = value;
    return true;
  }

  Expected<Readback> draw(const DrawCall& call) override {
    try {
      return draw_points(call);
    } catch (const std::bad_alloc&) {
      return make_error(ErrorKind::Unavailable, "stub draw: out of memory");
    }
  }

 private:
  struct Program {
    std::vector<std::string> feedback;
    StubUniforms uniforms;
  };

  Expected<Readback> draw_points(const DrawCall& call) {
    auto it = programs_.find(call.program);
    if (it == programs_.end()) {
      return make_error(ErrorKind::Internal,
                        "draw: unknown program id " + std::to_string(call.program));
    }
    if (call.primitive != Primitive::Points) {
      return make_error(ErrorKind::Unavailable, "the stub backend draws points only");
    }
    if (call.width <= 0 || call.height <= 0 || call.color_attachments < 1) {
      return make_error(ErrorKind::Internal, "draw: empty framebuffer or no attachments");
    }
    const Program& program = it->second;
    if (call.capture_feedback && program.feedback.empty()) {
      return make_error(ErrorKind::Internal,
                        "draw: feedback capture asked of a program linked without feedback "
                        "varyings");
    }
    const size_t w = static_cast<size_t>(call.width), h = static_cast<size_t>(call.height);
    Readback out;
    out.width = call.width;
    out.height = call.height;
    std::vector<float> cleared(w * h * 4);
    for (size_t p = 0; p < w * h; ++p) {
      for (size_t c = 0; c < 4; ++c) cleared[p * 4 + c] = call.clear_color[c];
    }
    out.attachments.assign(static_cast<size_t>(call.color_attachments), cleared);
    std::vector<float> depth(call.depth_test ? w * h : 0, 1.0f);

    for (size_t v = 0; v < call.vertex_count; ++v) {
      StubAttributes attributes;
      for (const VertexInput& in : call.inputs) {
        if (in.location < 0 || in.components < 1) continue;
        const size_t n = static_cast<size_t>(in.components), begin = v * n;
        if (begin + n > in.data.size()) {
          return make_error(
              ErrorKind::Internal,
              "draw: attribute location " + std::to_string(in.location) + " has too little data");
        }
        attributes[in.location].assign(in.data.begin() + static_cast<std::ptrdiff_t>(begin),
                                       in.data.begin() + static_cast<std::ptrdiff_t>(begin + n));
      }
      const StubVertex out_v = shader_(program.uniforms, attributes);
      if (call.capture_feedback) {
        for (const std::string& name : program.feedback) {
          const auto& src = name == "gl_Position" ? out_v.position : out_v.color;
          out.feedback.insert(out.feedback.end(), src.begin(), src.end());
        }
      }
      const auto& [x, y, z, cw] = out_v.position;
      if (!(-cw <= x && x <= cw && -cw <= y && y <= cw && -cw <= z && z <= cw) || cw <= 0.0f) {
        continue;  // clipped (also catches NaN)
      }
      // Viewport transform in float, as GL does: x_w = (ndc.x / 2 + 1/2) * width.
      const float xw = (x / cw * 0.5f + 0.5f) * static_cast<float>(call.width);
      const float yw = (y / cw * 0.5f + 0.5f) * static_cast<float>(call.height);
      const float zw = z / cw * 0.5f + 0.5f;
      const float px = std::floor(xw), py = std::floor(yw);
      if (px < 0.0f || py < 0.0f || px >= static_cast<float>(call.width) ||
          py >= static_cast<float>(call.height)) {
        continue;  // on the far edge: no pixel centre covered
      }
      const size_t pixel = static_cast<size_t>(py) * w + static_cast<size_t>(px);
      if (call.depth_test) {
        if (!(zw <= depth[pixel])) continue;  // GL_LEQUAL, as the GL backends
        depth[pixel] = zw;
      }
      for (std::vector<float>& a : out.attachments) {
        for (size_t c = 0; c < 4; ++c) a[pixel * 4 + c] = out_v.color[c];
      }
    }
    return out;
  }

  StubShader shader_;
  StubOptions options_;
  RendererInfo info_;
  std::map<ProgramId, Program> programs_;
  ProgramId next_id_ = 1;
};

}  // namespace

std::unique_ptr<RenderBackend> make_stub_backend(StubShader shader, StubOptions options) {
  return std::make_unique<StubBackend>(std::move(shader), std::move(options));
}

StubVertex stub_position_shader(const StubUniforms&, const StubAttributes& attributes) {
  StubVertex v;
  auto it = attributes.find(0);
  for (size_t c = 0; c < 3 && it != attributes.end() && c < it->second.size(); ++c) {
    v.position[c] = it->second[c];
    v.color[c] = it->second[c];
  }
  v.position[3] = 1.0f;
  v.color[3] = 1.0f;
  return v;
}

}  // namespace fiatlux::gl
