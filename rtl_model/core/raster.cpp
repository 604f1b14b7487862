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
  // A flat triangle's colour has no plane: its value is every span's start and is never stepped.
  for (int p = 0; p < t.plane_first; ++p) row_[p] = t.flat_rgb[p];
  plane_origins(t, ox, oy, row_);
  const int64_t sy = static_cast<int64_t>(t.bbox.y0) * 16 + oy;
  for (int k = 0; k < 3; ++k) {
    // As in span_extent: inside where A*(16*px + ox) + B*sy + C - bias >= 0.
    const int64_t kk = t.A[k] * ox + t.B[k] * sy + t.C[k] - t.bias[k];
    const int64_t step = 16 * t.B[k];  // the change of kk from one row to the next
    if (t.A[k] > 0) {  // px >= ceil(-kk / 16A)
      EdgeStep& e = lower_[nlower_++];
      e.d = 16 * t.A[k];
      divmod_floor(-kk, e.d, e.q, e.r);
      divmod_floor(-step, e.d, e.dq, e.dr);
    } else if (t.A[k] < 0) {  // px <= floor(kk / -16A)
      EdgeStep& e = upper_[nupper_++];
      e.d = -16 * t.A[k];
      divmod_floor(kk, e.d, e.q, e.r);
      divmod_floor(step, e.d, e.dq, e.dr);
    } else {
      flat_[nflat_++] = {kk, step};
    }
  }
}

using detail::step_edge;

bool SpanWalker::next(Span& s) {
  const int p0 = t_.plane_first, np = t_.plane_count;
  while (y_ < t_.bbox.y1) {
    const int y = y_++;
    int64_t lo = t_.bbox.x0, hi = t_.bbox.x1 - 1;
    for (int i = 0; i < nlower_; ++i) {
      EdgeStep& e = lower_[i];
      lo = std::max(lo, e.q + (e.r != 0 ? 1 : 0));
      step_edge(e.q, e.r, e.dq, e.dr, e.d);
    }
    for (int i = 0; i < nupper_; ++i) {
      EdgeStep& e = upper_[i];
      hi = std::min(hi, e.q);
      step_edge(e.q, e.r, e.dq, e.dr, e.d);
    }
    bool outside = false;  // a horizontal edge with the row on its outer side: no pixel
    for (int i = 0; i < nflat_; ++i) {
      outside |= flat_[i].k < 0;
      flat_[i].k += flat_[i].dk;
    }
    // The row's plane values: origin + dj·dy summed one row at a time (the same integers).
    if (outside || lo > hi) {
      for (int p = p0; p < np; ++p) row_[p] += t_.plane[p].dy;
      continue;
    }
    s.y = y;
    s.x0 = static_cast<int>(lo);
    s.x1 = static_cast<int>(hi + 1);
    const int64_t di = lo - t_.bbox.x0;
    for (int p = 0; p < p0; ++p) s.start[p] = row_[p];
    for (int p = p0; p < np; ++p) {
      s.start[p] = row_[p] + di * t_.plane[p].dx;
      row_[p] += t_.plane[p].dy;
    }
    return true;
  }
  return false;
}

}  // namespace rg1::core
