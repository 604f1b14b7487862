#include "rtl_model/core/raster.h"

#include <algorithm>

namespace rg1::core {

void span_extent(const Triangle& t, int py, int ox, int oy, int& x0, int& x1) {
  int64_t lo = t.bbox.x0, hi = t.bbox.x1 - 1;  // inclusive
  const int64_t sy = static_cast<int64_t>(py) * 16 + oy;
  for (int k = 0; k < 3 && lo <= hi; ++k) {
    // Inside: A*(16*px + ox) + B*sy + C - bias >= 0, solved for px exactly.
    const int64_t kk = t.A[k] * ox + t.B[k] * sy + t.C[k] - t.bias[k];
    const int64_t a16 = t.A[k] * 16;
    if (a16 > 0) {
      lo = std::max(lo, ceil_div<int64_t>(-kk, a16));
    } else if (a16 < 0) {
      hi = std::min(hi, floor_div<int64_t>(kk, -a16));
    } else if (kk < 0) {
      hi = lo - 1;
    }
  }
  x0 = static_cast<int>(lo);
  x1 = static_cast<int>(std::max(lo, hi + 1));
}

SpanWalker::SpanWalker(const Triangle& t, int ox, int oy) : t_(t), ox_(ox), oy_(oy), y_(t.bbox.y0) {
  for (int p = 0; p < t.plane_count; ++p) origin_[p] = plane_at(t, p, t.bbox.x0, t.bbox.y0, ox, oy);
}

bool SpanWalker::next(Span& s) {
  while (y_ < t_.bbox.y1) {
    const int y = y_++;
    int x0, x1;
    span_extent(t_, y, ox_, oy_, x0, x1);
    if (x0 >= x1) continue;
    s.y = y;
    s.x0 = x0;
    s.x1 = x1;
    const int64_t di = x0 - t_.bbox.x0, dj = y - t_.bbox.y0;
    for (int p = 0; p < t_.plane_count; ++p) {
      s.start[p] = origin_[p] + di * t_.plane[p].dx + dj * t_.plane[p].dy;
    }
    return true;
  }
  return false;
}

}  // namespace rg1::core
