#include "sim/render/pareto.h"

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

}  // namespace rg1::render
