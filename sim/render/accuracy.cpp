#include "sim/render/accuracy.h"

#include <cstdio>

namespace rg1::render {

int interior_bound_lsb(bool rgb565) { return rgb565 ? 9 : 1; }

Accuracy judge(const Image& chip, const Image& golden, int64_t golden_pixels_drawn, bool rgb565) {
  Accuracy a;
  a.interior_bound = interior_bound_lsb(rgb565);
  a.cmp = compare(chip, golden, a.interior_bound);
  a.reference_pixels = golden_pixels_drawn;
  const bool interiors_ok = a.cmp.interiors.max_abs_error <= a.interior_bound;
  const double allowed = kDifferingPixelFraction * static_cast<double>(golden_pixels_drawn > 0 ? golden_pixels_drawn : 1);
  const bool count_ok = static_cast<double>(a.cmp.differing_pixels) <= allowed;
  a.within_bound = interiors_ok && count_ok;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: interior max %d LSB (bound %d), %d pixels differ (bound %.0f = %.0f%% of %lld drawn)",
                a.within_bound ? "within bound" : "OUT OF BOUND", a.cmp.interiors.max_abs_error, a.interior_bound,
                a.cmp.differing_pixels, allowed, kDifferingPixelFraction * 100.0, static_cast<long long>(golden_pixels_drawn));
  a.verdict = buf;
  return a;
}

}  // namespace rg1::render
