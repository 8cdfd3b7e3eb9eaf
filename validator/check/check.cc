#include "check/check.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <future>
#include <optional>
#include <set>

#include "check/check_steps.h"
#include "check/diagnose.h"
#include "harness/capture.h"
#include "harness/harness.h"

namespace fiatlux::check {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Every term the spec's lights call for, failed with `why`: a pair that never rendered scores 0.
std::vector<TermResult> unrendered_terms(const spec::Spec& spec, const std::string& why) {
  auto terms = score_terms(spec, {}, {});
  probes::CatalogueOptions copt;
  copt.lights = available_lights(spec);
  copt.grid = 2;
  std::set<std::string> present = {"position"};
  for (const auto& p : probes::catalogue(copt)) present.insert(probes::term_id(p.term));
  for (const auto& p : probes::mesh_probes(copt)) present.insert(probes::term_id(p.term));
  for (auto& t : terms) {
    if (!present.count(t.id)) continue;
    t.status = TermStatus::Fail;
    t.skipped_reason.clear();
    t.notes = {why};
  }
  return terms;
}

// llvmpipe's settings for this process unless the user chose otherwise: lower JIT optimisation
// (docs/QUALITY.md), and at quick and standard quality rasterising on the drawing thread
// (LP_NUM_THREADS=0): their draws are small, and handing each to rasteriser threads cost more than
// it saved (docs/BENCHMARKS.md); thorough's denser probes keep Mesa's threads. Mesa reads the
// variables when it makes its first context, so the first check in a process fixes them. Set
// before any thread of the check starts (setenv races with getenv).
struct DriverSettings {
  std::string jit, raster;
};
DriverSettings choose_driver_settings(Quality quality) {
  const char* keep = std::getenv("FIATLUX_JIT_OPT");
  if (!(keep && std::string(keep) == "1")) setenv("GALLIVM_PERF", "nopt", /*overwrite=*/0);
  if (quality != Quality::Thorough) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const char* perf = std::getenv("GALLIVM_PERF");
  const char* threads = std::getenv("LP_NUM_THREADS");
  DriverSettings s;
  s.jit = perf && *perf ? perf : "default";
  s.raster = !threads || !*threads             ? "default"
             : std::string(threads) == "0" ? "inline"
                                           : std::string(threads) + " threads";
  return s;
}

Observation hold(const probes::Probe& probe, harness::ProbeResult result) {
  Observation o;
  o.probe = &probe;
  o.result = std::move(result);
  return o;
}
Observation hold(const probes::MeshProbe& probe, harness::MeshResult result) {
  Observation o;
  o.mesh = &probe;
  o.mesh_result = std::move(result);
  return o;
}

// The driver's active uniforms against glslang's live set. Mesa keeps a whole struct active when
// any member is used and trims arrays to the highest index used, so the two differ legitimately;
// the notes say which way, because a host's glUniform call on an inactive name does nothing.
void note_uniform_differences(const frontend::Reflection& refl, const harness::DriverProgram& p,
                              std::vector<std::string>& notes) {
  std::set<std::string> driver, front;
  for (const auto& u : p.build.uniforms) {
    std::string n = u.name;
    if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0 && u.size > 1) n.resize(n.size() - 3);
    driver.insert(n);
  }
  for (const auto& u : refl.uniforms)
    if (u.live) front.insert(u.name);
  std::string kept, dropped;
  for (const auto& n : driver)
    if (!front.count(n) && n.rfind("gl_", 0) != 0) kept += (kept.empty() ? "" : ", ") + n;
  for (const auto& n : front)
    if (!driver.count(n)) dropped += (dropped.empty() ? "" : ", ") + n;
  if (!kept.empty())
    notes.push_back("the GL driver keeps active what glslang finds unused (their glUniform calls "
                    "still take effect): " + kept);
  if (!dropped.empty())
    notes.push_back("the GL driver optimised out what glslang finds used (glGetUniformLocation "
                    "returns -1 for them): " + dropped);
  if (!p.spec_uniforms_absent.empty()) {
    std::string names;
    for (const auto& n : p.spec_uniforms_absent) names += (names.empty() ? "" : ", ") + n;
    notes.push_back("spec uniforms the driver does not expose (the host cannot set them): " + names);
  }
}

// glslang rejected the pair: does the GL driver accept it? A student whose own driver compiled the
// shader deserves to know that the grader's front end, not a typo in the grader, rejects it.
void driver_second_opinion(const spec::Spec& spec, const SourceFile& vertex,
                           const SourceFile& fragment, gl::RenderBackend& backend,
                           CheckResult& out) {
  out.renderer = backend.info();
  harness::Harness harness(backend, spec);
  // The driver's messages stay out of the report: glslang's errors already point at the lines.
  DiagnosticSink driver;
  auto program = harness.build(vertex, fragment, driver, {});
  if (program.build.ok) {
    out.notes.push_back("glslang rejects the pair but the GL driver accepts it: the shaders rely "
                        "on something this driver tolerates and the GLSL specification (and "
                        "other drivers) do not; fix the errors above");
  } else {
    out.notes.push_back("the GL driver rejects the pair too");
  }
}

// Runs `work` on a thread of its own when `parallel` and one can be had, otherwise on the calling
// thread when its result is asked for.
template <typename Work>
auto beside(bool parallel, Work work) {
  return std::async(parallel ? std::launch::async | std::launch::deferred : std::launch::deferred,
                    std::move(work));
}

}  // namespace


const char* quality_name(Quality q) {
  switch (q) {
    case Quality::Quick: return "quick";
    case Quality::Standard: return "standard";
    case Quality::Thorough: return "thorough";
  }
  return "standard";
}

Expected<Quality> parse_quality(const std::string& s) {
  for (auto q : {Quality::Quick, Quality::Standard, Quality::Thorough})
    if (s == quality_name(q)) return q;
  return make_error(ErrorKind::Usage, "unknown quality '" + s + "'",
                    {}, "use quick, standard or thorough");
}

CheckResult run_check(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                      const CheckOptions& options) {
  const auto start = Clock::now();
  CheckResult out;
  out.quality = quality_name(options.quality);
  out.scene = spec.scene;
  // The report names the driver settings only once something was rendered. On two threads they
  // are set now, before the other thread starts; on one, once the lint has passed.
  DriverSettings driver;
  if (options.parallel) driver = choose_driver_settings(options.quality);
  probes::CatalogueOptions copt;
  copt.lights = available_lights(spec);
  copt.grid = options.grid > 0 ? options.grid
              : options.quality == Quality::Quick ? 16
              : options.quality == Quality::Thorough ? 64
                                                     : 32;
  copt.extremes = options.quality == Quality::Thorough;
  const auto meshes = options.quality == Quality::Quick ? std::vector<probes::MeshProbe>{}
                                                        : probes::mesh_probes(copt);

  const auto catalogue = probes::catalogue(copt);
  const auto settings = eval_settings(spec);
  // Everything drawn with the capture pass: the mesh probes, then the reports' render scene.
  std::vector<probes::MeshProbe> captured = meshes;
  if (options.keep_samples) captured.push_back(render_probe(copt.lights, 240, 180));

  // Side by side, on two threads (CheckOptions::parallel): this one makes its GL context while
  // the other lints (glslang, CPU only); when the lint passes, the other thread starts the mesh
  // probes' capture pass in a context of its own (harness/capture.h), whose JIT compile then
  // overlaps the student's, computes the exact model's prediction for every point sample and
  // counts the SPIR-V, while this one compiles and draws the student's pair. The result does not
  // depend on the overlap; only the time does.
  struct Linted {
    lint::LintResult lint;
    double ms = 0.0;
  };
  struct Beside {
    std::unique_ptr<harness::CaptureJob> captures;
    std::vector<std::vector<Prediction>> exact;  // per catalogue probe
    ShaderCost cost;
    double cost_ms = 0.0;
  };
  // The lint goes to this thread through a promise that outlives the worker (declared before it,
  // captured by reference, so a worker std::async could not start and runs later still has it).
  std::promise<Linted> lint_promise;
  auto lint_done = lint_promise.get_future();
  auto beside_work = beside(options.parallel, [&]() {
    Beside b;
    auto t0 = Clock::now();
    bool clean = false;
    try {
      Linted l{options.lint ? *options.lint : lint::run_lint(spec, vertex, fragment), 0.0};
      l.ms = ms_since(t0);
      clean = l.lint.stopping() == 0;
      lint_promise.set_value(std::move(l));
    } catch (...) {
      lint_promise.set_exception(std::current_exception());  // rethrown by lint_done.get()
      return b;
    }
    if (!clean) return b;
    if (!captured.empty() && options.parallel)
      b.captures = std::make_unique<harness::CaptureJob>(options.backend, captured);
    for (const auto& probe : catalogue) b.exact.push_back(predict_exact(probe, settings));
    t0 = Clock::now();
    if (options.cost) count_spirv(vertex, fragment, b.cost);
    b.cost_ms = ms_since(t0);
    return b;
  });
  // Beside the lint, the context; on one thread (or when no thread could be had) the lint comes
  // first, and a pair with lint errors makes no context at all (grade's template of unrendered
  // terms relies on that: its process forks afterwards).
  const bool overlapped =
      beside_work.wait_for(std::chrono::seconds(0)) != std::future_status::deferred;
  Expected<std::unique_ptr<gl::RenderBackend>> backend =
      make_error(ErrorKind::Unavailable, "no GL context made yet");
  auto t = Clock::now();
  if (overlapped) {
    backend = gl::RenderBackend::create(options.backend);
    out.timings.context_ms = ms_since(t);
  } else {
    beside_work.wait();
  }
  {
    Linted l = lint_done.get();
    out.lint = std::move(l.lint);
    out.timings.lint_ms = l.ms;
  }
  if (!overlapped && out.lint.stopping() == 0) {
    if (!options.parallel) driver = choose_driver_settings(options.quality);
    t = Clock::now();
    backend = gl::RenderBackend::create(options.backend);
    out.timings.context_ms = ms_since(t);
  }
  // The rest of the other thread's work: asked for when the meshes need the captures.
  Beside side;
  bool side_taken = false;
  auto take_side = [&]() {
    if (side_taken) return;
    side_taken = true;
    side = beside_work.get();
    out.cost = std::move(side.cost);
    out.timings.cost_ms = side.cost_ms;
  };
  if (out.lint.stopping() > 0) {
    out.verdict = "fail";
    out.notes.push_back(out.lint.compiled.ok()
                            ? "the harness cannot feed this interface (see the lint errors): "
                              "nothing was rendered"
                            : "the shaders do not compile or link: nothing was rendered");
    // Without a context (no driver) the lint errors stand alone.
    if (!out.lint.compiled.ok() && options.driver_second_opinion) {
      if (!overlapped) backend = gl::RenderBackend::create(options.backend);
      if (backend) driver_second_opinion(spec, vertex, fragment, **backend, out);
    }
    out.terms = unrendered_terms(spec, out.lint.compiled.ok()
                                           ? "not rendered: the harness cannot feed the shaders"
                                           : "not rendered: the shaders do not compile or link");
    out.timings.total_ms = ms_since(start);
    return out;
  }
  if (!backend) {
    out.verdict = "error";
    out.error = backend.error().message;
    out.timings.total_ms = ms_since(start);
    return out;
  }
  out.renderer = (*backend)->info();
  out.jit = driver.jit;
  out.raster = driver.raster;

  harness::Harness harness(**backend, spec);
  t = Clock::now();
  // Capture every float-vector vertex output besides gl_Position (the vertex stage on its own).
  std::vector<std::string> outputs;
  for (const auto& v : out.lint.compiled.reflection.vertex_outputs) {
    const auto& ty = v.type;
    if (ty.is_struct || ty.array_size != 0 || ty.is_integer || ty.has_bool || ty.is_double) continue;
    if (ty.name == "vec2" || ty.name == "vec3" || ty.name == "vec4" || ty.name == "float")
      outputs.push_back(v.name);
  }
  auto program = harness.build(vertex, fragment, out.driver, outputs);
  if (!program.build.ok && !build_at_driver_version(harness, vertex, fragment, outputs, program, out)) {
    take_side();
    out.timings.total_ms = ms_since(start);
    return out;
  }
  for (const auto& a : out.lint.compiled.reflection.attributes)
    if (a.location >= 0) program.fixed_inputs.emplace_back(a.name, a.location);
  out.timings.build_ms = ms_since(t);
  if (!program.build.ok) {
    out.verdict = "fail";
    out.notes.push_back("glslang accepted the pair but the GL driver rejects it (the renderer "
                        "line names it): see its messages");
    out.terms = unrendered_terms(spec, "not rendered: the GL driver rejects the shaders");
    take_side();
    out.timings.total_ms = ms_since(start);
    return out;
  }
  note_uniform_differences(out.lint.compiled.reflection, program, out.notes);
  if (program.build.feedback_dropped)
    out.notes.push_back("the driver could not capture gl_Position; landing is assumed, not checked");

  std::vector<Observation> observations;
  t = Clock::now();
  // Draws each probe; the first that cannot be drawn ends the check with verdict "error" (not the
  // student's fault: the driver failed).
  auto observe = [&](const auto& probes, auto&& draw) {
    for (const auto& probe : probes) {
      auto r = draw(probe);
      if (!r) {
        out.verdict = "error";
        out.error = "probe " + probe.id + ": " + r.error().message;
        out.timings.total_ms = ms_since(start);
        return false;
      }
      observations.push_back(hold(probe, std::move(*r)));
    }
    return true;
  };
  {
    // The point probes in one batch: on GL one framebuffer of tiles, read back once.
    std::string failed;
    auto points = harness.run_all(program, catalogue, &failed);
    if (!points) {
      out.verdict = "error";
      out.error = (failed.empty() ? "point probes" : "probe " + failed) + ": " +
                  points.error().message;
      out.timings.total_ms = ms_since(start);
      return out;
    }
    for (size_t k = 0; k < catalogue.size(); ++k)
      observations.push_back(hold(catalogue[k], std::move((*points)[k])));
  }
  // The capture pass drawn beside: used when it came from the same renderer; otherwise (no
  // thread, another backend answered, an error) each mesh probe draws its own here.
  take_side();
  for (size_t k = 0; k < catalogue.size() && k < side.exact.size(); ++k)
    observations[k].exact = &side.exact[k];
  std::vector<gl::Readback> seen;
  if (side.captures) {
    auto c = side.captures->take();
    if (c && c->renderer.backend == out.renderer.backend &&
        c->renderer.renderer == out.renderer.renderer && c->seen.size() == captured.size())
      seen = std::move(c->seen);
  }
  size_t mesh_index = 0;
  if (!observe(meshes, [&](const probes::MeshProbe& p) {
        const size_t i = mesh_index++;
        return harness.run_mesh(program, p, i < seen.size() ? &seen[i] : nullptr);
      }))
    return out;
  out.timings.draw_ms = ms_since(t);

  t = Clock::now();
  out.vertex_outputs = match_vertex_outputs(observations, program.captured_outputs);
  for (const auto& v : out.vertex_outputs)
    if (v.normal_matrix_missing)
      out.notes.push_back("vertex output '" + v.name + "' holds " + v.matches +
                          ": use mat3(transpose(inverse(model))) * normal");
  out.terms = score_terms(spec, observations, settings);
  // A scene that lists its terms scores only those.
  if (!spec.scene_terms.empty())
    for (auto& term : out.terms)
      if (std::find(spec.scene_terms.begin(), spec.scene_terms.end(), term.id) ==
          spec.scene_terms.end()) {
        term.status = TermStatus::Skipped;
        term.skipped_reason = "not part of scene '" + spec.scene + "'";
        term.diagnosis.reset();
      }
  if (options.diagnose)
    diagnose_terms(spec, observations, settings, out.terms,
                   /*pairs=*/options.quality != Quality::Quick);
  out.timings.evaluate_ms = ms_since(t);
  if (options.keep_samples) {  // pictures for the HTML and PrairieLearn reports (samples.h)
    out.series = plot_series(spec, observations, settings);
    const auto& scene = captured.back();
    const size_t at = captured.size() - 1;
    if (auto r = harness.run_mesh(program, scene, at < seen.size() ? &seen[at] : nullptr))
      out.renders.push_back(render_image(scene, *r, settings));
  }

  t = Clock::now();
  if (options.cost && !meshes.empty()) time_fragment(harness, program, meshes.front(), out.cost);
  else out.cost.not_timed = meshes.empty() ? "quick quality draws no mesh" : "not asked";
  out.timings.cost_ms += ms_since(t);

  bool failed = false;
  for (const auto& term : out.terms) {
    if (term.status == TermStatus::Fail) failed = true;
    if (term.diagnosis)
      for (const auto& m : term.diagnosis->mistakes)
        if (std::find(out.mistakes.begin(), out.mistakes.end(), m) == out.mistakes.end())
          out.mistakes.push_back(m);
  }
  out.verdict = failed ? "fail" : "pass";
  note_source_variants(vertex, fragment, out.terms);
  link_lint_to_terms(spec, out);
  out.timings.total_ms = ms_since(start);
  return out;
}

}  // namespace fiatlux::check
