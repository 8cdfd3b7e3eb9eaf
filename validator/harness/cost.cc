// Harness::time_mesh: the student's program on a mesh probe, timed (gl_timing.cc), for the
// informative cost line of a check report. The draw is run_mesh's student pass
// (student_mesh_draw), so llvmpipe reuses the pipeline variant run_mesh compiled.
#include "harness/harness.h"

namespace fiatlux::harness {

Expected<gl::DrawTiming> Harness::time_mesh(const DriverProgram& program,
                                            const probes::MeshProbe& probe, int repeats,
                                            uint64_t* covered) {
  if (!program.build.ok)
    return make_error(ErrorKind::Internal, "timing a program that did not link");
  gl::DrawCall call = student_mesh_draw(program, probe);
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
