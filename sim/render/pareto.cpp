#include "sim/render/pareto.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace rg1::render {

std::vector<bool> pareto_front(const std::vector<ParetoPoint>& points) {
  std::vector<bool> front(points.size(), true);
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = 0; j < points.size() && front[i]; ++j) {
      const ParetoPoint &p = points[i], &q = points[j];
      if (q.x <= p.x && q.y <= p.y && (q.x < p.x || q.y < p.y)) front[i] = false;
    }
  return front;
}

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// [lo, hi] widened by 5 % each side (or by 1 around a single value) so no point sits on an axis.
void padded_range(double& lo, double& hi) {
  const double pad = hi > lo ? 0.05 * (hi - lo) : (lo != 0 ? 0.05 * std::fabs(lo) : 1.0);
  lo -= pad;
  hi += pad;
}

}  // namespace

std::string pareto_svg(const std::vector<ParetoPoint>& points, const std::vector<bool>& front, const std::string& title,
                       const std::string& x_label, const std::string& y_label) {
  constexpr double kW = 720, kH = 480, kLeft = 80, kRight = 200, kTop = 40, kBottom = 60;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (!points.empty()) {
    x0 = x1 = points[0].x;
    y0 = y1 = points[0].y;
    for (const ParetoPoint& p : points) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  }
  padded_range(x0, x1);
  padded_range(y0, y1);
  const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  auto sx = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * pw; };
  auto sy = [&](double y) { return kTop + ph - (y - y0) / (y1 - y0) * ph; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" font-size=\"14\">{3}</text>\n",
      kW, kH, kLeft, escape(title));
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", kLeft, kTop, pw, ph);
  for (int t = 0; t <= 4; ++t) {
    const double xv = x0 + (x1 - x0) * t / 4, yv = y0 + (y1 - y0) * t / 4;
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4:.4g}</text>\n",
                       sx(xv), kTop, kTop + ph, kTop + ph + 16, xv);
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:.4g}</text>\n",
                       kLeft, sy(yv), kLeft + pw, kLeft - 6, sy(yv) + 4, yv);
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", kLeft + pw / 2, kH - 16, escape(x_label));
  svg += fmt::format("<text transform=\"translate(18 {:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", kTop + ph / 2,
                     escape(y_label));
  // The front, joined in x order.
  std::vector<size_t> on;
  for (size_t i = 0; i < points.size(); ++i)
    if (front[i]) on.push_back(i);
  std::sort(on.begin(), on.end(), [&](size_t a, size_t b) { return points[a].x < points[b].x; });
  if (on.size() > 1) {
    std::string path;
    for (const size_t i : on) path += fmt::format("{}{:.1f},{:.1f}", path.empty() ? "" : " ", sx(points[i].x), sy(points[i].y));
    svg += "<polyline fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.5\" points=\"" + path + "\"/>\n";
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const ParetoPoint& p = points[i];
    svg += fmt::format("<circle class=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" fill-opacity=\"{}\"><title>{}: {}</title></circle>\n",
                       front[i] ? "front" : "dominated", sx(p.x), sy(p.y), front[i] ? "#1f5fbf" : "#888",
                       front[i] ? "1" : "0.25", p.index, escape(p.label));
  }
  for (const size_t i : on)
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#1f5fbf\">{}</text>\n", sx(points[i].x) + 7, sy(points[i].y) - 5,
                       escape(points[i].label));
  return svg + "</svg>\n";
}

}  // namespace rg1::render
