#include "report/residual_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "report/xml.h"
#include "common/strings.h"

namespace fiatlux::report {
namespace {

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

std::string f1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string g3(double v) { return short_num(v, 3); }

struct Point {
  double x, r;
  bool pass;
};

// The drawable points, thinned to at most `max_points` passing ones (every failing one kept).
std::vector<Point> points(const check::PlotSeries& s, bool log_x, size_t max_points) {
  std::vector<Point> all;
  size_t passing = 0;
  for (const auto& p : s.samples) {
    const double r = luminance(p.got) - luminance(p.expected);
    if (!p.decidable || !std::isfinite(r) || !std::isfinite(p.x) || (log_x && p.x <= 0)) continue;
    all.push_back({p.x, r, p.pass});
    passing += p.pass;
  }
  const size_t stride = passing > max_points && max_points > 0 ? passing / max_points + 1 : 1;
  std::vector<Point> out;
  size_t k = 0;
  for (const auto& p : all)
    if (!p.pass || k++ % stride == 0) out.push_back(p);
  return out;
}

}  // namespace

std::string residual_svg(const check::PlotSeries& s, const PlotOptions& o) {
  const bool log_x = s.x_quantity == "distance";
  const auto pts = points(s, log_x, o.max_points);
  if (pts.empty()) return "";
  double x0 = pts.front().x, x1 = x0, rmax = 0;
  for (const auto& p : pts) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    rmax = std::max(rmax, std::abs(p.r));
  }
  if (rmax <= 0) rmax = 1e-6;
  if (x1 <= x0) x1 = x0 + (log_x ? x0 : 1.0);
  const double left = 52, right = o.width - 10.0, top = 10, bottom = o.height - 36.0;
  auto X = [&](double x) {
    const double t = log_x ? (std::log10(x) - std::log10(x0)) / (std::log10(x1) - std::log10(x0))
                           : (x - x0) / (x1 - x0);
    return left + t * (right - left);
  };
  auto Y = [&](double r) { return (top + bottom) / 2 - r / rmax * (bottom - top) / 2 * 0.95; };
  std::string svg = "<svg class=\"plot residual\"";
  if (o.standalone) svg += " xmlns=\"http://www.w3.org/2000/svg\"";
  svg += " viewBox=\"0 0 " + std::to_string(o.width) + " " + std::to_string(o.height) +
         "\" role=\"img\" aria-label=\"" + xml_escape("residual of " + s.probe) + "\">";
  if (o.standalone) svg += "<style>" + std::string(plot_css()) + "</style>";
  svg += "<rect class=\"frame\" x=\"" + f1(left) + "\" y=\"" + f1(top) + "\" width=\"" +
         f1(right - left) + "\" height=\"" + f1(bottom - top) + "\"/>";
  svg += "<line class=\"diagonal\" x1=\"" + f1(left) + "\" x2=\"" + f1(right) + "\" y1=\"" +
         f1(Y(0)) + "\" y2=\"" + f1(Y(0)) + "\"/>";
  for (double r : {-rmax, rmax})
    svg += "<text class=\"tick\" x=\"" + f1(left - 4) + "\" y=\"" + f1(Y(r) + 4) +
           "\" text-anchor=\"end\">" + g3(r) + "</text>";
  for (double x : {x0, x1})
    svg += "<text class=\"tick\" x=\"" + f1(X(x)) + "\" y=\"" + f1(bottom + 14) +
           "\" text-anchor=\"middle\">" + g3(x) + "</text>";
  svg += "<text class=\"label\" x=\"" + f1((left + right) / 2) + "\" y=\"" + f1(o.height - 4.0) +
         "\" text-anchor=\"middle\">" + xml_escape(plot_x_label(s.x_quantity)) + "</text>";
  svg += "<text class=\"label\" x=\"12\" y=\"" + f1((top + bottom) / 2) +
         "\" text-anchor=\"middle\" transform=\"rotate(-90 12 " + f1((top + bottom) / 2) +
         ")\">yours − reference</text>";
  std::string pass, fail;
  for (const auto& p : pts)
    (p.pass ? pass : fail) +=
        "<circle cx=\"" + f1(X(p.x)) + "\" cy=\"" + f1(Y(p.r)) + "\" r=\"1.6\"/>";
  svg += "<g class=\"dots got\">" + pass + "</g><g class=\"dots failed\">" + fail + "</g>";
  return svg + "</svg>";
}

}  // namespace fiatlux::report
