// Mesh probes: the capture pass (the toolkit's own shader) and the student's pass over the same
// unrolled triangles, same matrices, same pipeline state.
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

#include "harness/harness.h"

namespace fiatlux::harness {
namespace {

constexpr const char* kCaptureVertex = R"(#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
layout (location = 2) in vec3 corner;
uniform mat4 fl_model, fl_view, fl_projection;
out vec3 worldPos;
out vec3 bary;
void main() {
  vec4 world = fl_model * vec4(position, 1.0);
  worldPos = world.xyz;
  bary = corner + normal * 0.0;
  gl_Position = fl_projection * fl_view * world;
}
)";

constexpr const char* kCaptureFragment = R"(#version 330 core
in vec3 worldPos;
in vec3 bary;
layout (location = 0) out vec4 outPos;
layout (location = 1) out vec4 outBary;
void main() {
  outPos = vec4(worldPos, 1.0);
  outBary = vec4(bary, float(gl_PrimitiveID) + 1.0);
}
)";

// A colour no lighting shader writes: marks pixels the student's draw left untouched.
constexpr float kUnwritten = -1234567.0f;

gl::UniformValue mat4(const glm::dmat4& m) {
  gl::UniformValue u{gl::ValueType::Mat4, {}, {}, 1};
  const double* p = glm::value_ptr(m);
  for (int i = 0; i < 16; ++i) u.f.push_back(static_cast<float>(p[i]));
  return u;
}

}  // namespace

Expected<gl::ProgramId> Harness::capture_program() {
  if (capture_ >= 0) return capture_;
  auto build = backend_.build_program(
      {"fiatlux-capture.vert", kCaptureVertex, "fiatlux-capture.frag", kCaptureFragment, {}});
  if (!build.ok)
    return make_error(ErrorKind::Internal, "the capture shader does not build: " +
                                               build.vertex_log + build.fragment_log +
                                               build.link_log);
  capture_ = build.id;
  return capture_;
}

Expected<MeshResult> Harness::run_mesh(const DriverProgram& program,
                                       const probes::MeshProbe& probe) {
  auto capture = capture_program();
  if (!capture) return capture.error();
  const auto& mesh = probe.mesh;
  gl::VertexInput pos, nrm, corner;
  pos.location = 0;
  nrm.location = 1;
  corner.location = 2;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      pos.data.push_back(static_cast<float>(mesh.positions[v][k]));
      nrm.data.push_back(static_cast<float>(mesh.normals[v][k]));
      corner.data.push_back(static_cast<int>(v % 3) == k ? 1.0f : 0.0f);
    }
  }
  gl::DrawCall call;
  call.primitive = gl::Primitive::Triangles;
  call.width = probe.camera.width;
  call.height = probe.camera.height;
  call.vertex_count = mesh.positions.size();
  call.depth_test = true;

  // Pass 1: what every pixel's fragment sees.
  backend_.set_uniform(*capture, "fl_model", mat4(probe.model_matrix));
  backend_.set_uniform(*capture, "fl_view", mat4(probe.camera.view()));
  backend_.set_uniform(*capture, "fl_projection", mat4(probe.camera.projection()));
  call.program = *capture;
  call.inputs = {pos, nrm, corner};
  call.color_attachments = 2;
  auto seen = backend_.draw(call);
  if (!seen) return seen.error();

  // Pass 2: the student's program, the host's uniforms, the same triangles.
  set_mesh_uniforms(program, probe);
  locate_inputs(program, pos, nrm);
  call.program = program.build.id;
  call.inputs = {pos, nrm};
  call.color_attachments = 1;
  call.clear_color = {kUnwritten, kUnwritten, kUnwritten, kUnwritten};
  auto drawn = backend_.draw(call);
  if (!drawn) return drawn.error();

  const auto& wp = seen->attachments.at(0);
  const auto& bc = seen->attachments.at(1);
  const auto& col = drawn->attachments.at(0);
  const int w = call.width, h = call.height;
  auto covered = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    return wp[static_cast<size_t>(y * w + x) * 4 + 3] == 1.0f;
  };
  MeshResult out;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y * w + x) * 4;
      const bool interior = covered(x - 1, y) && covered(x + 1, y) && covered(x, y - 1) &&
                            covered(x, y + 1) && covered(x, y);
      const bool student_wrote = col[i] != kUnwritten;
      if (!covered(x, y)) {
        if (student_wrote && !covered(x - 1, y) && !covered(x + 1, y) && !covered(x, y - 1) &&
            !covered(x, y + 1))
          ++out.misplaced;  // drawn far from where the mesh is
        continue;
      }
      if (!student_wrote) {
        if (interior) ++out.misplaced;
        continue;
      }
      MeshPixel px;
      px.pixel = y * w + x;
      px.triangle = static_cast<int>(std::lround(bc[i + 3])) - 1;
      px.bary = {bc[i], bc[i + 1], bc[i + 2]};
      px.p = {wp[i], wp[i + 1], wp[i + 2]};
      px.got = {col[i], col[i + 1], col[i + 2], col[i + 3]};
      px.interior = interior && px.triangle >= 0 &&
                    static_cast<size_t>(px.triangle) < mesh.triangles();
      out.pixels.push_back(px);
    }
  }
  return out;
}

}  // namespace fiatlux::harness
