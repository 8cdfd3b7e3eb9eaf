#include "report/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "report/xml.h"

namespace fiatlux::report {
namespace {

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

bool finite(const glm::dvec3& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

struct Axis {
  double lo = 0.0, hi = 1.0;
  bool log = false;
  double px0 = 0.0, px1 = 1.0;  // screen coordinates of lo and hi
  double map(double v) const {
    const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
    const double t = ((log ? std::log10(v) : v) - a) / (b - a);
    return px0 + t * (px1 - px0);
  }
  std::vector<double> ticks() const {
    std::vector<double> out;
    if (log) {
      // At most 64 ticks: a range finer than a double's step never ends (found by fuzz_report).
      for (double d = std::floor(std::log10(lo)); d <= std::log10(hi) + 1e-9 && out.size() < 64;
           d += 1.0)
        if (std::pow(10.0, d) >= lo * 0.999) out.push_back(std::pow(10.0, d));
      return out;
    }
    const double raw = (hi - lo) / 5.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 1.5   ? mag
                        : raw / mag < 3.5 ? 2 * mag
                        : raw / mag < 7.5 ? 5 * mag
                                          : 10 * mag;
    for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-6 && out.size() < 64;
         v += step)
      out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    return out;
  }
};

void fit_range(Axis& a, std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(),
                              [&](double v) { return !std::isfinite(v) || (a.log && v <= 0.0); }),
               values.end());
  if (values.empty()) values = {a.log ? 1e-3 : 0.0, 1.0};
  auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  a.lo = *mn;
  a.hi = *mx;
  if (a.log) {
    a.lo = std::pow(10.0, std::floor(std::log10(a.lo)));
    a.hi = std::pow(10.0, std::ceil(std::log10(a.hi)));
    if (a.hi <= a.lo) a.hi = a.lo * 10.0;
    return;
  }
  const double span = a.hi - a.lo;
  // A constant (the ambient term alone) gets a range around it, not one of rounding noise.
  const double scale = std::max(std::abs(a.hi), 1e-3);
  const double pad = span > 1e-3 * scale ? span * 0.04 : scale * 0.1;
  a.lo -= pad;
  a.hi += pad;
}

// The y value plotted: the colour's luminance; for the falloff, without the model's ambient share
// (constant in distance, it would flatten the curve the log-log axes are there to show).
double y_of(const check::PlotSeries& s, const check::PlotSample& p, const glm::dvec3& c) {
  if (s.x_quantity == "distance") return luminance(c - p.ambient);
  return luminance(c);
}

}  // namespace

const char* plot_css() {
  return "svg.plot{font:10px system-ui,-apple-system,'Segoe UI',sans-serif;background:#fff}"
         "svg.plot .frame{fill:#fbfcfe;stroke:#c9d1dc}"
         "svg.plot .grid{stroke:#e6eaf0;stroke-width:1}"
         "svg.plot .tick{fill:#5b6573}"
         "svg.plot .label{fill:#2d3540;font-size:11px}"
         "svg.plot .diagonal{stroke:#9aa3ad;stroke-dasharray:4 3}"
         "svg.plot .mark{stroke:#7c3aed;stroke-dasharray:5 3}"
         "svg.plot .mark-label{fill:#7c3aed}"
         "svg.plot .dots{fill:none;stroke-linecap:round}"
         "svg.plot .expected{stroke:#9aa3ad;stroke-width:5}"
         "svg.plot .got{stroke:#2563eb;stroke-width:3.2;stroke-opacity:.75}"
         "svg.plot .failed{stroke:#dc2626;stroke-width:4.2}";
}

std::string plot_x_label(const std::string& q) {
  if (q == "n_dot_l") return "n·l";
  if (q == "angle_from_r") return "angle between r and v (degrees)";
  if (q == "distance") return "distance to the light (log)";
  if (q == "spot_angle") return "angle from the spot axis (degrees)";
  return "reference luminance";
}

std::string plot_y_label(const std::string& q) {
  if (q == "distance") return "diffuse + specular (log)";
  if (q == "expected") return "your luminance";
  return "luminance";
}

PlotCounts plot_counts(const check::PlotSeries& s) {
  PlotCounts c;
  for (const auto& p : s.samples) {
    if (!p.decidable) continue;
    if (!p.pass) ++c.failed;
    if (!finite(p.got)) ++c.not_finite;
    else ++c.drawn;
  }
  return c;
}

namespace {

// The plot area and its two axes.
struct Frame {
  double left = 0, right = 0, top = 0, bottom = 0;
  Axis x, y;
};

// What is drawn: every decidable failing sample, and passing ones thinned to max_points.
struct Drawn {
  std::vector<const check::PlotSample*> shown, fail;
};

Drawn drawn_samples(const check::PlotSeries& s, const PlotOptions& o) {
  std::vector<const check::PlotSample*> pass;
  Drawn d;
  for (const auto& p : s.samples) {
    if (!p.decidable || !finite(p.got)) continue;
    (p.pass ? pass : d.fail).push_back(&p);
  }
  const size_t stride =
      pass.size() > o.max_points ? (pass.size() + o.max_points - 1) / o.max_points : 1;
  for (size_t i = 0; i < pass.size(); i += stride) d.shown.push_back(pass[i]);
  return d;
}

// The frame's axes fitted to what is drawn; a scatter gets one square range for both.
Frame fit_frame(const check::PlotSeries& s, const PlotOptions& o, const Drawn& drawn,
                bool scatter) {
  Frame f;
  f.x.log = f.y.log = s.x_quantity == "distance";
  f.left = 52, f.right = o.width - 12.0, f.top = 26, f.bottom = o.height - 40.0;
  f.x.px0 = f.left;
  f.x.px1 = f.right;
  f.y.px0 = f.bottom;
  f.y.px1 = f.top;
  std::vector<double> xs, ys;
  for (const auto* list : {&drawn.shown, &drawn.fail})
    for (const auto* p : *list) {
      xs.push_back(p->x);
      ys.push_back(y_of(s, *p, p->got));
      ys.push_back(y_of(s, *p, p->expected));
    }
  fit_range(f.x, xs);
  if (scatter) ys.insert(ys.end(), xs.begin(), xs.end());  // one square range for both axes
  fit_range(f.y, ys);
  if (scatter) f.x = Axis{f.y.lo, f.y.hi, f.y.log, f.left, f.right};
  return f;
}

// One zero-length path segment per sample (a round dot), at its got or expected value.
std::string dots(const check::PlotSeries& s, const Frame& f,
                 const std::vector<const check::PlotSample*>& list, bool expected) {
  const double ylo_px = f.bottom, yclip = f.y.log ? f.y.lo : -INFINITY;
  std::string d;
  for (const auto* p : list) {
    const double yv = y_of(s, *p, expected ? p->expected : p->got);
    const double py = yv > yclip ? f.y.map(yv) : ylo_px;
    d += "M" + fmt("%.1f", f.x.map(p->x)) + " " + fmt("%.1f", py) + "h0";
  }
  return d;
}

std::string svg_open(const check::PlotSeries& s, const PlotOptions& o) {
  std::string svg =
      std::string("<svg ") +
      (o.standalone ? "xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(o.width) +
                          "\" height=\"" + std::to_string(o.height) + "\" "
                    : "") +
      "class=\"plot\" viewBox=\"0 0 " + std::to_string(o.width) + " " + std::to_string(o.height) +
      "\" role=\"img\" aria-label=\"" + xml_escape(s.probe) + ": " +
      xml_escape(plot_y_label(s.x_quantity)) + " against " +
      xml_escape(plot_x_label(s.x_quantity)) + "\">";
  if (o.standalone) svg += std::string("<style>") + plot_css() + "</style>";
  return svg;
}

// The frame, its grid lines and their tick labels.
std::string grid(const Frame& f) {
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  std::string svg = "<rect class=\"frame\" x=\"" + fmt("%.0f", left) + "\" y=\"" +
                    fmt("%.0f", top) + "\" width=\"" + fmt("%.0f", right - left) + "\" height=\"" +
                    fmt("%.0f", bottom - top) + "\"/>";
  for (double t : f.x.ticks()) {
    const double px = f.x.map(t);
    svg += "<line class=\"grid\" x1=\"" + fmt("%.1f", px) + "\" x2=\"" + fmt("%.1f", px) +
           "\" y1=\"" + fmt("%.0f", top) + "\" y2=\"" + fmt("%.0f", bottom) + "\"/>";
    svg += "<text class=\"tick\" x=\"" + fmt("%.1f", px) + "\" y=\"" + fmt("%.0f", bottom + 13) +
           "\" text-anchor=\"middle\">" + fmt("%g", t) + "</text>";
  }
  for (double t : f.y.ticks()) {
    const double py = f.y.map(t);
    svg += "<line class=\"grid\" x1=\"" + fmt("%.0f", left) + "\" x2=\"" + fmt("%.0f", right) +
           "\" y1=\"" + fmt("%.1f", py) + "\" y2=\"" + fmt("%.1f", py) + "\"/>";
    svg += "<text class=\"tick\" x=\"" + fmt("%.0f", left - 4) + "\" y=\"" + fmt("%.1f", py + 3) +
           "\" text-anchor=\"end\">" + fmt("%g", t) + "</text>";
  }
  return svg;
}

// A scatter's diagonal (got = expected) and the series' mark (the cutoff), when it is in range.
std::string marks(const check::PlotSeries& s, const Frame& f, bool scatter) {
  const Axis &x = f.x, &y = f.y;
  std::string svg;
  if (scatter)
    svg += "<line class=\"diagonal\" x1=\"" + fmt("%.1f", x.map(x.lo)) + "\" y1=\"" +
           fmt("%.1f", y.map(x.lo)) + "\" x2=\"" + fmt("%.1f", x.map(x.hi)) + "\" y2=\"" +
           fmt("%.1f", y.map(x.hi)) + "\"/>";
  if (std::isfinite(s.x_mark) && s.x_mark > x.lo && s.x_mark < x.hi) {
    const double px = x.map(s.x_mark);
    svg += "<line class=\"mark\" x1=\"" + fmt("%.1f", px) + "\" x2=\"" + fmt("%.1f", px) +
           "\" y1=\"" + fmt("%.0f", f.top) + "\" y2=\"" + fmt("%.0f", f.bottom) + "\"/>";
    svg += "<text class=\"tick mark-label\" x=\"" + fmt("%.1f", px + 3) + "\" y=\"" +
           fmt("%.0f", f.top + 11) + "\">cutoff</text>";
  }
  return svg;
}

// The axes' labels and the legend along the top.
std::string labels(const check::PlotSeries& s, const PlotOptions& o, const Frame& f, bool scatter) {
  std::string svg = "<text class=\"label\" x=\"" + fmt("%.0f", (f.left + f.right) / 2) + "\" y=\"" +
                    std::to_string(o.height - 8) + "\" text-anchor=\"middle\">" +
                    xml_escape(plot_x_label(s.x_quantity)) + "</text>";
  svg += "<text class=\"label\" transform=\"translate(12 " + fmt("%.0f", (f.top + f.bottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + xml_escape(plot_y_label(s.x_quantity)) +
         "</text>";
  svg += "<g class=\"legend\" transform=\"translate(" + fmt("%.0f", f.left) + " 14)\">";
  double lx = 0;
  for (auto [cls, text] : {std::pair{"expected", "reference"}, std::pair{"got", "yours"},
                           std::pair{"failed", "outside tolerance"}}) {
    if (scatter && std::string(cls) == "expected") continue;
    svg +=
        "<path class=\"dots " + std::string(cls) + "\" d=\"M" + fmt("%.0f", lx + 4) + " -3h0\"/>";
    svg += "<text class=\"tick\" x=\"" + fmt("%.0f", lx + 11) + "\" y=\"0\">" + text + "</text>";
    lx += 18 + 6.2 * static_cast<double>(std::string(text).size());
  }
  return svg + "</g>";
}

}  // namespace

std::string plot_svg(const check::PlotSeries& s, const PlotOptions& o) {
  const bool scatter = s.x_quantity == "expected";
  const Drawn drawn = drawn_samples(s, o);
  const Frame f = fit_frame(s, o, drawn, scatter);
  std::string svg = svg_open(s, o) + grid(f) + marks(s, f, scatter);
  if (!scatter)
    svg += "<path class=\"dots expected\" d=\"" + dots(s, f, drawn.shown, true) +
           dots(s, f, drawn.fail, true) + "\"/>";
  svg += "<path class=\"dots got\" d=\"" + dots(s, f, drawn.shown, false) + "\"/>";
  svg += "<path class=\"dots failed\" d=\"" + dots(s, f, drawn.fail, false) + "\"/>";
  return svg + labels(s, o, f, scatter) + "</svg>";
}

}  // namespace fiatlux::report
