// A RenderBackend without GL, for unit tests of the layers above the seam. A C++ function stands
// in for the program: per vertex it turns the uniforms set so far and the vertex's attributes into
// a clip-space position and a colour. The stub rasterises points only, with GL's rules.
//
// Its behaviour, in full:
//   - build_program() always succeeds (logs empty, no uniforms or attributes listed) and returns a
//     new id; the same StubShader serves every program.
//   - set_uniform() stores the value under the program's id and name and returns true, except for
//     an unknown program id or a name in StubOptions::absent_uniforms (then false, nothing kept).
//   - draw() of Points: clip (-w <= x, y, z <= w), perspective divide, viewport transform, and the
//     colour goes to pixel (floor(x_w), floor(y_w)) of every colour attachment (all attachments
//     get the same colour). With depth_test, a fragment passes if its window z (ndc.z/2 + 1/2) is
//     at most the stored one (GL_LEQUAL, cleared to 1). Unwritten pixels hold clear_color.
//   - Feedback: build_program() reports 4 components per varying; draw() captures, per vertex and
//     in feedback_varyings order, the clip position for "gl_Position" and the colour for any other
//     name. Every vertex is captured, clipped or not (as GL captures before clipping). Capture
//     from a program built without feedback_varyings is an Internal error, as with GL.
//   - draw() of Triangles returns an Error of kind Unavailable. DrawCall::timed_repeats is
//     ignored: Readback::timing stays unmeasured (repeats 0).
//   - info(): backend "stub", vendor "fiatlux", renderer "stub rasteriser", version "none".
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "gl/backend.h"

namespace fiatlux::gl {

using StubUniforms = std::map<std::string, UniformValue>;  // by name, as set_uniform got it
using StubAttributes = std::map<int, std::vector<float>>;  // by location: one vertex's floats

struct StubVertex {
  std::array<float, 4> position = {0.0f, 0.0f, 0.0f, 1.0f};  // clip space
  std::array<float, 4> color = {0.0f, 0.0f, 0.0f, 0.0f};
};

using StubShader = std::function<StubVertex(const StubUniforms&, const StubAttributes&)>;

struct StubOptions {
  std::set<std::string> absent_uniforms;  // set_uniform returns false for these names
};

std::unique_ptr<RenderBackend> make_stub_backend(StubShader shader, StubOptions options = {});

// The shader RenderBackend::create(BackendKind::Stub) uses: location 0 (x, y, z; missing
// components are 0) is the position, gl_Position = (x, y, z, 1), and the colour is (x, y, z, 1).
StubVertex stub_position_shader(const StubUniforms& uniforms, const StubAttributes& attributes);

}  // namespace fiatlux::gl
