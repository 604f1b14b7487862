// The Pareto front of a sweep: the points no other point beats on both axes at once (lower is
// better on both, e.g. image error against the ideal and simulated frame time), as a table and
// as an SVG scatter plot with the dominated points faded.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rg1::render {

struct ParetoPoint {
  size_t index = 0;   // the sweep point
  double x = 0, y = 0;
  std::string label;  // its parameters, for the plot
};

// front[i] is true when no point is at most as large on both axes and smaller on one.
std::vector<bool> pareto_front(const std::vector<ParetoPoint>& points);

// A self-contained SVG (no scripts, no external fonts): axes with ticks, every point, the front
// drawn solid and joined in x order with its labels, the dominated points faded.
std::string pareto_svg(const std::vector<ParetoPoint>& points, const std::vector<bool>& front, const std::string& title,
                       const std::string& x_label, const std::string& y_label);

}  // namespace rg1::render
