// Harness::time_mesh: the student's program on a mesh probe, timed (gl_timing.cc), for the
// informative cost line of a check report. The draw is the second pass of run_mesh without the
// capture pass: the same inputs, uniforms, depth test and one colour attachment, so llvmpipe
// reuses the pipeline variant run_mesh compiled when the probes ran first.
#include "harness/harness.h"

namespace fiatlux::harness {

Expected<gl::DrawTiming> Harness::time_mesh(const DriverProgram& program,
                                            const probes::MeshProbe& probe, int repeats,
                                            uint64_t* covered) {
  if (!program.build.ok)
    return make_error(ErrorKind::Internal, "timing a program that did not link");
  const auto& mesh = probe.mesh;
  gl::VertexInput pos, nrm;
  locate_inputs(program, pos, nrm);
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      pos.data.push_back(static_cast<float>(mesh.positions[v][k]));
      nrm.data.push_back(static_cast<float>(mesh.normals[v][k]));
    }
  set_mesh_uniforms(program, probe);
  gl::DrawCall call;
  call.program = program.build.id;
  call.primitive = gl::Primitive::Triangles;
  call.width = probe.camera.width;
  call.height = probe.camera.height;
  call.vertex_count = mesh.positions.size();
  call.depth_test = true;
  call.inputs = {pos, nrm};
  call.timed_repeats = repeats;
  constexpr float kClear = -12345.0f;  // no lit colour is this
  call.clear_color = {kClear, kClear, kClear, kClear};
  auto drawn = backend_.draw(call);
  if (!drawn) return drawn.error();
  *covered = 0;
  const auto& image = drawn->attachments.at(0);
  for (size_t i = 0; i + 3 < image.size(); i += 4)
    if (image[i] != kClear || image[i + 1] != kClear || image[i + 2] != kClear ||
        image[i + 3] != kClear)
      ++*covered;
  return drawn->timing;
}

}  // namespace fiatlux::harness
