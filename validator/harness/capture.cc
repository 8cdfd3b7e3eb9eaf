#include "harness/capture.h"

#include <glm/gtc/type_ptr.hpp>

#include <exception>
#include <string>
#include <system_error>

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

gl::UniformValue mat4(const glm::dmat4& m) {
  gl::UniformValue u{gl::ValueType::Mat4, {}, {}, 1};
  const double* p = glm::value_ptr(m);
  for (int i = 0; i < 16; ++i) u.f.push_back(static_cast<float>(p[i]));
  return u;
}

Expected<Captures> capture_all(gl::BackendKind kind, const std::vector<probes::MeshProbe>& probes,
                               const std::atomic<bool>& cancelled) {
  auto backend = gl::RenderBackend::create(kind);
  if (!backend) return backend.error();
  auto program = build_capture_program(**backend);
  if (!program) return program.error();
  Captures out;
  out.renderer = (*backend)->info();
  for (const auto& probe : probes) {
    if (cancelled) return make_error(ErrorKind::Internal, "capture cancelled");
    auto seen = draw_capture(**backend, *program, probe);
    if (!seen) return seen.error();
    out.seen.push_back(std::move(*seen));
  }
  return out;
}

}  // namespace

// The capture shaders as an OpenGL ES context takes them: GLSL ES 3.20 has gl_PrimitiveID in the
// fragment stage, and every float at full precision.
static std::string as_es(const char* text) {
  std::string s = text;
  const std::string core = "#version 330 core\n";
  return "#version 320 es\nprecision highp float;\nprecision highp int;\n" + s.substr(core.size());
}

Expected<gl::ProgramId> build_capture_program(gl::RenderBackend& backend) {
  const bool es = backend.info().api == gl::ContextApi::ES;
  auto build = backend.build_program({"fiatlux-capture.vert",
                                      es ? as_es(kCaptureVertex) : kCaptureVertex,
                                      "fiatlux-capture.frag",
                                      es ? as_es(kCaptureFragment) : kCaptureFragment,
                                      {}});
  if (!build.ok)
    return make_error(ErrorKind::Internal,
                      "the capture shader does not build: " + build.vertex_log +
                          build.fragment_log + build.link_log);
  return build.id;
}

Expected<gl::Readback> draw_capture(gl::RenderBackend& backend, gl::ProgramId capture,
                                    const probes::MeshProbe& probe) {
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
  backend.set_uniform(capture, "fl_model", mat4(probe.model_matrix));
  backend.set_uniform(capture, "fl_view", mat4(probe.camera.view()));
  backend.set_uniform(capture, "fl_projection", mat4(probe.camera.projection()));
  gl::DrawCall call;
  call.program = capture;
  call.primitive = gl::Primitive::Triangles;
  call.width = probe.camera.width;
  call.height = probe.camera.height;
  call.vertex_count = mesh.positions.size();
  call.depth_test = true;
  call.inputs = {pos, nrm, corner};
  call.color_attachments = 2;
  return backend.draw(call);
}

CaptureJob::CaptureJob(gl::BackendKind kind, std::vector<probes::MeshProbe> probes)
    : cancelled_(std::make_shared<std::atomic<bool>>(false)) {
  try {
    result_ = std::async(
        std::launch::async, [kind, probes = std::move(probes), cancelled = cancelled_]() {
          try {
            return capture_all(kind, probes, *cancelled);
          } catch (const std::exception& e) {
            return Expected<Captures>(
                make_error(ErrorKind::Internal, std::string("capture: ") + e.what()));
          }
        });
  } catch (const std::system_error&) {
    // No thread to be had (a process limit): take() says so and the caller draws its own.
  }
}

CaptureJob::~CaptureJob() {
  *cancelled_ = true;
  if (result_.valid()) result_.wait();
}

Expected<Captures> CaptureJob::take() {
  if (!result_.valid())
    return make_error(ErrorKind::Unavailable, "no capture thread (never started, or taken)");
  return result_.get();
}

}  // namespace fiatlux::harness
