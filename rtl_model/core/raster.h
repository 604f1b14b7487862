// Scan conversion: the rows of a set-up triangle as spans of covered sample positions, with the
// attribute values at each span's first sample. Spans, not pixels, are the unit of work the
// timing model charges (docs/timing.md).
#pragma once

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

  const Triangle& t_;
  int y_;
  int64_t row_[kPlaneCount];  // plane values at (bbox.x0, y_), stepped by dy from row to row
  EdgeStep lower_[3], upper_[3];
  FlatEdge flat_[3];
  int nlower_ = 0, nupper_ = 0, nflat_ = 0;
};

// Covered pixel range of row `py` at sample offset (ox, oy): [x0, x1), possibly empty. The
// definition SpanWalker steps incrementally (Setup.SpanWalkerStepsLikeSpanExtent).
void span_extent(const Triangle& t, int py, int ox, int oy, int& x0, int& x1);

}  // namespace rg1::core
