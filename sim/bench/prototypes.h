// A proposed faster version of the chip's largest hot spot (docs/benchmarks.md, "Hot spots"),
// kept beside the benchmark as evidence for the owners of rtl_model/ rather than as a second
// implementation: it must leave exactly the bytes and counters of the code it shadows, which
// rg1_bench checks on a whole frame before it times anything.
#pragma once

#include <cstdint>

#include "rtl_model/core/counters.h"
#include "rtl_model/core/memory.h"
#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster.h"

namespace rg1::bench::proto {

// core::shade_span with the state tests (Z format, depth function, fog, colour format, fault
// bias) taken once per span instead of once per pixel, and the range clamps dropped on spans
// whose two end values are in range (a linear sequence has its extremes at its ends). States
// other than Z16 + RGBA8888 with test and write on, no fog and no bias go to the core.
bool shade_span(const core::Span& s, const core::Triangle& t, const core::PixelState& ps, core::VideoMemory& mem,
                core::Counters& cnt);

}  // namespace rg1::bench::proto
