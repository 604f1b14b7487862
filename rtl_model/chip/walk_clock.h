// The interpolator's row walker against its sample stepper, followed span by span for the
// approx fidelity's cost model (docs/timing.md, Interpolator). rg1_raster walks every row of a
// piece's bounding box, a clock a row, and runs one span ahead of the stepper, which emits a
// sample a clock and loads the next span in the clock its last sample leaves. So a row's clock
// shows only where the stepper runs dry, and the next walk's set-up runs under the last span of
// the walk before. The clock offsets are rg1_raster's (docs/rtl.md, Interpolator).
#pragma once

#include <algorithm>

#include "rtl_model/chip/work_observer.h"
#include "rtl_model/core/raster.h"

namespace rg1::chip {

// One piece's walks, one per sample offset, in the order the interpolator takes them.
class WalkClock {
 public:
  explicit WalkClock(const core::Rect& box) : box_(box) {}

  void begin() {
    next_row_ = box_.y0;
    last_ = 0;
    lead_ = -1;
  }
  void span(const core::Span& s) {
    const int gap = s.y - next_row_;
    if (lead_ < 0) {
      lead_ = gap;  // empty rows before the first span: the first sample waits for each
      idle_ += gap;
    } else {
      // The walker takes the empty rows and the covered one from the clock the stepper loads the
      // span before: a bubble where that span is shorter.
      idle_ += std::max(0, gap + 1 - last_);
    }
    next_row_ = s.y + 1;
    last_ = s.x1 - s.x0;
  }
  void end(TriangleWork& tw) {
    const int rows = box_.y1 - box_.y0;
    const int setup = static_cast<int>(kRasterSetupClocks);
    if (lead_ < 0) {
      // No span: the walk ends with its last row, without the hand-over to the stepper, and all
      // of it may run under the last span of the walk before.
      idle_ += rows;
      const int took = setup - kSpanHandOver + rows;
      tw.hidden_setup += static_cast<uint32_t>(kSpanHandOver + std::min(carry_, took));
      carry_ = std::max(0, carry_ - took);
    } else {
      // Rows after the last span keep the walker busy past the clock it hands that span over.
      const int tail = std::max(0, box_.y1 - next_row_ - 1);
      idle_ += std::max(0, tail - last_);
      // This walk's set-up and its rows before the first span run while the stepper still emits
      // the walk before's last span.
      tw.hidden_setup += static_cast<uint32_t>(std::min(carry_, setup + lead_));
      carry_ = std::max(0, last_ - tail);
    }
    tw.idle_rows += static_cast<uint32_t>(idle_);
    idle_ = 0;
    tw.rows += static_cast<uint32_t>(rows);
  }

 private:
  // Of the set-up's clocks, the first span's way from the walker to the stepper's first sample.
  static constexpr int kSpanHandOver = 2;

  const core::Rect& box_;
  int next_row_ = 0, last_ = 0, lead_ = -1, idle_ = 0;
  int carry_ = 0;  // samples of the last walk's last span still to come when this walk is taken
};

}  // namespace rg1::chip
