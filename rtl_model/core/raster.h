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

 private:
  const Triangle& t_;
  int ox_, oy_;
  int y_;
  int64_t origin_[kPlaneCount];  // plane values at (bbox.x0, bbox.y0)
};

// Covered pixel range of row `py` at sample offset (ox, oy): [x0, x1), possibly empty.
void span_extent(const Triangle& t, int py, int ox, int oy, int& x0, int& x1);

}  // namespace rg1::core
