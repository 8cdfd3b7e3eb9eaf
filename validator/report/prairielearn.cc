#include "report/prairielearn.h"

#include "report/check_report.h"
#include "report/plots.h"
#include "report/renders.h"
#include "report/score.h"
#include "report/term_text.h"

namespace fiatlux::report {
namespace {

struct Budget {
  bool test_images = true;
  bool top_images = true;
  size_t output_chars = std::string::npos;  // per output field
};

std::string cut(const std::string& s, size_t limit) {
  if (s.size() <= limit) return s;
  size_t at = limit;
  while (at > 0 && (static_cast<unsigned char>(s[at]) & 0xC0) == 0x80) --at;  // whole UTF-8
  return s.substr(0, at) +
         "\n... (cut to fit PrairieLearn's 1 MB limit: run fiatlux check "
         "--html for the full report)\n";
}

nlohmann::json image(const std::string& label, const std::string& url) {
  return {{"label", label}, {"url", url}};
}

// The plot of a failing term's worst probe, as a standalone SVG.
std::string worst_plot(const check::CheckResult& r, const std::string& term) {
  const check::PlotSeries* worst = nullptr;
  int most = 0;
  for (const auto& s : r.series) {
    if (s.term != term) continue;
    const int failed = plot_counts(s).failed;
    if (failed > most) {
      most = failed;
      worst = &s;
    }
  }
  if (!worst) return "";
  PlotOptions o;
  o.standalone = true;
  o.max_points = 250;
  return data_url("image/svg+xml", plot_svg(*worst, o));
}

nlohmann::json build(const check::CheckResult& r, const ReportContext& context,
                     const PrairieLearnOptions& options, const Budget& b) {
  const Score score = score_check(r, context);
  const auto errors = compile_errors(r);
  const bool gradable = r.verdict != check::Verdict::Error && errors.empty();
  nlohmann::json tests = nlohmann::json::array();
  const std::string findings = findings_text(r);
  tests.push_back({{"name", "Lint"},
                   {"description", "uniform names and types, the stage interface, compiling"},
                   {"points", 0},
                   {"max_points", 0},
                   {"message", findings.empty() ? "no findings" : verdict_line(r, score)},
                   {"output", cut(findings, b.output_chars)},
                   {"images", nlohmann::json::array()}});
  for (const auto& item : score.items) {
    const check::TermResult* t = nullptr;
    for (const auto& term : r.terms)
      if (term.id == item.id) t = &term;
    if (!t) continue;
    std::string message = term_summary(*t);
    if (t->diagnosis) message = term_mistake(*t) + ": " + t->diagnosis->explanation;
    nlohmann::json images = nlohmann::json::array();
    if (options.images && b.test_images && !item.passed) {
      const std::string plot = worst_plot(r, item.id);
      if (!plot.empty())
        images.push_back(image(term_title(item.id) + ": yours against the reference", plot));
    }
    tests.push_back(
        {{"name", term_title(item.id)},
         {"description", t->what},
         {"points", item.points},
         {"max_points", item.max_points},
         {"message", cut(message, b.output_chars)},
         {"output", cut((item.passed ? "" : "points: " + score_note(item) + "\n") + term_plain(*t),
                        b.output_chars)},
         {"images", images}});
  }
  nlohmann::json images = nlohmann::json::array();
  if (options.images && b.top_images && !r.renders.empty()) {
    const auto& render = r.renders.front();
    images.push_back(image("Reference", png_data_url(render_view(render, RenderView::Reference))));
    images.push_back(image("Yours", png_data_url(render_view(render, RenderView::Student))));
    images.push_back(image("Difference as displayed (0 to 1; outlined: outside tolerance)",
                           png_data_url(render_view(render, RenderView::Difference))));
    images.push_back(
        image("Error / tolerance (blue: within, yellow to red: 1x to 100x outside, "
              "grey: not judged)",
              png_data_url(render_view(render, RenderView::Error))));
  }
  std::string message = verdict_line(r, score) + ", scored " + scoring_words(score.rules);
  if (!r.mistakes.empty()) {
    message += ". Mistakes:";
    for (const auto& m : r.mistakes) message += " " + m;
  }
  nlohmann::json out = {{"gradable", gradable},
                        {"score", score.fraction()},
                        {"message", cut(message, b.output_chars)},
                        {"output", cut(check_text(r, {}, context), b.output_chars)},
                        {"images", images},
                        {"tests", tests}};
  if (!gradable) {
    nlohmann::json format_errors = nlohmann::json::array();
    for (const auto& d : errors) format_errors.push_back(d.where.str() + ": " + d.message);
    if (r.verdict == check::Verdict::Error)
      format_errors.push_back(
          "the grader could not render (not a problem with the "
          "submission): " +
          r.error);
    out["format_errors"] = format_errors;
  }
  return out;
}

}  // namespace

nlohmann::json prairielearn_json(const check::CheckResult& r, const ReportContext& context,
                                 const PrairieLearnOptions& options) {
  // Shed what weighs most first, until the file fits.
  const Budget steps[] = {{true, true, std::string::npos},
                          {false, true, std::string::npos},
                          {false, false, std::string::npos},
                          {false, false, 20000},
                          {false, false, 2000},
                          {false, false, 200}};
  nlohmann::json out;
  for (const auto& b : steps) {
    out = build(r, context, options, b);
    if (out.dump().size() <= options.max_bytes) return out;
  }
  return out;
}

}  // namespace fiatlux::report
