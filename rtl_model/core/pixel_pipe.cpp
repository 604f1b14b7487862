#include "rtl_model/core/pixel_pipe.h"

#include <algorithm>
#include <cstring>

#include "rtl_model/core/color.h"

namespace rg1::core {

using regs::Counter;

namespace {

enum class FogPath { kNone, kVertex, kPixel };

// The colour half of a span, specialised on the state that changes per pixel work (fog, colour
// format, fault bias), so a scene without fog steps no fog planes and tests no fog state:
// the software image of "a disabled unit costs nothing". Returns the samples written.
template <FogPath kFog, bool kRgb565, bool kBias>
uint32_t color_span(const Span& s, const Triangle& t, const PixelState& ps, const uint8_t* pass, uint8_t* crow,
                    uint32_t n) {
  int64_t r = s.start[kPlaneR], g = s.start[kPlaneG], b = s.start[kPlaneB];
  const int64_t dr = t.plane[kPlaneR].dx, dg = t.plane[kPlaneG].dx, db = t.plane[kPlaneB].dx;
  int64_t f = 0, df = 0, q = 0, dq = 0, qx = 0, dqx = 0;
  if constexpr (kFog == FogPath::kVertex) {
    f = s.start[kPlaneFog];
    df = t.plane[kPlaneFog].dx;
  }
  if constexpr (kFog == FogPath::kPixel) {
    q = s.start[kPlaneQ];
    dq = s.start[kPlaneDQ];
    qx = t.plane[kPlaneQ].dx;
    dqx = t.plane[kPlaneDQ].dx;
  }
  uint32_t written = 0;
  for (uint32_t i = 0; i < n; ++i) {
    if (pass[i]) {
      uint32_t c[3] = {color_from_plane(r), color_from_plane(g), color_from_plane(b)};
      if constexpr (kFog != FogPath::kNone) {
        // Fog amount in 1/256 steps, 0..256; the blend is exact in integers.
        int64_t fa;
        if constexpr (kFog == FogPath::kPixel) {
          const float d = q > 0 ? t.fog_dmax * (static_cast<float>(dq) / static_cast<float>(q)) : 0.0f;
          const float amount = fog_amount(ps.fog_kind, ps.fog_start, ps.fog_end, ps.fog_density, d);
          fa = static_cast<int64_t>(__builtin_floorf(amount * 256.0f + 0.5f));
        } else {
          fa = (f + (int64_t{1} << 23)) >> 24;
        }
        fa = fa < 0 ? 0 : (fa > 256 ? 256 : fa);
        const uint32_t a = static_cast<uint32_t>(fa);
        for (int k = 0; k < 3; ++k) c[k] = (c[k] * (256 - a) + ps.fog_rgb[k] * a + 128) >> 8;
      }
      if constexpr (kBias) {
        for (uint32_t& ch : c) ch = static_cast<uint32_t>(std::clamp(static_cast<int>(ch) + ps.color_bias_lsb, 0, 255));
      }
      if constexpr (kRgb565) {
        const uint16_t p = pack565(c[0], c[1], c[2], ps.dither, s.x0 + static_cast<int>(i), s.y);
        std::memcpy(crow + i * 2, &p, 2);
      } else {
        const uint32_t p = pack8888(c[0], c[1], c[2]);
        std::memcpy(crow + i * 4, &p, 4);
      }
      ++written;
    }
    r += dr;
    g += dg;
    b += db;
    if constexpr (kFog == FogPath::kVertex) f += df;
    if constexpr (kFog == FogPath::kPixel) {
      q += qx;
      dq += dqx;
    }
  }
  return written;
}

template <FogPath kFog>
uint32_t color_span_fog(const Span& s, const Triangle& t, const PixelState& ps, const uint8_t* pass, uint8_t* crow,
                        uint32_t n) {
  const bool bias = ps.color_bias_lsb != 0;
  if (ps.rgb565) return bias ? color_span<kFog, true, true>(s, t, ps, pass, crow, n) : color_span<kFog, true, false>(s, t, ps, pass, crow, n);
  return bias ? color_span<kFog, false, true>(s, t, ps, pass, crow, n) : color_span<kFog, false, false>(s, t, ps, pass, crow, n);
}

}  // namespace

bool shade_span(const Span& s, const Triangle& t, const PixelState& ps, VideoMemory& mem,
                Counters& cnt) {
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const uint32_t zb = depth_bytes(ps.z24), cb = color_bytes(ps.rgb565);
  const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * zb;
  const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch + static_cast<uint32_t>(s.x0) * cb;
  const bool need_z = ps.depth_test || ps.depth_write;
  if (n > kMaxSpan || (need_z && !mem.contains(zaddr, n * zb)) || !mem.contains(caddr, n * cb)) return false;

  // The Z unit decides which samples go on; the C++ core or its RTL twin (ps.zunit).
  uint8_t pass[kMaxSpan];
  ZSpanResult zr;
  if (need_z) {
    static ZUnitCore core_zunit;
    ZUnit& zu = ps.zunit ? *ps.zunit : core_zunit;
    const ZSpan zs{zaddr, n, s.start[kPlaneZ], t.plane[kPlaneZ].dx, ps.depth_func, ps.depth_test, ps.depth_write, ps.z24};
    if (!zu.process_span(zs, mem, pass, zr)) return false;
  } else {
    std::memset(pass, 1, n);
  }
  uint8_t* crow = mem.raw(caddr);
  uint32_t written = 0;
  if (!ps.fog) {
    written = color_span_fog<FogPath::kNone>(s, t, ps, pass, crow, n);
  } else if (ps.fog_per_pixel) {
    written = color_span_fog<FogPath::kPixel>(s, t, ps, pass, crow, n);
  } else {
    written = color_span_fog<FogPath::kVertex>(s, t, ps, pass, crow, n);
  }
  cnt.add(Counter::SAMPLES_RASTERIZED, n);
  cnt.add(Counter::Z_FAILED, zr.z_failed);
  cnt.add(Counter::Z_WRITES, zr.z_writes);
  cnt.add(Counter::SAMPLES_WRITTEN, written);
  cnt.add(Counter::SPANS);
  return true;
}

}  // namespace rg1::core
