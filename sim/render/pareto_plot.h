// The Pareto plot of a sweep (rg1 sweep-merge --pareto): every point of error against time, the
// front solid, joined in x order and numbered (the numbers keyed on the right with each point's
// parameters), the dominated points faded. Drawn by PLplot's svg device (Debian's
// libplplot-dev, found through pkg-config), so axes, ticks and text layout are a plotting
// library's, not ours.
#pragma once

#include <string>
#include <vector>

#include "sim/render/pareto.h"

namespace rg1::render {

struct PlotText {
  std::string title, x_label, y_label;
};

// The front's points are drawn as filled circles in kFrontColor, the dominated ones in
// kDominatedColor at kDominatedAlpha (what a reader of the SVG, or a test, tells them by).
inline constexpr const char* kFrontColor = "#1F5FBF";
inline constexpr const char* kDominatedColor = "#888888";
inline constexpr double kDominatedAlpha = 0.3;

// Writes the SVG to `path`; throws std::runtime_error naming it when it cannot be written.
// `front` is pareto_front(points).
void write_pareto_plot(const std::string& path, const std::vector<ParetoPoint>& points, const std::vector<bool>& front,
                       const PlotText& text);

}  // namespace rg1::render
