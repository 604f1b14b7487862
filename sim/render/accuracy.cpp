#include "sim/render/accuracy.h"

#include <cstdio>

namespace rg1::render {

Accuracy judge(const Image& chip, const Image& golden, int64_t golden_pixels_drawn) {
  Accuracy a;
  a.cmp = compare(chip, golden, kInteriorBoundLsb);
  a.reference_pixels = golden_pixels_drawn;
  // Pixels over the interior bound: those in flat regions must not exist at all; those on
  // edges are where a vertex snapped differently and are bounded by count.
  a.edge_pixels_over = a.cmp.pixels_over_threshold;
  const bool interiors_ok = a.cmp.interiors.max_abs_error <= kInteriorBoundLsb;
  const double allowed = kEdgePixelFraction * static_cast<double>(golden_pixels_drawn > 0 ? golden_pixels_drawn : 1);
  const bool edges_ok = static_cast<double>(a.edge_pixels_over) <= allowed;
  a.within_bound = interiors_ok && edges_ok;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: interior max %d LSB (bound %d), %d pixels over %d LSB (bound %.0f = %.1f%% of %lld drawn)",
                a.within_bound ? "within bound" : "OUT OF BOUND", a.cmp.interiors.max_abs_error, kInteriorBoundLsb,
                a.edge_pixels_over, kInteriorBoundLsb, allowed, kEdgePixelFraction * 100.0,
                static_cast<long long>(golden_pixels_drawn));
  a.verdict = buf;
  return a;
}

}  // namespace rg1::render
