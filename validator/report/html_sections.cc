// The HTML report's sections with pictures and sources: renders, plots, lint findings.
#include <cmath>
#include <cstdio>

#include "common/strings.h"
#include "report/html_report.h"
#include "report/plots.h"
#include "report/renders.h"
#include "report/residual_plot.h"
#include "report/term_text.h"
#include "report/xml.h"

namespace fiatlux::report {
namespace {

std::string esc(const std::string& s) { return xml_escape(s); }

std::string img(const Rgb8Image& image, const std::string& alt) {
  return "<img src=\"" + png_data_url(image) + "\" width=\"" + std::to_string(image.width * 2) +
         "\" height=\"" + std::to_string(image.height * 2) + "\" alt=\"" + esc(alt) + "\">";
}

const SourceFile* source_of(const ReportContext& c, const std::string& path) {
  for (const auto* f : {c.vertex, c.fragment})
    if (f && f->path == path) return f;
  return nullptr;
}

// The diagnostic's line with a caret under its column.
std::string source_excerpt(const Diagnostic& d, const ReportContext& c) {
  const auto* file = source_of(c, d.where.file);
  if (!file || d.where.line < 1) return "";
  const auto lines = split_lines(file->text);
  if (static_cast<size_t>(d.where.line) > lines.size()) return "";
  std::string line = lines[static_cast<size_t>(d.where.line) - 1];
  for (auto& ch : line)
    if (ch == '\t') ch = ' ';  // the caret lines up with what the page shows
  const std::string num = std::to_string(d.where.line);
  std::string out = "<pre class=\"src\"><span class=\"ln\">" + num + " | </span>" + esc(line);
  if (d.where.column >= 1 && static_cast<size_t>(d.where.column) <= line.size() + 1) {
    out += "\n<span class=\"ln\">" + std::string(num.size(), ' ') + " | </span>" +
           std::string(static_cast<size_t>(d.where.column) - 1, ' ') +
           "<span class=\"caret\">^</span>";
  }
  return out + "</pre>";
}

std::string x_summary(const check::PlotSeries& s) {
  const auto c = plot_counts(s);
  std::string out = std::to_string(c.drawn + c.not_finite) + " samples";
  out += c.failed ? ", <b>" + std::to_string(c.failed) + " outside tolerance</b>"
                  : ", all within tolerance";
  if (c.not_finite) out += ", " + std::to_string(c.not_finite) + " NaN or Inf (not drawn)";
  return out;
}

std::string not_run_reason(const check::CheckResult& r) {
  if (r.lint.stopping() > 0) return "fix the errors in the lint section below first.";
  if (r.driver.errors() > 0) return "the GL driver rejects the shaders (see the lint section).";
  return "the shaders were not run.";
}

// The residual of a failing term's probe with the most failed samples, against its input.
std::string residual_figure(const std::vector<const check::PlotSeries*>& mine) {
  const check::PlotSeries* worst = nullptr;
  int most = 0;
  for (const auto* series : mine)
    if (const int f = plot_counts(*series).failed; f > most) {
      most = f;
      worst = series;
    }
  if (!worst) return "";
  const std::string svg = residual_svg(*worst);
  if (svg.empty()) return "";
  return "<figure class=\"plot residual\" data-probe=\"" + esc(worst->probe) + "\">" + svg +
         "<figcaption><b>Residual</b> of " + esc(worst->probe) +
         ": your luminance minus the "
         "reference's against " +
         esc(plot_x_label(worst->x_quantity)) +
         "; the shape says what the code does differently (red: outside the tolerance)"
         "</figcaption></figure>";
}

}  // namespace

std::string heat_legend_svg() {
  // The bar: 0.01 … 100 on a log scale, the break at 1 (the bound).
  const double w = 300, x0 = 10;
  std::string stops;
  for (int i = 0; i <= 16; ++i) {
    const double t = i / 16.0;
    const double ratio = std::pow(10.0, -2.0 + 4.0 * t);
    char off[16];
    std::snprintf(off, sizeof off, "%.4f", t);
    // Both sides of the break, so the bar jumps where the tolerance is.
    if (i == 8)
      stops += "<stop offset=\"" + std::string(off) + "\" stop-color=\"" +
               css_hex(heat_colour(1.0)) + "\"/>";
    stops += "<stop offset=\"" + std::string(off) + "\" stop-color=\"" +
             css_hex(heat_colour(i == 8 ? 1.0001 : ratio)) + "\"/>";
  }
  std::string svg =
      "<svg class=\"legend-bar\" viewBox=\"0 0 340 66\" role=\"img\" "
      "aria-label=\"error over tolerance, log scale from 0.01 to 100\">"
      "<defs><linearGradient id=\"heat\">" +
      stops + "</linearGradient></defs>";
  char buf[64];
  std::snprintf(buf, sizeof buf, "<rect x=\"%.0f\" y=\"4\" width=\"%.0f\" height=\"12\" rx=\"2\" ",
                x0, w);
  svg += std::string(buf) + "fill=\"url(#heat)\"/>";
  const char* labels[] = {"0.01", "0.1", "1", "10", "100"};
  for (int i = 0; i < 5; ++i) {
    std::snprintf(buf, sizeof buf, "%.1f", x0 + w * i / 4.0);
    svg += "<line x1=\"" + std::string(buf) + "\" x2=\"" + buf +
           "\" y1=\"16\" y2=\"20\" "
           "stroke=\"#5b6573\"/><text x=\"" +
           buf + "\" y=\"30\" text-anchor=\"middle\">" + labels[i] + "</text>";
  }
  svg +=
      "<text x=\"85\" y=\"44\" text-anchor=\"middle\">within tolerance</text>"
      "<text x=\"235\" y=\"44\" text-anchor=\"middle\">outside (x the tolerance)</text>"
      "<rect x=\"10\" y=\"52\" width=\"10\" height=\"10\" rx=\"2\" fill=\"" +
      css_hex(undecidable_colour()) +
      "\"/><text x=\"25\" y=\"61\">not judged: silhouette "
      "edges, the spot cone's edge</text></svg>";
  return svg;
}

std::string difference_legend_svg() {
  // The bar: |Δ| 0 … 1 of the displayed colour, at sqrt(|Δ|) as the picture is.
  const double w = 300, x0 = 10;
  std::string stops;
  for (int i = 0; i <= 16; ++i) {
    const double t = i / 16.0;
    char off[16];
    std::snprintf(off, sizeof off, "%.4f", t);
    stops += "<stop offset=\"" + std::string(off) + "\" stop-color=\"" +
             css_hex(difference_colour(t * t)) + "\"/>";
  }
  std::string svg =
      "<svg class=\"legend-bar\" viewBox=\"0 0 340 66\" role=\"img\" "
      "aria-label=\"difference of the displayed colour, 0 to 1\">"
      "<defs><linearGradient id=\"diff\">" +
      stops + "</linearGradient></defs>";
  char buf[96];
  std::snprintf(buf, sizeof buf, "<rect x=\"%.0f\" y=\"4\" width=\"%.0f\" height=\"12\" rx=\"2\" ",
                x0, w);
  svg += std::string(buf) + "fill=\"url(#diff)\"/>";
  const double ticks[] = {0, 0.01, 0.05, 0.25, 1};
  const char* labels[] = {"0", "0.01", "0.05", "0.25", "1"};
  for (int i = 0; i < 5; ++i) {
    std::snprintf(buf, sizeof buf, "%.1f", x0 + w * std::sqrt(ticks[i]));
    svg += "<line x1=\"" + std::string(buf) + "\" x2=\"" + buf +
           "\" y1=\"16\" y2=\"20\" stroke=\"#5b6573\"/><text x=\"" + buf +
           "\" y=\"30\" text-anchor=\"middle\">" + labels[i] + "</text>";
  }
  svg +=
      "<text x=\"160\" y=\"44\" text-anchor=\"middle\">|difference| of the colour on "
      "screen</text><rect x=\"10\" y=\"52\" width=\"10\" height=\"10\" rx=\"2\" fill=\"" +
      css_hex(outline_colour()) +
      "\"/><text x=\"25\" y=\"61\">outline: pixels outside the tolerance</text></svg>";
  return svg;
}

std::string html_renders_section(const check::CheckResult& r) {
  std::string s = "<section id=\"renders\"><h2>Renders</h2>";
  if (r.renders.empty())
    return s + "<p class=\"lede\">Nothing was rendered: " + not_run_reason(r) + "</p></section>\n";
  const auto& image = r.renders.front();
  const auto stats = render_stats(image);
  s += "<p class=\"lede\">A unit sphere on a plane under every light of the spec, drawn by your "
       "shaders in the same harness as the probes, next to the reference model.</p>";
  s += "<div class=\"renders\">";
  s += "<figure class=\"render\" data-view=\"reference\">" +
       img(render_view(image, RenderView::Reference), "the reference render") +
       "<figcaption><b>Reference</b>: the light model</figcaption></figure>";
  s += "<figure class=\"render\" data-view=\"student\">" +
       img(render_view(image, RenderView::Student), "your shaders' render") +
       "<figcaption><b>Yours</b>: your shaders, same scene and uniforms</figcaption></figure>";
  s += "<figure class=\"render\" data-view=\"difference\">" +
       img(render_view(image, RenderView::Difference), "difference as displayed") +
       difference_legend_svg() +
       "<figcaption><b>Difference</b>: how far your colour is from the reference on screen; "
       "outlined: the " +
       std::to_string(stats.failed) + " pixels outside tolerance</figcaption></figure>";
  s += "<figure class=\"render\" data-view=\"error\">" +
       img(render_view(image, RenderView::Error), "error heatmap") + heat_legend_svg() +
       "<figcaption><b>Error / tolerance</b>: " + std::to_string(stats.failed) + " of " +
       std::to_string(stats.decided) +
       " judged pixels outside tolerance (a difference too small to see can still be many "
       "times the tolerance)</figcaption></figure>";
  return s + "</div></section>\n";
}

std::string html_plots_section(const check::CheckResult& r) {
  std::string s = "<section id=\"plots\"><h2>Measured against the reference</h2>";
  if (r.series.empty())
    return s + "<p class=\"lede\">Nothing was measured: " + not_run_reason(r) + "</p></section>\n";
  s += "<p class=\"lede\">Every probe isolates one term. Grey: the reference; blue: your shader; "
       "red: samples outside the tolerance.</p>";
  for (const auto& term : r.terms) {
    std::vector<const check::PlotSeries*> mine;
    for (const auto& series : r.series)
      if (series.term == term.id) mine.push_back(&series);
    if (mine.empty()) continue;
    const std::string status = check::term_status_name(term.status);
    s += "<article class=\"term-plots " + status + "\" id=\"term-" + esc(term.id) + "\"><h3>" +
         esc(term_title(term.id)) + " <span class=\"status " + status + "\">" + status +
         "</span></h3><p class=\"note\">" + esc(term.what) + "</p>";
    if (term.diagnosis) {
      const std::string m = term_mistake(term);
      s += "<div class=\"diagnosis\"><p><b>" +
           (m == "unexplained" ? std::string("No known mistake fits")
                               : "Mistake <code>" + esc(m) + "</code>") +
           "</b>: " + esc(term.diagnosis->explanation) + "</p>";
      if (!term.diagnosis->hint.empty())
        s += "<p><b>Hint:</b> " + esc(term.diagnosis->hint) + "</p>";
      s += "</div>";
    }
    for (const auto& n : term.notes) s += "<p class=\"note\">" + esc(n) + "</p>";
    s += "<div class=\"plots\">";
    for (const auto* series : mine)
      s += "<figure class=\"plot\" data-probe=\"" + esc(series->probe) + "\">" + plot_svg(*series) +
           "<figcaption><b>" + esc(series->probe) + "</b>: " + esc(series->description) + ". " +
           x_summary(*series) + "</figcaption></figure>";
    if (term.status == check::TermStatus::Fail) s += residual_figure(mine);
    s += "</div></article>\n";
  }
  return s + "</section>\n";
}

std::string html_lint_section(const check::CheckResult& r, const ReportContext& c) {
  std::string s = "<section id=\"lint\"><h2>Lint</h2>";
  size_t count = 0;
  for (const auto* sink : {&r.lint.diagnostics, &r.driver}) {
    for (const auto& d : sink->items()) {
      ++count;
      const char* sev = severity_name(d.severity);
      s += "<div class=\"finding " + std::string(sev) + "\" data-rule=\"" + esc(d.rule) +
           "\"><div class=\"where\">";
      if (d.where.known()) s += "<code>" + esc(d.where.str()) + "</code>";
      s += "<span class=\"sev\">" + std::string(sev) + "</span><span class=\"rule\">[" +
           esc(d.rule) + "]</span></div><p class=\"msg\">" + esc(d.message) + "</p>" +
           source_excerpt(d, c);
      if (!d.hint.empty()) s += "<p class=\"hint\"><b>Hint:</b> " + esc(d.hint) + "</p>";
      s += "</div>\n";
    }
  }
  if (count == 0)
    s += "<p class=\"clean\">No findings: the names, types and stage interface match the spec.</p>";
  return s + "</section>\n";
}

}  // namespace fiatlux::report
