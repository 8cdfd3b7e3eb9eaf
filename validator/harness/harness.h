// The probe harness: runs the student's own program in a real GL driver, one draw per probe (the
// point probes batched into one readback, RenderBackend::draw_batch), and returns each sample's
// raw float colour. It binds every uniform by the spec's names from the
// probe's scene, feeds object-space inputs derived through the inverse model matrix (so any model
// matrix yields the intended world-space sample), and captures gl_Position by transform feedback
// so that a sample whose point does not land on its pixel is reported, never compared against
// another pixel's colour.
#pragma once

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "common/source.h"
#include "gl/backend.h"
#include "probes/mesh.h"
#include "probes/probe.h"
#include "spec/spec.h"

namespace fiatlux::harness {

// The values the host would set for a probe, by the spec's uniform names, and the spec's "set"
// (each in the type `active`, the program's uniforms as the driver lists them, gives it).
std::vector<std::pair<std::string, gl::UniformValue>> uniforms_for(
    const spec::Spec& spec, const probes::Probe& probe,
    const std::vector<gl::ActiveUniform>* active = nullptr);

struct DriverProgram {
  gl::ProgramBuild build;
  // What transform feedback captures per vertex: gl_Position, then these vertex outputs (float
  // vectors the front end found), each feedback_components[k] floats, interleaved.
  std::vector<std::string> captured_outputs;
  std::vector<std::string> spec_uniforms_absent;  // spec names the driver does not expose
  // The fragment shader's text names gl_FragCoord (or gl_PointCoord, gl_SamplePosition,
  // interpolateAt*): its point probes are drawn each into a framebuffer of its own, never into
  // tiles of a shared one (RenderBackend::draw_batch).
  bool reads_fragment_position = false;
  // The vertex inputs the shader gives a layout(location = N), with N (from the front end's
  // reflection; the caller fills it): where one is involved, the spec's fixed locations are fed
  // as the host feeds them (Harness::locate_inputs).
  std::vector<std::pair<std::string, int>> fixed_inputs;
};

struct ProbeResult {
  std::vector<glm::vec4> color;  // per sample, as the fragment shader wrote it
  std::vector<bool> landed;      // per sample: its point reached its own pixel
  int misplaced = 0;
  std::vector<std::string> unset;  // uniforms whose glUniform call found no location
  // Per captured vertex output (DriverProgram::captured_outputs order), per sample: its value.
  std::vector<std::vector<glm::vec4>> outputs;
};

// One pixel of a mesh probe: what the capture shader saw there and what the student's wrote.
struct MeshPixel {
  int pixel = 0;
  int triangle = 0;       // index into the mesh's triangles
  glm::dvec3 bary{0.0};   // perspective-correct barycentrics of the triangle's corners
  glm::dvec3 p{0.0};      // interpolated world position (the capture shader's float value)
  glm::vec4 got{0.0f};    // the student's colour
  bool interior = false;  // every neighbour covered too: no coverage ambiguity at an edge
};

struct MeshResult {
  std::vector<MeshPixel> pixels;  // covered by the capture draw
  int misplaced = 0;              // covered by one draw but not the other, away from the silhouette
};

class Harness {
 public:
  Harness(gl::RenderBackend& backend, const spec::Spec& spec) : backend_(backend), spec_(spec) {}

  // Compiles and links the pair through the driver; its info logs go to `sink`, remapped to the
  // user's files (rule "driver-compile-error" / "driver-link-error").
  // `outputs`: vertex outputs to capture besides gl_Position (names of float vector varyings).
  DriverProgram build(const SourceFile& vertex, const SourceFile& fragment, DiagnosticSink& sink,
                      const std::vector<std::string>& outputs = {});

  Expected<ProbeResult> run(const DriverProgram& program, const probes::Probe& probe);
  // Every probe in one batch (RenderBackend::draw_batch): one readback for all of them on GL.
  // The results are those run() gives probe by probe. On an error, `*failed_probe` names the
  // probe whose draw failed.
  Expected<std::vector<ProbeResult>> run_all(const DriverProgram& program,
                                             const std::vector<probes::Probe>& probes,
                                             std::string* failed_probe = nullptr);

  // Renders the mesh with the toolkit's capture shader (harness/capture.h), then with the
  // student's program. `seen`: the probe's capture drawn already (by a CaptureJob, on the same
  // renderer); null draws it here.
  Expected<MeshResult> run_mesh(const DriverProgram& program, const probes::MeshProbe& probe,
                                const gl::Readback* seen = nullptr);

  // cost.cc: draws the mesh with the student's program `repeats` times, each timed (run_mesh on
  // the same probe first, so no repeat pays the JIT); what the shader costs, never part of a
  // verdict. `*covered`: the pixels the draws wrote.
  Expected<gl::DrawTiming> time_mesh(const DriverProgram& program, const probes::MeshProbe& probe,
                                     int repeats, uint64_t* covered);

 private:
  // The driver's location for each spec attribute; the spec's fixed one when the driver lists
  // none (the stub backend, or a driver that reports nothing for an unused input).
  void locate_inputs(const DriverProgram& program, gl::VertexInput& pos,
                     gl::VertexInput& nrm) const;
  // The spec's vertex inputs outside the model (texture coordinates, colours): `vertices` copies
  // of each one's constant, at the location the driver gives its name (or the spec's).
  std::vector<gl::VertexInput> constant_inputs(const DriverProgram& program,
                                               size_t vertices) const;
  // A point probe's uniforms and draw; its readback turned into samples.
  gl::BatchDraw point_draw(const DriverProgram& program, const probes::Probe& probe) const;
  ProbeResult read_points(const DriverProgram& program, const probes::Probe& probe,
                          const gl::DrawCall& call, gl::BatchResult& drawn) const;
  // The student's pass over a mesh probe (its uniforms set, its inputs located): run_mesh draws it
  // and time_mesh times it, so the timed draw reuses the pipeline state run_mesh compiled.
  gl::DrawCall student_mesh_draw(const DriverProgram& program, const probes::MeshProbe& probe);
  // The host's uniforms for a mesh probe's scene, camera and model matrix.
  void set_mesh_uniforms(const DriverProgram& program, const probes::MeshProbe& probe);
  gl::ProgramId capture_ = -1;  // the capture shader on backend_, built on first use
  gl::RenderBackend& backend_;
  const spec::Spec& spec_;
};

// Mesa writes "0:12(5): error: ..." (string:line(column)); turns each message into a diagnostic
// of `rule` (rules::kDriverCompileError or kDriverLinkError) at the severity the message says.
void remap_driver_log(const std::string& log, const SourceFile& file, const RuleId& rule,
                      DiagnosticSink& sink);

}  // namespace fiatlux::harness
