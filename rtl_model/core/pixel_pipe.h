// The per-sample back end: Z unit, fog blend, colour write, applied to one span.
#pragma once

#include <cstdint>

#include "rtl_model/core/color_unit.h"
#include "rtl_model/core/counters.h"
#include "rtl_model/core/fog.h"
#include "rtl_model/core/memory.h"
#include "rtl_model/core/raster.h"
#include "rtl_model/core/tnl.h"
#include "rtl_model/core/zunit.h"
#include "rtl_model/core/zunit_if.h"

namespace rg1::core {

class Rasterizer;  // rtl_model/core/raster_if.h
class SetupUnit;   // rtl_model/core/setup_if.h
class ResolveUnit; // rtl_model/core/resolve_unit.h

// The unit implementations shade_span() runs, and the setup and interpolator the command
// processor sets up and walks triangles with; nullptr is the C++ core. The rtl fidelity installs verilated twins
// (sim/render/rtl_units.h). Not owned.
struct PixelUnits {
  ZUnit* zunit = nullptr;
  ColorUnit* color = nullptr;
  FogUnit* fog = nullptr;
  Rasterizer* raster = nullptr;
  SetupUnit* setup = nullptr;  // setup's integer half (setup_fixed); the binary32 front stays C++
  ResolveUnit* resolve = nullptr;  // the AA resolve at a SWAP (the command processor's)
};

struct PixelState {
  bool depth_test = true, depth_write = true;
  DepthFunc depth_func = DepthFunc::LessEqual;
  bool z24 = false;
  uint32_t depth_base = 0, depth_pitch = 0;  // bytes; this sample's plane
  uint32_t color_base = 0, color_pitch = 0;  // bytes; this sample's plane or the back buffer
  bool rgb565 = false, dither = false;
  bool fog = false;            // blend with fog_rgb by the fog plane
  uint8_t fog_rgb[3] = {0, 0, 0};
  // Per-pixel fog: the fog amount is computed at every sample from the perspective-correct eye
  // distance, with the fog unit's fixed-point function of these parameters (fog.h).
  bool fog_per_pixel = false;
  FogKind fog_kind = FogKind::Off;
  float fog_start = 0, fog_end = 1, fog_density = 1;
  // Fault injection for validation: added to every colour channel before the write, so a
  // test can show that a 1 LSB error in one core breaks the chip-vs-golden bound.
  int color_bias_lsb = 0;
  PixelUnits units;
};

// Longest span: a row of the largest render target (FB_SIZE allows 2048 pixels).
constexpr uint32_t kMaxSpan = 2048;

// Bytes per depth sample (color_bytes() is in color.h).
inline uint32_t depth_bytes(bool z24) { return z24 ? 4u : 2u; }

// Runs the span through Z, fog and colour write. Returns false (and writes nothing) when a
// buffer row of the span lies outside video memory. With the C++ cores it runs the loop of the
// span's state key (span_kernel.h); otherwise, and as the definition, shade_span_reference().
bool shade_span(const Span& s, const Triangle& t, const PixelState& ps, VideoMemory& mem,
                Counters& cnt);

// The generic path: the Z unit (PixelUnits::zunit or ZUnitCore) over the span into a pass mask,
// then the colour unit (or the C++ colour loop) over the survivors. The fused path is tested
// against it bit for bit.
bool shade_span_reference(const Span& s, const Triangle& t, const PixelState& ps, VideoMemory& mem,
                          Counters& cnt);

}  // namespace rg1::core
