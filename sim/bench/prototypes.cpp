#include "sim/bench/prototypes.h"

#include <algorithm>
#include <cstring>

#include "rtl_model/core/zunit.h"

namespace rg1::bench::proto {

namespace {

using core::DepthFunc;
using regs::Counter;

constexpr int64_t kHalf = int64_t{1} << 23;  // the planes' rounding: (v + 2^23) >> 24

// Whether every value start + i*d, 0 <= i < n, rounds into [0, max] without clamping.
bool in_range(int64_t start, int64_t d, uint32_t n, int64_t max) {
  const int64_t lo = start + kHalf, hi = start + static_cast<int64_t>(n - 1) * d + kHalf;
  const int64_t limit = (max + 1) << 24;
  return std::min(lo, hi) >= 0 && std::max(lo, hi) < limit;
}

int64_t clamp_round(int64_t v, int64_t max) {
  const int64_t r = v >> 24;
  return r < 0 ? 0 : (r > max ? max : r);
}

// One span, Z16 and RGBA8888. The plane values carry the rounding half already, so a pixel's
// value is a shift (Clamp = false) or a shift and a clamp (Clamp = true), as in the core.
template <DepthFunc F, bool Clamp>
void z16_rgba(const core::Span& s, const core::Triangle& t, uint8_t* zrow, uint8_t* crow, uint32_t n,
              uint32_t& zfail, uint32_t& written) {
  int64_t r = s.start[core::kPlaneR] + kHalf, g = s.start[core::kPlaneG] + kHalf;
  int64_t b = s.start[core::kPlaneB] + kHalf, z = s.start[core::kPlaneZ] + kHalf;
  const int64_t dr = t.plane[core::kPlaneR].dx, dg = t.plane[core::kPlaneG].dx;
  const int64_t db = t.plane[core::kPlaneB].dx, dz = t.plane[core::kPlaneZ].dx;
  uint32_t fails = 0;
  for (uint32_t i = 0; i < n; ++i, r += dr, g += dg, b += db, z += dz) {
    const uint32_t zin = static_cast<uint32_t>(Clamp ? clamp_round(z, 0xFFFF) : z >> 24);
    uint16_t zold;
    std::memcpy(&zold, zrow + 2 * i, 2);
    if (!core::depth_pass(F, zin, zold)) {
      ++fails;
      continue;
    }
    const uint16_t z16 = static_cast<uint16_t>(zin);
    std::memcpy(zrow + 2 * i, &z16, 2);
    const uint32_t cr = static_cast<uint32_t>(Clamp ? clamp_round(r, 255) : r >> 24);
    const uint32_t cg = static_cast<uint32_t>(Clamp ? clamp_round(g, 255) : g >> 24);
    const uint32_t cb = static_cast<uint32_t>(Clamp ? clamp_round(b, 255) : b >> 24);
    const uint32_t p = cr | (cg << 8) | (cb << 16) | 0xFF000000u;
    std::memcpy(crow + 4 * i, &p, 4);
  }
  zfail += fails;
  written += n - fails;
}

template <DepthFunc F>
void z16_rgba_any(const core::Span& s, const core::Triangle& t, uint8_t* zrow, uint8_t* crow, uint32_t n,
                  uint32_t& zfail, uint32_t& written) {
  const bool exact = in_range(s.start[core::kPlaneR], t.plane[core::kPlaneR].dx, n, 255) &&
                     in_range(s.start[core::kPlaneG], t.plane[core::kPlaneG].dx, n, 255) &&
                     in_range(s.start[core::kPlaneB], t.plane[core::kPlaneB].dx, n, 255) &&
                     in_range(s.start[core::kPlaneZ], t.plane[core::kPlaneZ].dx, n, 0xFFFF);
  if (exact) {
    z16_rgba<F, false>(s, t, zrow, crow, n, zfail, written);
  } else {
    z16_rgba<F, true>(s, t, zrow, crow, n, zfail, written);
  }
}

}  // namespace

bool shade_span(const core::Span& s, const core::Triangle& t, const core::PixelState& ps, core::VideoMemory& mem,
                core::Counters& cnt) {
  // A flat triangle (plane_first > 0) has no colour planes to step: the core's flat loop.
  if (ps.z24 || ps.rgb565 || ps.fog || ps.color_bias_lsb != 0 || !ps.depth_test || !ps.depth_write || t.plane_first != 0)
    return core::shade_span(s, t, ps, mem, cnt);
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * 2;
  const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch + static_cast<uint32_t>(s.x0) * 4;
  if (!mem.contains(zaddr, n * 2) || !mem.contains(caddr, n * 4)) return false;
  uint8_t* zrow = mem.raw(zaddr);
  uint8_t* crow = mem.raw(caddr);
  uint32_t zfail = 0, written = 0;
  if (n > 0) {
    switch (ps.depth_func) {
      case DepthFunc::Never: z16_rgba_any<DepthFunc::Never>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::Less: z16_rgba_any<DepthFunc::Less>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::Equal: z16_rgba_any<DepthFunc::Equal>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::LessEqual: z16_rgba_any<DepthFunc::LessEqual>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::Greater: z16_rgba_any<DepthFunc::Greater>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::NotEqual: z16_rgba_any<DepthFunc::NotEqual>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::GreaterEqual: z16_rgba_any<DepthFunc::GreaterEqual>(s, t, zrow, crow, n, zfail, written); break;
      case DepthFunc::Always: z16_rgba_any<DepthFunc::Always>(s, t, zrow, crow, n, zfail, written); break;
    }
  }
  cnt.add(Counter::SAMPLES_RASTERIZED, n);
  cnt.add(Counter::Z_FAILED, zfail);
  cnt.add(Counter::Z_WRITES, written);
  cnt.add(Counter::SAMPLES_WRITTEN, written);
  cnt.add(Counter::SPANS);
  return true;
}

}  // namespace rg1::bench::proto
