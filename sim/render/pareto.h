// The Pareto front of a sweep: the points no other point beats on both axes at once (lower is
// better on both, e.g. image error against the ideal and simulated frame time). The plot of it
// is pareto_plot.h's (drawn by PLplot).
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

}  // namespace rg1::render
