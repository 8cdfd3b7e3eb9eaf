#include "harness/harness.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <regex>
#include <set>

#include "common/glsl_version.h"
#include "common/rule_ids.h"
#include "common/strings.h"
#include "frontend/info_log.h"

namespace fiatlux::harness {
namespace {

// The text the driver compiles: the host's defines in, and in GLSL ES every float at full
// precision, as desktop browsers compute WebGL (mediump and lowp are hints there). llvmpipe, on a
// CPU with F16C, computes mediump at 16 bits: a correct `precision mediump float;` pair then
// misses every term by far more than the fp32 tolerance (docs/PLATFORM.md).
std::string driver_text(const SourceFile& file) {
  if (find_version(file).glsl_profile() != GlslProfile::ES) return text_with_defines(file);
  SourceFile full = file;
  full.defines.push_back({"mediump", "highp"});
  full.defines.push_back({"lowp", "highp"});
  return text_with_defines(full);
}

// A fixed-function built-in (gl_LightSource[i].*, gl_FrontMaterial.*, gl_LightModel.ambient)
// that the context did not take: only a compatibility-profile context has that state, and GL
// rejects some values (a spotCutoff above 90 degrees, a shininess above 128).
bool fixed_function_builtin(const std::string& name) {
  return name.rfind("gl_LightSource[", 0) == 0 || name.rfind("gl_FrontMaterial.", 0) == 0 ||
         name == "gl_LightModel.ambient";
}

std::string value_words(const gl::UniformValue& v) {
  std::string s;
  for (float x : v.f) s += (s.empty() ? "" : ", ") + short_num(x);
  for (int x : v.i) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return v.f.size() + v.i.size() == 1 ? s : "(" + s + ")";
}

// Why the harness cannot give the shaders a fixed-function built-in the spec binds.
std::optional<Error> fixed_function_unset(const gl::RenderBackend& backend,
                                          const gl::BatchDraw& draw, const gl::BatchResult& drawn) {
  for (const auto& name : drawn.unset) {
    if (!fixed_function_builtin(name)) continue;
    // The check keeps the message alone: it says the reason and the remedy.
    if (backend.info().api != gl::ContextApi::Compatibility)
      return make_error(ErrorKind::Unavailable,
                        name + " needs a compatibility-profile context, and this one is " +
                            gl::context_api_name(backend.info().api) +
                            ": the spec's fixed-function lights and material are for legacy "
                            "GLSL pairs (#version 110 to 130)");
    std::string value;
    for (const auto& [n, v] : draw.uniforms)
      if (n == name) value = value_words(v);
    return make_error(ErrorKind::Unavailable,
                      "the compatibility context rejects " + name + " = " + value +
                          " (glLightfv, glMaterialfv or glLightModelfv take a shininess and a "
                          "spot exponent up to 128, a cutoff up to 90 degrees)");
  }
  return std::nullopt;
}

}  // namespace

void remap_driver_log(const std::string& log, const SourceFile& file, const RuleId& rule,
                      DiagnosticSink& sink) {
  // Mesa: "0:12(5): error: `foo' undeclared"; other drivers: "0(12) : error C1008: ...".
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\): (error|warning): (.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\) : (error|warning) ([^:]*): (.*)$)");
  for (const auto& line : split_lines(log)) {
    std::smatch m;
    if (std::regex_match(line, m, mesa)) {
      sink.report(rule.at(m[4] == "error" ? Severity::Error : Severity::Warning),
                  Location{file.path, std::stoi(m[2]), std::stoi(m[3])}, m[5],
                  "the GL driver rejects this line");
    } else if (std::regex_match(line, m, nvidia)) {
      const int l = std::stoi(m[2]);
      sink.report(rule.at(m[3] == "error" ? Severity::Error : Severity::Warning),
                  Location{file.path, l, frontend::column_of_token(file.text, l, "")}, m[5],
                  "the GL driver rejects this line");
    } else if (!line.empty() && line.find_first_not_of(" \t") != std::string::npos) {
      sink.report(rule, Location{file.path}, line, "");
    }
  }
}

DriverProgram Harness::build(const SourceFile& vertex, const SourceFile& fragment,
                             DiagnosticSink& sink, const std::vector<std::string>& outputs) {
  DriverProgram out;
  gl::ProgramSource src{
      vertex.path, driver_text(vertex), fragment.path, driver_text(fragment), {"gl_Position"}};
  for (const auto& o : outputs) src.feedback_varyings.push_back(o);
  out.build = backend_.build_program(src);
  if (out.build.ok && !out.build.feedback_dropped) out.captured_outputs = outputs;
  if (out.build.feedback_dropped && !outputs.empty()) {
    // One of the outputs could not be captured: keep at least gl_Position.
    src.feedback_varyings = {"gl_Position"};
    out.build = backend_.build_program(src);
  }
  if (!out.build.vertex_compiled)
    remap_driver_log(out.build.vertex_log, vertex, rules::kDriverCompileError, sink);
  if (!out.build.fragment_compiled)
    remap_driver_log(out.build.fragment_log, fragment, rules::kDriverCompileError, sink);
  if (out.build.vertex_compiled && out.build.fragment_compiled && !out.build.ok)
    remap_driver_log(out.build.link_log, fragment, rules::kDriverLinkError, sink);
  if (!out.build.ok) return out;
  // What a shader sees of where its fragment lies moves with a tile's offset (draw_batch).
  for (const char* name : {"gl_FragCoord", "gl_PointCoord", "gl_SamplePosition", "interpolateAt"})
    out.reads_fragment_position |= fragment.text.find(name) != std::string::npos;
  // Which spec uniforms the driver exposes: a name it lacks is optimised out (lint reports it).
  std::set<std::string> active;
  for (const auto& u : out.build.uniforms) {
    active.insert(u.name);
    auto b = u.name.rfind("[0]");
    if (b != std::string::npos && b + 3 == u.name.size()) {
      const std::string base = u.name.substr(0, b);
      active.insert(base);
      for (int i = 1; i < u.size; ++i) active.insert(base + "[" + std::to_string(i) + "]");
    }
  }
  probes::Probe any;
  for (const auto& [name, value] : uniforms_for(spec_, any))
    if (!active.count(name) && name.rfind("gl_", 0) != 0 &&
        std::none_of(spec_.set.begin(), spec_.set.end(),
                     [&](const auto& f) { return f.name == name; }))
      out.spec_uniforms_absent.push_back(name);
  return out;
}

void Harness::locate_inputs(const DriverProgram& program, gl::VertexInput& pos,
                            gl::VertexInput& nrm) const {
  const auto* pa = spec_.attribute("position");
  const auto* na = spec_.attribute("normal");
  pos.location = pa && pa->location ? *pa->location : -1;
  nrm.location = na && na->location ? *na->location : -1;
  // As the host does: where the spec fixes a location L and the shader fixes the input of the
  // spec's name, or some input at L, the host's data goes to L whatever the shader calls it there
  // (a shader with position and normal swapped sees them swapped). Otherwise the input is found by
  // the spec's name at the location the linker gave it.
  auto host_feeds_fixed = [&](const spec::Field* f) {
    if (!f || !f->location) return false;
    for (const auto& [name, at] : program.fixed_inputs)
      if (name == f->name || at == *f->location) return true;
    return false;
  };
  const bool pos_fixed = host_feeds_fixed(pa), nrm_fixed = host_feeds_fixed(na);
  // Legacy GLSL's built-in inputs come through the fixed-function arrays.
  if (pa && pa->name == "gl_Vertex") pos.fixed = gl::FixedArray::Vertex;
  if (na && na->name == "gl_Normal") nrm.fixed = gl::FixedArray::Normal;
  for (const auto& a : program.build.attributes) {
    if (pa && a.name == pa->name && !pos_fixed) pos.location = a.location;
    if (na && a.name == na->name && !nrm_fixed) nrm.location = a.location;
  }
}

std::vector<gl::VertexInput> Harness::constant_inputs(const DriverProgram& program,
                                                      size_t vertices) const {
  std::vector<gl::VertexInput> out;
  for (const auto& f : spec_.attributes) {
    if (f.value.empty()) continue;  // position and normal: the probe's own
    gl::VertexInput in;
    in.location = f.location.value_or(-1);
    for (const auto& a : program.build.attributes)
      if (a.name == f.name) in.location = a.location;
    if (in.location < 0) continue;  // the shaders do not read it
    in.components = static_cast<int>(f.value.size());
    in.data.reserve(vertices * f.value.size());
    for (size_t v = 0; v < vertices; ++v)
      for (double x : f.value) in.data.push_back(static_cast<float>(x));
    out.push_back(std::move(in));
  }
  return out;
}

void Harness::set_mesh_uniforms(const DriverProgram& program, const probes::MeshProbe& probe) {
  probes::Probe as_points;
  as_points.scene = probe.scene;
  as_points.model_matrix = probe.model_matrix;
  as_points.camera = probe.camera;
  for (const auto& [name, value] : uniforms_for(spec_, as_points, &program.build.uniforms))
    backend_.set_uniform(program.build.id, name, value);
}

gl::BatchDraw Harness::point_draw(const DriverProgram& program, const probes::Probe& probe) const {
  gl::BatchDraw d;
  d.uniforms = uniforms_for(spec_, probe, &program.build.uniforms);
  // Object-space inputs: p_obj = M⁻¹·p; the shader maps normals by inverse(transpose(mat3(M))),
  // so n_obj = transpose(mat3(M))·n reproduces n (up to length, which normal_scale sets).
  const glm::dmat4 inv = glm::inverse(probe.model_matrix);
  const glm::dmat3 normal_back = glm::transpose(glm::dmat3(probe.model_matrix));
  gl::VertexInput pos, nrm;
  locate_inputs(program, pos, nrm);
  for (const auto& s : probe.samples) {
    const glm::dvec3 po = glm::dvec3(inv * glm::dvec4(s.p, 1.0));
    const glm::dvec3 no = glm::normalize(normal_back * s.n) * probe.normal_scale;
    for (int k = 0; k < 3; ++k) {
      pos.data.push_back(static_cast<float>(po[k]));
      nrm.data.push_back(static_cast<float>(no[k]));
    }
  }
  gl::DrawCall& call = d.call;
  call.program = program.build.id;
  call.primitive = gl::Primitive::Points;
  call.width = probe.camera.width;
  call.height = probe.camera.height;
  call.inputs = {pos, nrm};
  for (auto& in : constant_inputs(program, probe.samples.size()))
    call.inputs.push_back(std::move(in));
  call.vertex_count = probe.samples.size();
  call.capture_feedback = !program.build.feedback_components.empty();
  call.depth_test = true;  // the meshes' state: one JIT compile serves both (DrawCall)
  return d;
}

Expected<ProbeResult> Harness::run(const DriverProgram& program, const probes::Probe& probe) {
  auto all = run_all(program, {probe});
  if (!all) return all.error();
  return std::move(all->front());
}

Expected<std::vector<ProbeResult>> Harness::run_all(const DriverProgram& program,
                                                    const std::vector<probes::Probe>& probes,
                                                    std::string* failed_probe) {
  if (!program.build.ok)
    return make_error(ErrorKind::Internal, "probe run on a program that did not link");
  std::vector<gl::BatchDraw> draws;
  draws.reserve(probes.size());
  for (const auto& probe : probes) draws.push_back(point_draw(program, probe));
  size_t failed = SIZE_MAX;  // stays so for an error no one draw caused
  auto drawn = backend_.draw_batch(draws, /*tiles=*/!program.reads_fragment_position, &failed);
  if (!drawn) {
    if (failed_probe != nullptr && failed < probes.size()) *failed_probe = probes[failed].id;
    return drawn.error();
  }
  for (size_t k = 0; k < probes.size(); ++k)
    if (auto e = fixed_function_unset(backend_, draws[k], (*drawn)[k])) {
      if (failed_probe != nullptr) *failed_probe = probes[k].id;
      return *e;
    }
  std::vector<ProbeResult> out;
  out.reserve(probes.size());
  for (size_t k = 0; k < probes.size(); ++k)
    out.push_back(read_points(program, probes[k], draws[k].call, (*drawn)[k]));
  return out;
}

ProbeResult Harness::read_points(const DriverProgram& program, const probes::Probe& probe,
                                 const gl::DrawCall& call, gl::BatchResult& drawn) const {
  ProbeResult result;
  result.unset = std::move(drawn.unset);
  const gl::Readback* rb = &drawn.readback;
  const auto& image = rb->attachments.at(0);
  const auto& comps = program.build.feedback_components;
  int stride = 0;
  for (int c : comps) stride += c;
  result.outputs.assign(program.captured_outputs.size(), {});
  for (size_t i = 0; i < probe.samples.size(); ++i) {
    const auto& s = probe.samples[i];
    bool landed = true;
    if (!comps.empty() && comps[0] >= 4 &&
        rb->feedback.size() >= (i + 1) * static_cast<size_t>(stride)) {
      const float* c = &rb->feedback[i * static_cast<size_t>(stride)];
      int offset = comps[0];
      for (size_t k = 0; k < result.outputs.size() && k + 1 < comps.size(); ++k) {
        glm::vec4 v(0.0f);
        for (int j = 0; j < comps[k + 1] && j < 4; ++j) v[j] = c[offset + j];
        result.outputs[k].push_back(v);
        offset += comps[k + 1];
      }
      const double w = c[3];
      if (!(w > 0.0) || !std::isfinite(c[0]) || !std::isfinite(c[1])) {
        landed = false;
      } else {
        const int px = static_cast<int>(std::floor((c[0] / w * 0.5 + 0.5) * call.width));
        const int py = static_cast<int>(std::floor((c[1] / w * 0.5 + 0.5) * call.height));
        const double z = c[2] / w;
        landed = px + py * call.width == s.pixel && z >= -1.0 && z <= 1.0;
      }
    }
    result.landed.push_back(landed);
    if (!landed) ++result.misplaced;
    const size_t at = static_cast<size_t>(s.pixel) * 4;
    result.color.emplace_back(image[at], image[at + 1], image[at + 2], image[at + 3]);
  }
  return result;
}

}  // namespace fiatlux::harness
