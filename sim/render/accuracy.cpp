#include "sim/render/accuracy.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace rg1::render {

int interior_bound_lsb(bool rgb565) { return rgb565 ? 9 : 1; }

namespace {

bool mask_fits(const std::vector<uint8_t>& m, const Image& chip, const Image& golden) {
  return m.size() == static_cast<size_t>(chip.width) * static_cast<size_t>(chip.height) && chip.width == golden.width &&
         chip.height == golden.height;
}

}  // namespace

Accuracy judge(const Image& chip, const Image& golden, int64_t golden_pixels_drawn, bool rgb565,
               const std::vector<uint8_t>& ambiguous, const std::vector<uint8_t>& edges) {
  Accuracy a;
  a.interior_bound = interior_bound_lsb(rgb565);
  Image judged = chip;
  const bool have_ties = mask_fits(ambiguous, chip, golden), have_edges = mask_fits(edges, chip, golden);
  if (have_ties || have_edges) {
    const size_t n = static_cast<size_t>(chip.width) * static_cast<size_t>(chip.height);
    for (size_t i = 0; i < n; ++i) {
      const bool tie = have_ties && ambiguous[i], edge = have_edges && edges[i];
      if (edge) ++a.edge_marked;
      if (!tie && !edge) continue;
      const uint8_t* g = &golden.rgba[i * 4];
      uint8_t* c = &judged.rgba[i * 4];
      if (c[0] != g[0] || c[1] != g[1] || c[2] != g[2]) ++(tie ? a.masked_pixels : a.edge_pixels);
      std::copy(g, g + 4, c);
    }
  }
  a.cmp = compare(judged, golden, a.interior_bound);
  a.reference_pixels = golden_pixels_drawn;
  // Every pixel left is held to the bound: edges are those the geometry makes uncertain, not
  // those with high colour contrast, so a low-contrast edge is no excuse and a high-contrast
  // one is no exemption.
  const bool values_ok = a.cmp.max_abs_error <= a.interior_bound;
  const double allowed = kDifferingPixelFraction * static_cast<double>(golden_pixels_drawn > 0 ? golden_pixels_drawn : 1);
  const bool count_ok = static_cast<double>(a.cmp.differing_pixels) <= allowed;
  a.within_bound = values_ok && count_ok;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: max %d LSB off the edges (bound %d), %d pixels differ (bound %.0f = %.0f%% of %lld drawn); "
                "%d edge pixels differ (of %d on geometric edges)%s",
                a.within_bound ? "within bound" : "OUT OF BOUND", a.cmp.max_abs_error, a.interior_bound,
                a.cmp.differing_pixels, allowed, kDifferingPixelFraction * 100.0, static_cast<long long>(golden_pixels_drawn),
                a.edge_pixels, a.edge_marked,
                a.masked_pixels ? (", " + std::to_string(a.masked_pixels) + " more at depth ties left out").c_str() : "");
  a.verdict = buf;
  return a;
}

Accuracy judge(const Image& chip, const golden::Result& golden, bool rgb565) {
  return judge(chip, golden.image, golden.counts.pixels_drawn, rgb565, golden.ambiguous, golden.edge);
}

}  // namespace rg1::render
