// What the command processor reports, as it executes a draw, to whoever charges time for it
// (the approx fidelity's cost models). The functional fidelity sets no observer and pays one
// branch per triangle and per span.
#pragma once

#include <cstdint>

#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster.h"

namespace rg1::chip {

struct DrawState;

// One input triangle of the index stream, after every unit upstream of the interpolator saw it.
struct TriangleWork {
  uint32_t indices = 0;     // index fetches (3, fewer when a fetch faulted)
  uint32_t shaded = 0;      // vertices transformed and lit (vertex-cache misses)
  bool assembled = false;   // all three vertices arrived, so the clipper saw the triangle
  bool clipped = false;     // a clip plane cut it
  uint32_t pieces = 0;      // triangles entering setup (fan pieces of a clipped one)
  uint32_t rasterized = 0;  // pieces that survived culling and reached the interpolator
  // The interpolator's walks of those pieces (one per sample offset), as chip::WalkClock
  // follows rg1_raster's row walker; counted only for an observer (the approx fidelity).
  uint32_t rows = 0;       // bounding-box rows walked, a clock each
  uint32_t idle_rows = 0;  // of those, rows whose clock the sample stepper waits for
  // Clocks of the walks' set-up that do not show: what runs under the last span of the walk
  // before, and the hand-over to the stepper that a walk without a span never makes.
  uint32_t hidden_setup = 0;
};

// rg1_raster's clocks from taking a walk to its first sample (rtl::kRasterLatency, the same
// figure; test Rtl.RasterLatencyAndThroughputAreAsDocumented): the most a span can hide.
constexpr uint32_t kRasterSetupClocks = 21;

// The per-sample outcome of one span, as the Z unit and colour write saw it.
struct SpanWork {
  uint32_t z_failed = 0, z_writes = 0, written = 0;
};

class WorkObserver {
 public:
  virtual ~WorkObserver() = default;
  virtual void draw_begin(const DrawState& ds) = 0;
  // Spans arrive before the triangle record of the input triangle they belong to.
  virtual void span(const core::Span& s, const core::PixelState& ps, const SpanWork& w) = 0;
  virtual void triangle(const TriangleWork& t) = 0;
  virtual void draw_end() = 0;
};

}  // namespace rg1::chip
