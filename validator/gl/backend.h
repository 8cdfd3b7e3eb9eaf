// The GL seam: one abstract RenderBackend, created by kind, with a stub for unit tests.
//
// Lifecycle (one backend = one GL context, owned by one thread):
//   1. RenderBackend::create(kind, api) makes a headless context current — desktop GL 3.3+ core,
//      desktop compatibility (legacy GLSL) or OpenGL ES 3 — or fails with an Error saying why (no
//      EGL display, no OSMesa, OSMesa has no ES, ...). BackendKind::Auto tries EGL surfaceless,
//      then OSMesa, and info().backend says which it got.
//   2. build_program() compiles and links a vertex + fragment pair through the driver. It always
//      returns the driver's info logs; ProgramBuild::ok says whether linking succeeded. Several
//      programs may live at once (the student's, and the toolkit's own capture shader).
//   3. For each draw: set_uniform() any number of times on a program (values persist in the
//      program between draws, as in GL), then draw() with the vertex data; it returns the RGBA32F
//      colour of every pixel, unclamped, and, when asked, the transform-feedback capture.
//   4. Destruction releases the program objects and the context.
// No method throws; GL errors come back as Error values naming the call that failed.
// Several backends may coexist in one thread (each call makes its own context current). create()
// disables Mesa's on-disk shader cache unless MESA_SHADER_CACHE_DISABLE/_DIR is already set, so
// behaviour and timings do not depend on the home directory. See validator/gl/README.md for
// measurements.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/expected.h"

namespace fiatlux::gl {

enum class BackendKind { Auto, Egl, EglDevice, OSMesa, Stub };
const char* backend_kind_name(BackendKind k);                  // "auto", "egl", ...
Expected<BackendKind> parse_backend_kind(const std::string&);  // the --backend values

// The API a context speaks, chosen from the shaders' #version lines (check/check.cc): desktop
// core for GLSL 1.40 and later; desktop compatibility for legacy GLSL (1.10-1.30, or a
// "compatibility" profile), whose built-ins gl_Vertex, gl_Normal, gl_ModelViewMatrix, ... the
// fixed-function state feeds; OpenGL ES 3 for GLSL ES 1.00 and 3.x.
enum class ContextApi { Core, Compatibility, ES };
const char* context_api_name(ContextApi a);  // "core", "compatibility", "es"

// Built-in vertex inputs of legacy GLSL, fed through the fixed-function arrays of a
// compatibility context (VertexInput::fixed).
enum class FixedArray { None, Vertex, Normal };

// The fixed-function matrices a compatibility context keeps, set with set_uniform under these
// names (column-major mat4); gl_ModelViewProjectionMatrix and gl_NormalMatrix follow from them.
inline constexpr const char* kModelViewMatrix = "gl_ModelViewMatrix";
inline constexpr const char* kProjectionMatrix = "gl_ProjectionMatrix";

struct RendererInfo {
  std::string backend;  // "egl", "egl-device", "osmesa" or "stub"
  ContextApi api = ContextApi::Core;
  std::string vendor;    // GL_VENDOR
  std::string renderer;  // GL_RENDERER
  std::string version;   // GL_VERSION
  std::string device;    // egl-device only: the DRM node, or "software"; empty otherwise
};

// The GLSL types fiatlux binds. Values are stored as floats or ints, column-major for matrices.
// The sampler types take the one texel of a constant texture (RGBA for Sampler2D and SamplerCube,
// every face alike; the depth for Sampler2DShadow, compared with GL_LEQUAL): set_uniform makes the
// texture (RGBA32F or DEPTH_COMPONENT32F, nearest filtering, so a read returns the value exactly),
// binds it to a texture unit of the program's own and points the sampler at that unit.
enum class ValueType {
  Bool,
  Int,
  Float,
  Vec2,
  Vec3,
  Vec4,
  Mat3,
  Mat4,
  Sampler2D,
  SamplerCube,
  Sampler2DShadow
};
// The sampler type a driver's GL type enum names (GL_SAMPLER_2D, ...), if it is one fiatlux feeds.
bool sampler_value_type(unsigned gl_type, ValueType* out);
const char* value_type_glsl(ValueType t);  // "bool", "vec3", ...
int value_type_components(ValueType t);    // 1, 3, 16, ...

struct UniformValue {
  ValueType type = ValueType::Float;
  std::vector<float> f;  // for float types (components × count)
  std::vector<int> i;    // for bool and int (components × count)
  int count = 1;         // > 1 for arrays set in one call
};

// A uniform as the driver reports it (glGetActiveUniform).
struct ActiveUniform {
  std::string name;  // e.g. "dirLight.on", "pointLights[0].pos", "weights[0]"
  unsigned gl_type = 0;
  int size = 1;  // array size as the driver trimmed it
  int location = -1;
};

struct ActiveAttribute {
  std::string name;
  unsigned gl_type = 0;
  int location = -1;
};

struct ProgramSource {
  std::string vertex_path, vertex_text;  // paths only label the logs
  std::string fragment_path, fragment_text;
  // Vertex-shader outputs to capture by transform feedback (names as GLSL spells them, e.g.
  // "gl_Position", "fragNormal"), interleaved in this order. Set before linking, as GL requires.
  std::vector<std::string> feedback_varyings;
};

using ProgramId = int;

struct ProgramBuild {
  bool ok = false;  // linked
  bool vertex_compiled = false;
  bool fragment_compiled = false;
  std::string vertex_log, fragment_log, link_log;  // the driver's text, unchanged
  ProgramId id = -1;                               // valid when ok
  std::vector<ActiveUniform> uniforms;
  std::vector<ActiveAttribute> attributes;
  std::vector<int> feedback_components;  // floats per captured varying, in feedback_varyings order
  // Linking with feedback_varyings failed (one is not a vertex output) but linking without them
  // worked: the program is usable, cannot capture, and link_log says so. feedback_components is
  // then empty.
  bool feedback_dropped = false;
};

enum class Primitive { Points, Triangles };

struct VertexInput {
  int location = -1;                    // attribute location in the program; -1: skip this input
  int components = 3;                   // floats per vertex
  std::vector<float> data;              // components × vertex count
  FixedArray fixed = FixedArray::None;  // a legacy built-in input instead (location ignored)
};

struct DrawCall {
  ProgramId program = -1;
  Primitive primitive = Primitive::Points;
  int width = 0, height = 0;        // framebuffer size; colour is RGBA32F
  std::vector<VertexInput> inputs;  // one per attribute
  std::vector<uint32_t> indices;    // for Triangles; empty draws arrays
  size_t vertex_count = 0;
  bool capture_feedback = false;  // requires Points and no indices
  int color_attachments = 1;      // >1 for the toolkit's own capture shader (MRT)
  // GL_LEQUAL against a depth of 1 cleared before the draw. The harness sets it for point probes
  // too: llvmpipe then shares one fragment-shader variant between the points and the meshes, and
  // compiles it as one function rather than two (without a depth test it also builds a whole-tile
  // path), so the student's program costs one JIT compile instead of two. A point sample passes
  // unless the shader writes gl_FragDepth beyond 1.
  bool depth_test = false;
  // Every attachment is cleared to this before drawing. A pixel no fragment reached reads back
  // exactly this value, so with the default 0 it cannot be told from a shader that wrote 0:
  // checks that must know coverage use a sentinel here or an attachment the shader always
  // writes (e.g. alpha = 1 in the capture shader).
  std::array<float, 4> clear_color = {0.0f, 0.0f, 0.0f, 0.0f};
  // > 0: the draw is made this many times, each timed on its own (Readback::timing;
  // gl_timing.cc), and the readback holds the last, the same image one draw gives. Draw the same
  // state once before timing it, or the first repeat includes its JIT compile. Not with
  // capture_feedback. The stub ignores it.
  int timed_repeats = 0;
};

// What DrawCall::timed_repeats measured: medians over the repeats of one draw's cost.
struct DrawTiming {
  int repeats = 0;         // 0: not measured
  double wall_ms = 0.0;    // glFinish, clear + draw, glFinish: the caller's wall-clock time
  double query_ms = -1.0;  // GL_TIME_ELAPSED around the draw; -1 when the driver gave none
};

struct Readback {
  int width = 0, height = 0;
  // attachments[k] is width×height×4 floats, row 0 at the bottom (GL's order).
  std::vector<std::vector<float>> attachments;
  // vertex_count × sum(feedback_components), interleaved. Integer varyings arrive as their bit
  // patterns (std::bit_cast<int32_t> them back).
  std::vector<float> feedback;
  DrawTiming timing;  // with DrawCall::timed_repeats
};

// One draw of a batch: its uniforms, set on call.program just before it, then the draw.
struct BatchDraw {
  std::vector<std::pair<std::string, UniformValue>> uniforms;
  DrawCall call;
};

struct BatchResult {
  Readback readback;               // what draw(call) would have returned
  std::vector<std::string> unset;  // the uniforms set_uniform() returned false for
};

class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  static Expected<std::unique_ptr<RenderBackend>> create(BackendKind kind,
                                                         ContextApi api = ContextApi::Core);

  virtual const RendererInfo& info() const = 0;
  virtual ProgramBuild build_program(const ProgramSource& source) = 0;
  // In a compatibility context, kModelViewMatrix and kProjectionMatrix load the fixed-function
  // matrices instead (true when loaded; false in other contexts).
  // False when the driver has no location for `name` (optimised out or never declared): the
  // caller records it; it is not an error. Also false when the program id is unknown, the value
  // holds fewer than components × count numbers, or the driver rejects the call (a type that does
  // not match the declaration); then nothing was set.
  virtual bool set_uniform(ProgramId program, const std::string& name,
                           const UniformValue& value) = 0;
  virtual Expected<Readback> draw(const DrawCall& call) = 0;
  // Several draws, each as if its uniforms were set and it were drawn alone; the default does
  // exactly that, one after the other. The GL backends draw a batch of point draws of one size
  // and state into tiles of one framebuffer (viewport and scissor per tile) and read it back
  // once, which spares llvmpipe a flush and a wait per draw; `tiles` false forbids that (a shader
  // that reads gl_FragCoord would see its tile's offset). On an error nothing of the batch is
  // returned; the message names the draw ("draw 3 of 16: ...") and `*failed`, when given, holds
  // its index.
  virtual Expected<std::vector<BatchResult>> draw_batch(const std::vector<BatchDraw>& draws,
                                                        bool tiles, size_t* failed = nullptr);
};

}  // namespace fiatlux::gl
