#include "check/check.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <set>

#include "check/internal/check_steps.h"
#include "check/internal/diagnose.h"
#include "check/internal/prefetch.h"
#include "common/glsl_version.h"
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

// llvmpipe's settings in this process, as the report names them: the JIT optimisation and the
// rasteriser threads. The program set them before the first context (driver_policy, check.h);
// the check only reads them.
Renderer renderer_of(const gl::RendererInfo& i) {
  return {i.backend, i.vendor, i.renderer, i.version, i.device};
}

struct DriverSettings {
  std::string jit, raster;
};
DriverSettings read_driver_settings() {
  const char* perf = std::getenv("GALLIVM_PERF");
  const char* threads = std::getenv("LP_NUM_THREADS");
  DriverSettings s;
  s.jit = perf && *perf ? perf : "default";
  s.raster = !threads || !*threads         ? "default"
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
    if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0 && u.size > 1)
      n.resize(n.size() - 3);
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
    notes.push_back(
        "the GL driver keeps active what glslang finds unused (their glUniform calls "
        "still take effect): " +
        kept);
  if (!dropped.empty())
    notes.push_back(
        "the GL driver optimised out what glslang finds used (glGetUniformLocation "
        "returns -1 for them): " +
        dropped);
  if (!p.spec_uniforms_absent.empty()) {
    std::string names;
    for (const auto& n : p.spec_uniforms_absent) names += (names.empty() ? "" : ", ") + n;
    notes.push_back("spec uniforms the driver does not expose (the host cannot set them): " +
                    names);
  }
}

// glslang rejected the pair: does the GL driver accept it? A student whose own driver compiled the
// shader deserves to know that the grader's front end, not a typo in the grader, rejects it.
void driver_second_opinion(const spec::Spec& spec, const SourceFile& vertex,
                           const SourceFile& fragment, gl::RenderBackend& backend,
                           CheckResult& out) {
  out.renderer = renderer_of(backend.info());
  harness::Harness harness(backend, spec);
  // The driver's messages stay out of the report: glslang's errors already point at the lines.
  DiagnosticSink driver;
  auto program = harness.build(vertex, fragment, driver, {});
  if (program.build.ok) {
    out.notes.push_back(
        "glslang rejects the pair but the GL driver accepts it: the shaders rely "
        "on something this driver tolerates and the GLSL specification (and "
        "other drivers) do not; fix the errors above");
  } else {
    out.notes.push_back("the GL driver rejects the pair too");
  }
}

}  // namespace

gl::DriverPolicy driver_policy(Quality quality) {
  gl::DriverPolicy p;
  p.jit_nopt = true;
  p.inline_raster = quality != Quality::Thorough;
  return p;
}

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
  return make_error(ErrorKind::Usage, "unknown quality '" + s + "'", {},
                    "use quick, standard or thorough");
}

BackendSource::BackendSource(gl::BackendKind kind, gl::DrawClock* clock)
    : kind_(kind), clock_(clock) {}
BackendSource::BackendSource(gl::RenderBackend& given) : backend_(&given) {}

Expected<gl::RenderBackend*> BackendSource::get() {
  if (backend_) return backend_;
  if (failed_) return *failed_;
  auto made = gl::RenderBackend::create(*kind_, api_);
  if (!made) {
    failed_ = made.error();
    return *failed_;
  }
  owned_ = clock_ ? gl::clocked(std::move(*made), *clock_) : std::move(*made);
  backend_ = owned_.get();
  return backend_;
}

namespace {

Plan plan_check(const spec::Spec& spec, const CheckOptions& options) {
  Plan plan;
  plan.copt.lights = available_lights(spec);
  plan.copt.grid = options.grid > 0                       ? options.grid
                   : options.quality == Quality::Quick    ? 16
                   : options.quality == Quality::Thorough ? 64
                                                          : 32;
  plan.copt.extremes = options.quality == Quality::Thorough;
  if (options.quality != Quality::Quick) plan.meshes = probes::mesh_probes(plan.copt);
  plan.catalogue = probes::catalogue(plan.copt);
  plan.settings = eval_settings(spec);
  plan.captured = plan.meshes;
  if (options.keep_samples) plan.captured.push_back(render_probe(plan.copt.lights, 240, 180));
  return plan;
}

// Lint stopped the check: nothing is rendered, every term fails, and when glslang rejected the pair
// the driver is asked for its opinion (without a context the lint errors stand alone).
void stop_at_lint(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                  const CheckOptions& options, BackendSource& source, CheckResult& out) {
  const bool compiled = out.lint.compiled.ok();
  out.verdict = Verdict::Fail;
  out.notes.push_back(compiled ? "the harness cannot feed this interface (see the lint errors): "
                                 "nothing was rendered"
                               : "the shaders do not compile or link: nothing was rendered");
  if (!compiled && options.driver_second_opinion)
    if (auto backend = source.get()) driver_second_opinion(spec, vertex, fragment, **backend, out);
  out.terms = unrendered_terms(spec, compiled ? "not rendered: the harness cannot feed the shaders"
                                              : "not rendered: the shaders do not compile or link");
}

// The driver's compile and link of the student's pair, with every float-vector vertex output
// besides gl_Position captured (the vertex stage on its own). None when it stops the check.
std::optional<harness::DriverProgram> build_stage(const spec::Spec& spec, harness::Harness& harness,
                                                  const SourceFile& vertex,
                                                  const SourceFile& fragment, CheckResult& out) {
  std::vector<std::string> outputs;
  for (const auto& v : out.lint.compiled.reflection.vertex_outputs) {
    const auto& ty = v.type;
    if (ty.is_struct || ty.array_size != 0 || ty.is_integer || ty.has_bool || ty.is_double)
      continue;
    if (ty.name == "vec2" || ty.name == "vec3" || ty.name == "vec4" || ty.name == "float")
      outputs.push_back(v.name);
  }
  auto program = harness.build(vertex, fragment, out.driver, outputs);
  if (!program.build.ok &&
      !build_at_driver_version(harness, vertex, fragment, outputs, program, out))
    return std::nullopt;
  for (const auto& a : out.lint.compiled.reflection.attributes)
    if (a.location >= 0) program.fixed_inputs.emplace_back(a.name, a.location);
  if (!program.build.ok) {
    out.verdict = Verdict::Fail;
    out.notes.push_back(
        "glslang accepted the pair but the GL driver rejects it (the renderer "
        "line names it): see its messages");
    out.terms = unrendered_terms(spec, "not rendered: the GL driver rejects the shaders");
    return std::nullopt;
  }
  note_uniform_differences(out.lint.compiled.reflection, program, out.notes);
  if (program.build.feedback_dropped)
    out.notes.push_back(
        "the driver could not capture gl_Position; landing is "
        "assumed, not checked");
  return program;
}

struct Drawn {
  std::vector<Observation> observations;
  std::vector<gl::Readback> seen;  // the capture pass drawn beside, when it is usable
};

// Every probe drawn: the point probes in one batch (on GL one framebuffer of tiles, read back
// once), then the meshes with the capture pass drawn beside when it came from the same renderer
// (otherwise each mesh probe draws its own). The first draw that fails ends the check with verdict
// "error": not the student's fault, the driver failed.
std::optional<Drawn> draw_stage(harness::Harness& harness, const harness::DriverProgram& program,
                                const Plan& plan, Prefetch& prefetch, CheckResult& out) {
  Drawn d;
  std::string failed;
  auto points = harness.run_all(program, plan.catalogue, &failed);
  if (!points) {
    out.verdict = Verdict::Error;
    out.error =
        (failed.empty() ? "point probes" : "probe " + failed) + ": " + points.error().message;
    return std::nullopt;
  }
  for (size_t k = 0; k < plan.catalogue.size(); ++k)
    d.observations.push_back(hold(plan.catalogue[k], std::move((*points)[k])));
  Beside& side = prefetch.side();
  for (size_t k = 0; k < plan.catalogue.size() && k < side.exact.size(); ++k)
    d.observations[k].exact = &side.exact[k];
  if (side.captures) {
    auto c = side.captures->take();
    if (c && c->renderer.backend == out.renderer.backend &&
        c->renderer.renderer == out.renderer.renderer && c->seen.size() == plan.captured.size())
      d.seen = std::move(c->seen);
  }
  for (size_t i = 0; i < plan.meshes.size(); ++i) {
    const auto& probe = plan.meshes[i];
    auto r = harness.run_mesh(program, probe, i < d.seen.size() ? &d.seen[i] : nullptr);
    if (!r) {
      out.verdict = Verdict::Error;
      out.error = "probe " + probe.id + ": " + r.error().message;
      return std::nullopt;
    }
    d.observations.push_back(hold(probe, std::move(*r)));
  }
  return d;
}

// Term by term against the model, a scene's own terms only, then the failing terms diagnosed.
void score_stage(const spec::Spec& spec, const CheckOptions& options, const Plan& plan,
                 const harness::DriverProgram& program, const Drawn& drawn, CheckResult& out) {
  out.vertex_outputs = match_vertex_outputs(drawn.observations, program.captured_outputs);
  for (const auto& v : out.vertex_outputs)
    if (v.normal_matrix_missing)
      out.notes.push_back("vertex output '" + v.name + "' holds " + v.matches +
                          ": use mat3(transpose(inverse(model))) * normal");
  out.terms = score_terms(spec, drawn.observations, plan.settings);
  if (!spec.scene_terms.empty())
    for (auto& term : out.terms)
      if (std::find(spec.scene_terms.begin(), spec.scene_terms.end(), term.id) ==
          spec.scene_terms.end()) {
        term.status = TermStatus::Skipped;
        term.skipped_reason = "not part of scene '" + spec.scene + "'";
        term.diagnosis.reset();
      }
  if (options.diagnose)
    diagnose_terms(spec, drawn.observations, plan.settings, out.terms,
                   /*pairs=*/options.quality != Quality::Quick);
}

// What the reports show besides the terms: the pictures (keep_samples), the informative cost, the
// verdict, the mistakes named, the accepted variants' notes and the lint findings' links.
void report_stage(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                  const CheckOptions& options, const Plan& plan, harness::Harness& harness,
                  const harness::DriverProgram& program, const Drawn& drawn, CheckResult& out) {
  if (options.keep_samples) {  // pictures for the HTML and PrairieLearn reports (samples.h)
    out.series = plot_series(spec, drawn.observations, plan.settings);
    const auto& scene = plan.captured.back();
    const size_t at = plan.captured.size() - 1;
    if (auto r =
            harness.run_mesh(program, scene, at < drawn.seen.size() ? &drawn.seen[at] : nullptr))
      out.renders.push_back(render_image(scene, *r, plan.settings));
  }
  const auto t = Clock::now();
  if (options.cost && !plan.meshes.empty())
    time_fragment(harness, program, plan.meshes.front(), out.cost);
  else out.cost.not_timed = plan.meshes.empty() ? "quick quality draws no mesh" : "not asked";
  out.timings.cost_ms += ms_since(t);

  // A term the spec requires at highp may fail on the 16-bit model's evidence: before the verdict.
  note_half_precision(spec, fragment, plan, out.terms);
  bool failed = false;
  for (const auto& term : out.terms) {
    if (term.status == TermStatus::Fail) failed = true;
    if (term.diagnosis)
      for (const auto& m : term.diagnosis->mistakes)
        if (std::find(out.mistakes.begin(), out.mistakes.end(), m) == out.mistakes.end())
          out.mistakes.push_back(m);
  }
  out.verdict = failed ? Verdict::Fail : Verdict::Pass;
  note_source_variants(vertex, fragment, out.terms);
  link_lint_to_terms(spec, out);
}

// Times `step` into `ms`.
template <typename Step>
auto timed(double& ms, Step step) {
  const auto t0 = Clock::now();
  struct Record {
    double& ms;
    Clock::time_point t0;
    ~Record() { ms += ms_since(t0); }
  } record{ms, t0};
  return step();
}

// The context the spec's host makes for this pair: the one its #version line means (GLSL ES in
// an ES context, legacy GLSL in a compatibility one) when the spec accepts that version and
// profile, else the core context of a desktop host (where Mesa still compiles GLSL ES).
gl::ContextApi context_api_for(const spec::Spec& spec, const SourceFile& vertex) {
  const VersionLine v = find_version(vertex);
  const GlslProfile profile = v.glsl_profile();
  const auto& versions = spec.glsl_versions;
  const auto& profiles = spec.glsl_profiles;
  const bool accepted =
      std::find(versions.begin(), versions.end(), v.number == 0 ? 110 : v.number) !=
          versions.end() &&
      std::find(profiles.begin(), profiles.end(), glsl_profile_name(profile)) != profiles.end();
  if (!accepted) return gl::ContextApi::Core;
  switch (profile) {
    case GlslProfile::ES: return gl::ContextApi::ES;
    case GlslProfile::Compatibility: return gl::ContextApi::Compatibility;
    case GlslProfile::Core: break;
  }
  return gl::ContextApi::Core;
}

void run_stages(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                const CheckOptions& options, BackendSource& source, CheckResult& out) {
  source.use_api(context_api_for(spec, vertex));
  // The report names the driver settings only once something was rendered.
  DriverSettings driver;
  const Plan plan = plan_check(spec, options);
  Prefetch prefetch(spec, vertex, fragment, options, plan,
                    options.parallel ? source.kind() : std::nullopt);
  // Beside the lint, the context; on one thread the lint comes first, and a pair that lint stops
  // makes no context at all (grade's template of unrendered terms relies on that: its process forks
  // afterwards).
  if (prefetch.overlapped()) (void)timed(out.timings.context_ms, [&] { return source.get(); });
  {
    Linted l = prefetch.lint();
    out.lint = std::move(l.lint);
    out.timings.lint_ms = l.ms;
  }
  if (out.lint.stopping() > 0) return stop_at_lint(spec, vertex, fragment, options, source, out);
  driver = read_driver_settings();
  auto backend = timed(out.timings.context_ms, [&] { return source.get(); });
  if (!backend) {
    out.verdict = Verdict::Error;
    out.error = backend.error().message;
    return;
  }
  out.renderer = renderer_of((*backend)->info());
  out.jit = driver.jit;
  out.raster = driver.raster;
  harness::Harness harness(**backend, spec);
  auto program = timed(out.timings.build_ms,
                       [&] { return build_stage(spec, harness, vertex, fragment, out); });
  // The rest of the other thread's work is taken before any exit, so its cost is reported.
  auto take_cost = [&] {
    Beside& side = prefetch.side();
    out.cost = std::move(side.cost);
    out.timings.cost_ms += side.cost_ms;
  };
  if (!program) return take_cost();
  auto drawn = timed(out.timings.draw_ms,
                     [&] { return draw_stage(harness, *program, plan, prefetch, out); });
  take_cost();
  if (!drawn) return;
  timed(out.timings.evaluate_ms, [&] { score_stage(spec, options, plan, *program, *drawn, out); });
  report_stage(spec, vertex, fragment, options, plan, harness, *program, *drawn, out);
}

}  // namespace

CheckResult run_check(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                      const CheckOptions& options, BackendSource& backend) {
  const auto start = Clock::now();
  CheckResult out;
  out.quality = quality_name(options.quality);
  out.scene = spec.scene;
  run_stages(spec, vertex, fragment, options, backend, out);
  out.timings.total_ms = ms_since(start);
  return out;
}

CheckResult run_check(const spec::Spec& spec, const SourceFile& vertex, const SourceFile& fragment,
                      const CheckOptions& options) {
  BackendSource source(options.backend, options.draw_clock);
  return run_check(spec, vertex, fragment, options, source);
}

}  // namespace fiatlux::check
