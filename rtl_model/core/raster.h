// Scan conversion: the rows of a set-up triangle as spans of covered sample positions, with the
// attribute values at each span's first sample. Spans, not pixels, are the unit of work the
// timing model charges (docs/timing.md).
#pragma once

#include <algorithm>
#include <cstdint>

#include "rtl_model/core/setup.h"

namespace rg1::core {

struct Span {
  int y = 0, x0 = 0, x1 = 0;              // pixels [x0, x1) of row y
  int64_t start[kPlaneCount] = {};        // attribute values at (x0, y), extra fraction bits
};

// The samples of one triangle at one sample offset (ox, oy) in 1/16 px within each pixel.
class SpanWalker {
 public:
  SpanWalker(const Triangle& t, int ox, int oy);
  // Next non-empty span; false when the triangle is done.
  bool next(Span& s);
  // Every remaining span, in next()'s order and with next()'s values, to f(const Span&); the
  // walker is then done. The walk shade_triangle() takes: the triangle's shape (see walk_rows)
  // picked once, the edges and planes in locals and no call per row.
  template <class F>
  void for_each(F&& f);
  // Plane p's value at (bbox.x0, the next row): before the first next(), the origin every span
  // start is stepped from (a span on row j at pixel x0 starts at origin + j·dy + (x0 − bbox.x0)·dx).
  int64_t row_start(int p) const { return row_[p]; }

 private:
  // One edge's bound on the row's pixels, stepped from row to row exactly: the bound is
  // floor or ceil of n / d where n changes by a constant per row, so quotient and remainder are
  // carried instead of dividing every row (the edge walker of a period rasterizer). The edges
  // are sorted once per triangle into lower bounds (A > 0), upper bounds (A < 0) and horizontal
  // ones (A == 0, which keep or drop whole rows), so a row's work has no branch on the kind.
  struct EdgeStep {
    int64_t d = 1;           // divisor, > 0
    int64_t q = 0, r = 0;    // n = q * d + r, 0 <= r < d
    int64_t dq = 0, dr = 0;  // the per-row change of n, in the same form
  };
  struct FlatEdge {
    int64_t k = 0, dk = 0;  // the edge function at the row, and its per-row change
  };

  // The rows of next() for a triangle of kLower lower and kUpper upper bounds and kFlat
  // horizontal edges. A triangle with area has one of three shapes, 2 + 1 + 0, 1 + 2 + 0 or
  // 1 + 1 + 1 (the edges' A sum to 0, and two horizontal edges leave no area), so each has its
  // loop with no loop over the edge lists, whose lengths change from triangle to triangle.
  template <int kLower, int kUpper, int kFlat, class F>
  void walk_rows(F& f);

  const Triangle& t_;
  int y_;
  int64_t row_[kPlaneCount];  // plane values at (bbox.x0, y_), stepped by dy from row to row
  EdgeStep lower_[3], upper_[3];
  FlatEdge flat_[3];
  int nlower_ = 0, nupper_ = 0, nflat_ = 0;
};

namespace detail {
// n += dn with both as quotient and remainder by d: the remainder's carry goes to the quotient.
// The carry is taken from the sign of d − 1 − r (0 <= r < 2d < 2^62) as arithmetic, not a
// branch: it flips with the edge's slope from row to row and would be mispredicted.
inline void step_edge(int64_t& q, int64_t& r, int64_t dq, int64_t dr, int64_t d) {
  r += dr;
  const int64_t carry = static_cast<int64_t>(static_cast<uint64_t>(d - 1 - r) >> 63);
  r -= d & -carry;
  q += dq + carry;
}
}  // namespace detail

template <class F>
void SpanWalker::for_each(F&& f) {
  if (nlower_ == 2 && nupper_ == 1 && nflat_ == 0) {
    walk_rows<2, 1, 0>(f);
  } else if (nlower_ == 1 && nupper_ == 2 && nflat_ == 0) {
    walk_rows<1, 2, 0>(f);
  } else if (nlower_ == 1 && nupper_ == 1 && nflat_ == 1) {
    walk_rows<1, 1, 1>(f);
  } else {  // no area (a triangle put together by hand): the lists as they are
    Span s;
    while (next(s)) f(static_cast<const Span&>(s));
  }
}

template <int kLower, int kUpper, int kFlat, class F>
void SpanWalker::walk_rows(F& f) {
  // Locals the span callback cannot reach, so they stay in registers or the stack frame.
  EdgeStep lower[kLower], upper[kUpper];
  FlatEdge flat[kFlat > 0 ? kFlat : 1];
  for (int i = 0; i < kLower; ++i) lower[i] = lower_[i];
  for (int i = 0; i < kUpper; ++i) upper[i] = upper_[i];
  for (int i = 0; i < kFlat; ++i) flat[i] = flat_[i];
  const int p0 = t_.plane_first, np = t_.plane_count;
  int64_t row[kPlaneCount], dx[kPlaneCount], dy[kPlaneCount];
  for (int p = p0; p < np; ++p) {
    row[p] = row_[p];
    dx[p] = t_.plane[p].dx;
    dy[p] = t_.plane[p].dy;
  }
  const int64_t x0 = t_.bbox.x0, x1 = t_.bbox.x1;
  const int y1 = t_.bbox.y1;
  Span s;
  // A flat colour (p < p0) is its value everywhere: every span starts with it, set once.
  for (int p = 0; p < p0; ++p) s.start[p] = row_[p];
  for (int y = y_; y < y1; ++y) {
    int64_t lo = x0, hi = x1 - 1;
    for (int i = 0; i < kLower; ++i) {
      lo = std::max(lo, lower[i].q + (lower[i].r != 0 ? 1 : 0));
      detail::step_edge(lower[i].q, lower[i].r, lower[i].dq, lower[i].dr, lower[i].d);
    }
    for (int i = 0; i < kUpper; ++i) {
      hi = std::min(hi, upper[i].q);
      detail::step_edge(upper[i].q, upper[i].r, upper[i].dq, upper[i].dr, upper[i].d);
    }
    bool outside = false;
    for (int i = 0; i < kFlat; ++i) {
      outside |= flat[i].k < 0;
      flat[i].k += flat[i].dk;
    }
    if (!outside && lo <= hi) {
      s.y = y;
      s.x0 = static_cast<int>(lo);
      s.x1 = static_cast<int>(hi + 1);
      const int64_t di = lo - x0;
      for (int p = p0; p < np; ++p) s.start[p] = row[p] + di * dx[p];
      f(static_cast<const Span&>(s));
    }
    for (int p = p0; p < np; ++p) row[p] += dy[p];
  }
  y_ = y1;
}

// Covered pixel range of row `py` at sample offset (ox, oy): [x0, x1), possibly empty. The
// definition SpanWalker steps incrementally (Setup.SpanWalkerStepsLikeSpanExtent).
void span_extent(const Triangle& t, int py, int ox, int oy, int& x0, int& x1);

}  // namespace rg1::core
