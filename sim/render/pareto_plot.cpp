#include "sim/render/pareto_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <plstream.h>

#include <fmt/format.h>

namespace rg1::render {

namespace {

// PLplot reads '#' as the start of an escape sequence in text; "##" is a literal one.
std::string pl_text(const std::string& s) {
  std::string o;
  for (const char c : s) {
    o += c;
    if (c == '#') o += '#';
  }
  return o;
}

// [lo, hi] widened by 6 % each side (or around a single value) so no point sits on an axis.
void padded_range(double& lo, double& hi) {
  const double pad = hi > lo ? 0.06 * (hi - lo) : (lo != 0 ? 0.06 * std::fabs(lo) : 1.0);
  lo -= pad;
  hi += pad;
}

int hex(const char* c, int at) { return std::stoi(std::string(c + at, 2), nullptr, 16); }

// Colour map 0 entries of the plot.
enum Pen : PLINT { kBackground = 0, kInk = 1, kFront = 2, kDominated = 3, kGrid = 4 };

// The page in points, and the plot area in fractions of it (the right part keys the front).
constexpr PLINT kPageW = 820, kPageH = 500;
constexpr PLFLT kVpX0 = 0.09, kVpX1 = 0.58, kVpY0 = 0.12, kVpY1 = 0.90;
constexpr PLFLT kRadiusPt = 4.5;
constexpr size_t kMaxKeyed = 24;

}  // namespace

void write_pareto_plot(const std::string& path, const std::vector<ParetoPoint>& points, const std::vector<bool>& front,
                       const PlotText& text) {
  if (front.size() != points.size()) throw std::invalid_argument("write_pareto_plot: front and points differ in size");
  // PLplot ends the process when its device cannot open the file: find out first.
  if (FILE* f = std::fopen(path.c_str(), "wb"))
    std::fclose(f);
  else
    throw std::runtime_error("cannot write " + path);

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
  std::vector<size_t> on;
  for (size_t i = 0; i < points.size(); ++i)
    if (front[i]) on.push_back(i);
  std::sort(on.begin(), on.end(), [&](size_t a, size_t b) { return points[a].x < points[b].x; });

  {
    plstream pls;  // a stream of its own, ended (and the file closed) when it goes
    pls.sdev("svg");
    pls.sfnam(path.c_str());
    pls.spage(0, 0, kPageW, kPageH, 0, 0);
    pls.scolbg(255, 255, 255);
    pls.scol0(kInk, 0, 0, 0);
    pls.scol0a(kFront, hex(kFrontColor, 1), hex(kFrontColor, 3), hex(kFrontColor, 5), 1.0);
    pls.scol0a(kDominated, hex(kDominatedColor, 1), hex(kDominatedColor, 3), hex(kDominatedColor, 5), kDominatedAlpha);
    pls.scol0(kGrid, 0xdd, 0xdd, 0xdd);
    pls.init();
    pls.adv(0);
    pls.schr(0, 0.75);
    pls.vpor(kVpX0, kVpX1, kVpY0, kVpY1);
    pls.wind(x0, x1, y0, y1);
    pls.col0(kGrid);
    pls.box("g", 0, 0, "g", 0, 0);
    pls.col0(kInk);
    pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
    pls.lab(pl_text(text.x_label).c_str(), pl_text(text.y_label).c_str(), pl_text(text.title).c_str());

    // A circle of kRadiusPt points in world units on each axis.
    const PLFLT rx = kRadiusPt * (x1 - x0) / (kPageW * (kVpX1 - kVpX0));
    const PLFLT ry = kRadiusPt * (y1 - y0) / (kPageH * (kVpY1 - kVpY0));
    pls.col0(kDominated);
    for (size_t i = 0; i < points.size(); ++i)
      if (!front[i]) pls.arc(points[i].x, points[i].y, rx, ry, 0, 360, 0, true);
    pls.col0(kFront);
    if (on.size() > 1) {
      std::vector<PLFLT> lx, ly;
      for (const size_t i : on) lx.push_back(points[i].x), ly.push_back(points[i].y);
      pls.width(1.5);
      pls.line(static_cast<PLINT>(lx.size()), lx.data(), ly.data());
      pls.width(1);
    }
    for (size_t k = 0; k < on.size(); ++k) {
      const ParetoPoint& p = points[on[k]];
      pls.arc(p.x, p.y, rx, ry, 0, 360, 0, true);
      pls.ptex(p.x + 1.6 * rx, p.y + 1.6 * ry, 1, 0, 0, std::to_string(k + 1).c_str());
    }
    // The key: each front point's number and parameters, fastest first.
    pls.schr(0, 0.65);
    pls.col0(kInk);
    pls.mtex("rv", 1.5, 1.0, 0, fmt::format("Pareto front: {} of {} points", on.size(), points.size()).c_str());
    for (size_t k = 0; k < on.size() && k < kMaxKeyed; ++k) {
      const ParetoPoint& p = points[on[k]];
      pls.col0(kFront);
      pls.mtex("rv", 1.5, 1.0 - 0.04 * static_cast<PLFLT>(k + 1), 0,
               pl_text(fmt::format("{}: #{} {}", k + 1, p.index, p.label)).c_str());
    }
    if (on.size() > kMaxKeyed) {
      pls.col0(kInk);
      pls.mtex("rv", 1.5, 1.0 - 0.04 * static_cast<PLFLT>(kMaxKeyed + 1), 0,
               fmt::format("... {} more (see the CSV)", on.size() - kMaxKeyed).c_str());
    }
    pls.col0(kInk);
    pls.mtex("rv", 1.5, 0.0, 0, fmt::format("faded grey: the {} dominated points", points.size() - on.size()).c_str());
  }
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == 0 || ec) throw std::runtime_error("cannot write " + path + " (PLplot wrote nothing)");
}

}  // namespace rg1::render
