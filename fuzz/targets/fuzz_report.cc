// Fuzz target: every report writer, fed a CheckResult (and its lint diagnostics) built from fuzzed
// bytes: arbitrary strings (UTF-8, as every input is validated before it reaches a report), counts,
// NaN, ±Inf, huge and tiny numbers, missing and unknown term ids, images of any size up to 24×24.
// Each writer's output is serialised as the CLI does (dump(2) for JSON).
#include "check/check.h"
#include "fuzz_input.h"
#include "report/check_report.h"
#include "report/context.h"
#include "report/gradescope.h"
#include "report/html_report.h"
#include "report/junit.h"
#include "report/lint_report.h"
#include "report/plots.h"
#include "report/prairielearn.h"
#include "report/renders.h"
#include "report/residual_plot.h"
#include "report/sarif.h"
#include "report/score.h"

namespace fiatlux::fuzz {
namespace {

const char* const kTermIds[] = {"ambient",  "diffuse",          "specular", "attenuation", "spot",
                                "on_flags", "normal_transform", "sum",      "position",    "lint"};

std::string term_id(ByteReader& in) {
  const int k = in.small(10);
  return k < 10 ? kTermIds[k] : in.text(12);
}

glm::dvec3 vec(ByteReader& in) { return {in.number(), in.number(), in.number()}; }

Diagnostic diagnostic(ByteReader& in) {
  Diagnostic d;
  d.severity = static_cast<Severity>(in.small(2));
  d.rule = in.flag() ? in.text(20) : "uniform-missing";
  d.where.file = in.flag() ? "fuzz.frag" : in.text(16);
  d.where.line = in.flag() ? in.small(40) : in.integer();
  d.where.column = in.flag() ? in.small(80) : in.integer();
  d.message = in.text(80);
  d.hint = in.text(40);
  return d;
}

check::Fit fit(ByteReader& in) {
  check::Fit f;
  f.samples = in.integer();
  f.decidable = in.small(50);
  f.failed = in.small(50);
  f.undecidable = in.small(50);
  f.nan = in.small(5);
  f.inf = in.small(5);
  f.max_abs_error = in.number();
  f.max_rel_error = in.number();
  f.max_ratio = in.number();
  if (in.flag()) {
    check::SampleEval e;
    e.probe = in.text(12);
    e.index = in.integer();
    e.pixel = in.integer();
    e.p = vec(in);
    e.n = vec(in);
    e.decidable = in.flag();
    e.pass = in.flag();
    e.expected = vec(in);
    e.got = vec(in);
    e.bound = vec(in);
    e.ratio = in.number();
    f.worst = e;
  }
  return f;
}

check::TermResult term(ByteReader& in) {
  check::TermResult t;
  t.id = term_id(in);
  t.status = static_cast<check::TermStatus>(in.small(2));
  for (int i = in.small(3); i > 0; --i) t.probes.push_back(in.text(12));
  t.fit = fit(in);
  t.misplaced = in.integer();
  for (int i = in.small(2); i > 0; --i) t.notes.push_back(in.text(40));
  t.skipped_reason = in.text(30);
  if (in.flag()) {
    check::Diagnosis d;
    for (int i = in.small(3); i > 0; --i) d.mistakes.push_back(in.text(20));
    d.explanation = in.text(60);
    d.hint = in.text(40);
    d.residual = in.number();
    d.closest = in.text(20);
    for (int i = in.small(2); i > 0; --i) d.fitted[in.text(16)] = in.number();
    t.diagnosis = d;
  }
  return t;
}

check::PlotSeries series(ByteReader& in) {
  check::PlotSeries s;
  s.probe = in.text(12);
  s.term = term_id(in);
  s.description = in.text(40);
  const char* const quantities[] = {"n_dot_l", "angle_from_r", "distance", "spot_angle",
                                    "expected"};
  const int q = in.small(5);
  s.x_quantity = q < 5 ? quantities[q] : in.text(12);
  s.x_mark = in.number();
  for (int i = in.small(40); i > 0; --i) {
    check::PlotSample p;
    p.x = in.number();
    p.expected = vec(in);
    p.got = vec(in);
    p.ambient = vec(in);
    p.decidable = in.flag();
    p.pass = in.flag();
    s.samples.push_back(p);
  }
  return s;
}

check::RenderImage render(ByteReader& in) {
  check::RenderImage r;
  r.id = in.text(12);
  r.description = in.text(30);
  r.width = in.small(24);
  r.height = in.small(24);
  const auto n = static_cast<size_t>(r.width * r.height);
  const auto f = [&in] { return static_cast<float>(in.number()); };
  for (size_t i = 0; i < n; ++i) {
    r.state.push_back(static_cast<std::uint8_t>(in.small(2)));
    r.expected.emplace_back(f(), f(), f());
    r.got.emplace_back(f(), f(), f());
    r.ratio.push_back(f());
    r.failed.push_back(static_cast<std::uint8_t>(in.small(1)));
  }
  return r;
}

check::CheckResult check_result(ByteReader& in) {
  check::CheckResult r;
  const check::Verdict verdicts[] = {check::Verdict::Pass, check::Verdict::Fail,
                                     check::Verdict::Error};
  r.verdict = verdicts[in.small(2)];
  for (int i = in.small(6); i > 0; --i) r.lint.diagnostics.report(diagnostic(in));
  for (int i = in.small(2); i > 0; --i) r.driver.report(diagnostic(in));
  r.lint.compiled.vertex_ok = in.flag();
  r.lint.compiled.fragment_ok = in.flag();
  r.lint.compiled.linked = in.flag();
  for (int i = in.small(9); i > 0; --i) r.terms.push_back(term(in));
  for (int i = in.small(2); i > 0; --i) r.notes.push_back(in.text(40));
  for (int i = in.small(3); i > 0; --i) r.mistakes.push_back(in.text(20));
  r.renderer = {in.text(8), in.text(16), in.text(16), in.text(16), in.text(8)};
  for (int i = in.small(2); i > 0; --i) {
    r.vertex_outputs.push_back({in.text(12), in.text(30), in.flag()});
  }
  r.scene = in.text(12);
  r.quality = in.text(10);
  r.jit = in.text(8);
  r.timings = {in.number(), in.number(), in.number(), in.number(), in.number(), in.number()};
  r.error = in.text(40);
  for (int i = in.small(3); i > 0; --i) r.series.push_back(series(in));
  for (int i = in.small(2); i > 0; --i) r.renders.push_back(render(in));
  return r;
}

}  // namespace

int report_one(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const check::CheckResult r = check_result(in);
  report::ReportContext context;
  context.spec_name = in.text(12);
  context.vertex_path = "fuzz.vert";
  context.fragment_path = "fuzz.frag";
  const SourceFile vertex{"fuzz.vert", in.text(200)}, fragment{"fuzz.frag", in.text(200)};
  if (in.flag()) {
    context.vertex = &vertex;
    context.fragment = &fragment;
  }
  for (int i = in.small(3); i > 0; --i) context.points[term_id(in)] = in.number();
  context.version = "0.1.0";

  const report::TextStyle style{in.flag()};
  (void)report::lint_text(r.lint.diagnostics, style);
  (void)report::lint_json(r.lint.diagnostics).dump(2);
  (void)report::check_text(r, style);
  (void)report::check_json(r).dump(2);
  context.scoring.mode = in.flag() ? "per_term" : "per_mistake";
  context.scoring.partial = in.flag() ? "samples" : "none";
  context.scoring.round_to = in.flag() ? 0.5 : 0.01;
  context.scoring.rounding = in.flag() ? "nearest" : "down";
  (void)report::score_check(r, context.points);
  (void)report::check_text(r, style, context);
  (void)report::check_json(r, context).dump(2);
  for (const auto& item : report::score_check(r, context).items) (void)report::score_note(item);
  (void)report::gradescope_json(r, context).dump(2);
  (void)report::prairielearn_json(r, context).dump();
  (void)report::junit_xml(r, context);
  (void)report::html_report(r, context);
  report::SarifOptions sarif;
  sarif.version = "0.1.0";
  sarif.fallback_file = in.text(16);
  (void)report::sarif_json(r.lint.diagnostics, sarif).dump(2);
  (void)report::github_annotations(r.lint.diagnostics);
  for (const auto& s : r.series) {
    // Options are the caller's, not input: any size, but at least one passing point drawn
    // (max_points 0 divides by zero in plot_svg: a precondition, found by this target).
    (void)report::plot_svg(
        s, report::PlotOptions{in.small(400), in.small(300), static_cast<size_t>(1 + in.small(50)),
                               in.flag()});
    (void)report::plot_counts(s);
    (void)report::residual_svg(
        s, report::PlotOptions{in.small(400), in.small(300), static_cast<size_t>(in.small(50)),
                               in.flag()});
  }
  for (const auto& image : r.renders) {
    (void)report::render_stats(image);
    for (auto view : {report::RenderView::Reference, report::RenderView::Student,
                      report::RenderView::Difference, report::RenderView::Error})
      (void)report::png_data_url(report::render_view(image, view));
  }
  return 0;
}

}  // namespace fiatlux::fuzz

#ifdef FIATLUX_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fiatlux::fuzz::report_one(data, size);
}
#endif
