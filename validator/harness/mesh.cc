// Mesh probes: the capture pass (the toolkit's own shader) and the student's pass over the same
// unrolled triangles, same matrices, same pipeline state.
#include <cmath>

#include "harness/capture.h"
#include "harness/harness.h"

namespace fiatlux::harness {
namespace {

// A colour no lighting shader writes: marks pixels the student's draw left untouched.
constexpr float kUnwritten = -1234567.0f;

}  // namespace

gl::DrawCall Harness::student_mesh_draw(const DriverProgram& program,
                                        const probes::MeshProbe& probe) {
  set_mesh_uniforms(program, probe);
  const auto& mesh = probe.mesh;
  gl::VertexInput pos, nrm;
  locate_inputs(program, pos, nrm);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      pos.data.push_back(static_cast<float>(mesh.positions[v][k]));
      nrm.data.push_back(static_cast<float>(mesh.normals[v][k]));
    }
  }
  gl::DrawCall call;
  call.program = program.build.id;
  call.primitive = gl::Primitive::Triangles;
  call.width = probe.camera.width;
  call.height = probe.camera.height;
  call.vertex_count = mesh.positions.size();
  call.depth_test = true;
  call.inputs = {pos, nrm};
  for (auto& in : constant_inputs(program, mesh.positions.size()))
    call.inputs.push_back(std::move(in));
  return call;
}

Expected<MeshResult> Harness::run_mesh(const DriverProgram& program, const probes::MeshProbe& probe,
                                       const gl::Readback* seen) {
  // Pass 1: what every pixel's fragment sees, unless a CaptureJob drew it already.
  Expected<gl::Readback> own = gl::Readback{};
  if (seen == nullptr) {
    if (capture_ < 0) {
      auto capture = build_capture_program(backend_);
      if (!capture) return capture.error();
      capture_ = *capture;
    }
    own = draw_capture(backend_, capture_, probe);
    if (!own) return own.error();
    seen = &*own;
  }
  const size_t floats =
      static_cast<size_t>(probe.camera.width) * static_cast<size_t>(probe.camera.height) * 4;
  if (seen->width != probe.camera.width || seen->height != probe.camera.height ||
      seen->attachments.size() < 2 || seen->attachments[0].size() != floats ||
      seen->attachments[1].size() != floats)
    return make_error(ErrorKind::Internal, "mesh probe " + probe.id + ": capture of another size");
  const auto& mesh = probe.mesh;

  // Pass 2: the student's program, the host's uniforms, the same triangles.
  gl::DrawCall call = student_mesh_draw(program, probe);
  call.clear_color = {kUnwritten, kUnwritten, kUnwritten, kUnwritten};
  auto drawn = backend_.draw(call);
  if (!drawn) return drawn.error();

  const auto& wp = seen->attachments[0];
  const auto& bc = seen->attachments[1];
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
      px.interior =
          interior && px.triangle >= 0 && static_cast<size_t>(px.triangle) < mesh.triangles();
      out.pixels.push_back(px);
    }
  }
  return out;
}

}  // namespace fiatlux::harness
