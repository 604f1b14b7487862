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

namespace {

// n = q * d + r with 0 <= r < d (d > 0).
void divmod_floor(int64_t n, int64_t d, int64_t& q, int64_t& r) {
  q = floor_div<int64_t>(n, d);
  r = n - q * d;
}

}  // namespace

SpanWalker::SpanWalker(const Triangle& t, int ox, int oy) : t_(t), y_(t.bbox.y0) {
  for (int p = 0; p < t.plane_count; ++p) origin_[p] = plane_at(t, p, t.bbox.x0, t.bbox.y0, ox, oy);
  const int64_t sy = static_cast<int64_t>(t.bbox.y0) * 16 + oy;
  for (int k = 0; k < 3; ++k) {
    // As in span_extent: inside where A*(16*px + ox) + B*sy + C - bias >= 0.
    const int64_t kk = t.A[k] * ox + t.B[k] * sy + t.C[k] - t.bias[k];
    const int64_t step = 16 * t.B[k];  // the change of kk from one row to the next
    EdgeStep& e = edge_[k];
    if (t.A[k] > 0) {  // px >= ceil(-kk / 16A)
      e.kind = 1;
      e.d = 16 * t.A[k];
      divmod_floor(-kk, e.d, e.q, e.r);
      divmod_floor(-step, e.d, e.dq, e.dr);
    } else if (t.A[k] < 0) {  // px <= floor(kk / -16A)
      e.kind = -1;
      e.d = -16 * t.A[k];
      divmod_floor(kk, e.d, e.q, e.r);
      divmod_floor(step, e.d, e.dq, e.dr);
    } else {
      e.kind = 0;
      e.k = kk;
      e.dk = step;
    }
  }
}

bool SpanWalker::next(Span& s) {
  while (y_ < t_.bbox.y1) {
    const int y = y_++;
    int64_t lo = t_.bbox.x0, hi = t_.bbox.x1 - 1;
    for (EdgeStep& e : edge_) {
      if (e.kind > 0) {
        lo = std::max(lo, e.q + (e.r != 0 ? 1 : 0));
      } else if (e.kind < 0) {
        hi = std::min(hi, e.q);
      } else if (e.k < 0) {
        hi = lo - 1;
      }
      // Step to the next row.
      e.q += e.dq;
      e.r += e.dr;
      if (e.r >= e.d) {
        e.r -= e.d;
        ++e.q;
      }
      e.k += e.dk;
    }
    if (lo > hi) continue;
    s.y = y;
    s.x0 = static_cast<int>(lo);
    s.x1 = static_cast<int>(hi + 1);
    const int64_t di = lo - t_.bbox.x0, dj = y - t_.bbox.y0;
    for (int p = 0; p < t_.plane_count; ++p) {
      s.start[p] = origin_[p] + di * t_.plane[p].dx + dj * t_.plane[p].dy;
    }
    return true;
  }
  return false;
}

}  // namespace rg1::core
