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
#include "rtl_model/core/fog.h"
#include "rtl_model/core/memory.h"
#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster.h"

namespace rg1::core {

enum class SpanZ : uint8_t { kNone, kZ16, kZ24 };
// Per vertex, or per pixel with the fog unit's fixed-point function (fog.h) of the span's
// triangle; per-pixel fog of kind Off blends with f9 = 0, which leaves the colour: kNone.
enum class SpanFog : uint8_t { kNone, kVertex, kLinear, kStep, kExp, kExp2 };

// What selects the loop. Depth test off is the same loop as the test with DepthFunc::Always, and
// test and write both off is kNone; clamp is false when every sample's rounded values lie in
// range, which holds when the span's two ends do (the values are affine along the span).
struct SpanKey {
  SpanZ z = SpanZ::kNone;
  SpanFog fog = SpanFog::kNone;
  bool rgb565 = false;
  bool flat = false;  // one colour for the triangle, no colour plane (Triangle::plane_first)
  bool clamp = true;
};

// How the unclamped RGBA8888 loops step (span_simd.h): kScalar is the reference loop, k4 the
// baseline's vectors (SSE2), k8 AVX2. The default is the widest the CPU runs; the setting is
// process-wide and meant for tests and benchmarks, which compare the widths. Asking for k8 on a
// CPU without AVX2 gives k4.
enum class SpanLanes : uint8_t { kScalar, k4, k8 };
bool span_lanes_supported(SpanLanes lanes);
SpanLanes span_lanes();
void set_span_lanes(SpanLanes lanes);

// True when the fused path can run this span: the C++ Z, fog and colour cores (no RTL unit
// installed), no fault bias, a non-empty span, and colour and depth rows that do not overlap
// (the reference finishes the Z row before it writes colour).
bool fused_span_applies(const Span& s, const PixelState& ps, uint32_t zaddr, uint32_t caddr);

// The key of a span that fused_span_applies() accepted. `fog` is the fog unit's constants for
// the span's triangle (fog_coeffs(), per pixel only; FogFunc::Off otherwise).
SpanKey span_key(const Span& s, const Triangle& t, const PixelState& ps, const FogCoeffs& fog);

// shade_span() for the spans of one triangle at one sample offset: what depends only on the
// state and the triangle (whether the fused path applies, the fog unit's constants, the loop
// family of the key) is decided once, and a span adds only its addresses, the memory and
// overlap checks and the clamp test. shade() is shade_span() exactly; shade_span() itself
// (pixel_pipe.h) is one SpanShader for one span. t and ps must outlive the shader.
// Told of each span shade_triangle() shades, for a caller that watches span by span (the timed
// fidelities' work observer): the span and how many of its samples passed the Z test, from which
// the span's counter increments follow as run() adds them.
class SpanSink {
 public:
  virtual void span(const Span& s, uint32_t passed) = 0;

 protected:
  ~SpanSink() = default;
};

class SpanShader {
 public:
  // `mem` is the memory later shade() calls write (its size decides what the checks can skip).
  SpanShader(const Triangle& t, const PixelState& ps, const VideoMemory& mem);
  bool shade(const Span& s, VideoMemory& mem, Counters& cnt) const;

  // Every span SpanWalker(t, ox, oy) yields, each shaded as shade() would shade it, with the same
  // bytes and counters, but with the per-span decisions made once: when the planes' values at the
  // bounding box's corners all round into range, no sample of any span needs the clamp (the values
  // are affine over the box). False, with nothing done, when some span could take another path
  // than the fused loop (reference path, or a row the box check did not clear): the caller then
  // walks span by span. `spans` and `samples` return what was shaded; `sink`, when given, hears
  // of each span right after it is shaded, in the walker's order.
  bool shade_triangle(int ox, int oy, VideoMemory& mem, Counters& cnt, uint32_t& spans, uint32_t& samples,
                      SpanSink* sink = nullptr) const;
  // Whether the spans read or write Z (depth test or depth write on): a span's Z counters move.
  bool needs_z() const { return need_z_; }

 private:
  void check_rows(const VideoMemory& mem);
  void run(const Span& s, VideoMemory& mem, Counters& cnt, uint32_t zaddr, uint32_t caddr, uint32_t n) const;

  const Triangle& t_;
  const PixelState& ps_;
  bool fused_, need_z_, z24_, vertex_fog_ = false;
  bool rows_ok_ = false;  // every span inside t's bounding box passes the per-span tests
  uint32_t zb_, cb_;
  FogCoeffs fc_;
  size_t loop_ = 0;  // index of the key's unclamped loop; the clamped one follows it
};

}  // namespace rg1::core
