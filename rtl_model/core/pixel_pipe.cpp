#include "rtl_model/core/pixel_pipe.h"

#include <algorithm>
#include <cstring>

#include "rtl_model/core/color.h"

namespace rg1::core {

using regs::Counter;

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

  int64_t r = s.start[kPlaneR], g = s.start[kPlaneG], b = s.start[kPlaneB];
  int64_t f = t.plane_count > kPlaneFog ? s.start[kPlaneFog] : 0;
  int64_t q = t.plane_count > kPlaneQ ? s.start[kPlaneQ] : 0, dq = t.plane_count > kPlaneDQ ? s.start[kPlaneDQ] : 0;
  const int64_t dqx = t.plane_count > kPlaneQ ? t.plane[kPlaneQ].dx : 0, ddqx = t.plane_count > kPlaneDQ ? t.plane[kPlaneDQ].dx : 0;
  const int64_t dr = t.plane[kPlaneR].dx, dg = t.plane[kPlaneG].dx, db = t.plane[kPlaneB].dx;
  const int64_t df = t.plane_count > kPlaneFog ? t.plane[kPlaneFog].dx : 0;
  uint32_t written = 0;
  for (uint32_t i = 0; i < n; ++i, r += dr, g += dg, b += db, f += df, q += dqx, dq += ddqx) {
    if (!pass[i]) continue;
    uint32_t c[3] = {color_from_plane(r), color_from_plane(g), color_from_plane(b)};
    if (ps.fog) {
      // Fog amount in 1/256 steps, 0..256; the blend is exact in integers.
      int64_t fa;
      if (ps.fog_per_pixel) {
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
    if (ps.color_bias_lsb != 0) {
      for (uint32_t& ch : c) ch = static_cast<uint32_t>(std::clamp(static_cast<int>(ch) + ps.color_bias_lsb, 0, 255));
    }
    const int x = s.x0 + static_cast<int>(i);
    if (ps.rgb565) {
      const uint16_t p = pack565(c[0], c[1], c[2], ps.dither, x, s.y);
      std::memcpy(crow + i * 2, &p, 2);
    } else {
      const uint32_t p = pack8888(c[0], c[1], c[2]);
      std::memcpy(crow + i * 4, &p, 4);
    }
    ++written;
  }
  cnt.add(Counter::SAMPLES_RASTERIZED, n);
  cnt.add(Counter::Z_FAILED, zr.z_failed);
  cnt.add(Counter::Z_WRITES, zr.z_writes);
  cnt.add(Counter::SAMPLES_WRITTEN, written);
  cnt.add(Counter::SPANS);
  return true;
}

}  // namespace rg1::core
