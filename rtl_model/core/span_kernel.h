// The functional core's fast span path: Z, fog and colour write fused into one loop per sample,
// chosen per span from a normalised state key (the way period rasterizers in emulators pick a
// specialised inner loop): the key holds only what changes the per-sample work, so a disabled
// feature compiles out of the loop instead of being tested at every sample.
//
// shade_span_reference() (pixel_pipe.h) is the definition; this path writes the same bytes and
// counts the same counters (Pixel.FusedSpanMatchesReference* test it on random states and spans).
#pragma once

#include <cstdint>

#include "rtl_model/core/counters.h"
#include "rtl_model/core/memory.h"
#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster.h"

namespace rg1::core {

enum class SpanZ : uint8_t { kNone, kZ16, kZ24 };
// Per-pixel fog is the fixed-point fog unit's (fog.h) and takes the reference path.
enum class SpanFog : uint8_t { kNone, kVertex };

// What selects the loop. Depth test off is the same loop as the test with DepthFunc::Always, and
// test and write both off is kNone; clamp is false when every sample's rounded values lie in
// range, which holds when the span's two ends do (the values are affine along the span).
struct SpanKey {
  SpanZ z = SpanZ::kNone;
  SpanFog fog = SpanFog::kNone;
  bool rgb565 = false;
  bool clamp = true;
};

// True when the fused path can run this span: the C++ Z, fog and colour cores (no RTL unit
// installed), no per-pixel fog, no fault bias, a non-empty span, and colour and depth rows that
// do not overlap (the reference finishes the Z row before it writes colour).
bool fused_span_applies(const Span& s, const PixelState& ps, uint32_t zaddr, uint32_t caddr);

// The key of a span that fused_span_applies() accepted.
SpanKey span_key(const Span& s, const Triangle& t, const PixelState& ps);

// shade_span() itself (pixel_pipe.h) is defined in span_kernel.cpp, beside the loops it picks.

}  // namespace rg1::core
