#include "sim/render/accuracy.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace rg1::render {

int interior_bound_lsb(bool rgb565) { return rgb565 ? 9 : 1; }

Accuracy judge(const Image& chip, const Image& golden, int64_t golden_pixels_drawn, bool rgb565,
               const std::vector<uint8_t>& ambiguous) {
  Accuracy a;
  a.interior_bound = interior_bound_lsb(rgb565);
  Image judged = chip;
  if (ambiguous.size() == static_cast<size_t>(chip.width) * static_cast<size_t>(chip.height) && chip.width == golden.width &&
      chip.height == golden.height) {
    for (size_t i = 0; i < ambiguous.size(); ++i) {
      if (!ambiguous[i]) continue;
      const uint8_t* g = &golden.rgba[i * 4];
      uint8_t* c = &judged.rgba[i * 4];
      if (c[0] != g[0] || c[1] != g[1] || c[2] != g[2]) ++a.masked_pixels;
      std::copy(g, g + 4, c);
    }
  }
  a.cmp = compare(judged, golden, a.interior_bound);
  a.reference_pixels = golden_pixels_drawn;
  const bool interiors_ok = a.cmp.interiors.max_abs_error <= a.interior_bound;
  const double allowed = kDifferingPixelFraction * static_cast<double>(golden_pixels_drawn > 0 ? golden_pixels_drawn : 1);
  const bool count_ok = static_cast<double>(a.cmp.differing_pixels) <= allowed;
  a.within_bound = interiors_ok && count_ok;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: interior max %d LSB (bound %d), %d pixels differ (bound %.0f = %.0f%% of %lld drawn)%s",
                a.within_bound ? "within bound" : "OUT OF BOUND", a.cmp.interiors.max_abs_error, a.interior_bound,
                a.cmp.differing_pixels, allowed, kDifferingPixelFraction * 100.0, static_cast<long long>(golden_pixels_drawn),
                a.masked_pixels ? (", " + std::to_string(a.masked_pixels) + " more at depth ties left out").c_str() : "");
  a.verdict = buf;
  return a;
}

Accuracy judge(const Image& chip, const golden::Result& golden, bool rgb565) {
  return judge(chip, golden.image, golden.counts.pixels_drawn, rgb565, golden.ambiguous);
}

}  // namespace rg1::render
