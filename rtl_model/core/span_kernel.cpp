#include "rtl_model/core/span_kernel.h"

#include <array>
#include <cstring>
#include <utility>
#include <type_traits>

#include "rtl_model/core/color.h"
#include "rtl_model/core/color_unit.h"
#include "rtl_model/core/fmath.h"

namespace rg1::core {

using regs::Counter;

namespace {

constexpr int64_t kHalf = int64_t{1} << 23;  // plane values carry 24 fraction bits below the LSB
constexpr int kFracBits = 24;

// A plane value rounded half up to the integer it stands for, before any clamp.
inline int64_t rounded(int64_t v) { return (v + kHalf) >> kFracBits; }

// True when the plane's rounded value stays in [0, max] over the samples v, v + dx, ...,
// v + nm1·dx, and stepping cannot overflow: then no sample needs the clamp. Branch-free: it runs
// once per span for every plane the key reads.
inline bool stays_in(int64_t v, int64_t dx, int64_t nm1, uint64_t max) {
  constexpr int64_t kLimit = int64_t{1} << 48;  // |v|, |dx| < 2^48 keep v + 2048·dx exact
  const bool small = (static_cast<uint64_t>(v + kLimit) < 2 * static_cast<uint64_t>(kLimit)) &
                     (static_cast<uint64_t>(dx + kLimit) < 2 * static_cast<uint64_t>(kLimit));
  const int64_t a = small ? v : 0, step = small ? dx : 0;  // keeps the product below in range
  return small & (static_cast<uint64_t>(rounded(a)) <= max) & (static_cast<uint64_t>(rounded(a + nm1 * step)) <= max);
}

inline int64_t clamp_to(int64_t r, int64_t max) { return r < 0 ? 0 : (r > max ? max : r); }

// The depth functions as bit sets of the outcomes they pass: bit 0 incoming < stored, bit 1
// equal, bit 2 greater. DepthFunc's encoding is exactly that set (Never = 0 ... Always = 7).
inline uint32_t depth_func_bits(const PixelState& ps) {
  if (!ps.depth_test) return 7u;  // no test: every sample passes
  const uint32_t f = static_cast<uint32_t>(ps.depth_func);
  return f <= 7u ? f : 0u;        // outside the enum depth_pass() passes nothing
}
inline uint32_t depth_outcome(uint32_t zin, uint32_t stored) {
  return static_cast<uint32_t>(zin < stored) | static_cast<uint32_t>(zin == stored) << 1 |
         static_cast<uint32_t>(zin > stored) << 2;
}

template <SpanZ kZ, SpanFog kFog, bool kRgb565, bool kClamp>
void fused_loop(const Span& s, const Triangle& t, const PixelState& ps, uint8_t* zrow, uint8_t* crow, uint32_t n,
                uint32_t& passed) {
  constexpr int64_t kZMax = kZ == SpanZ::kZ24 ? 0xFFFFFF : 0xFFFF;
  const uint32_t func = depth_func_bits(ps);
  const bool zwrite = ps.depth_write;
  const bool dither = ps.dither;
  const uint32_t fog_r = ps.fog_rgb[0], fog_g = ps.fog_rgb[1], fog_b = ps.fog_rgb[2];
  // Every plane pre-biased by the rounding half, so a sample's value is one shift.
  int64_t z = s.start[kPlaneZ] + kHalf, r = s.start[kPlaneR] + kHalf, g = s.start[kPlaneG] + kHalf,
          b = s.start[kPlaneB] + kHalf;
  const int64_t dz = t.plane[kPlaneZ].dx, dr = t.plane[kPlaneR].dx, dg = t.plane[kPlaneG].dx, db = t.plane[kPlaneB].dx;
  int64_t f = 0, df = 0;
  if constexpr (kFog == SpanFog::kVertex) {
    f = s.start[kPlaneFog] + kHalf;
    df = t.plane[kPlaneFog].dx;
  }
  uint32_t count = 0;
  // Planes a key leaves out are dead stores here, which the compiler drops.
  for (uint32_t i = 0; i < n; ++i, z += dz, r += dr, g += dg, b += db, f += df) {
    if constexpr (kZ != SpanZ::kNone) {
      using Word = std::conditional_t<kZ == SpanZ::kZ24, uint32_t, uint16_t>;
      const int64_t zr = z >> kFracBits;
      const uint32_t zin = static_cast<uint32_t>(kClamp ? clamp_to(zr, kZMax) : zr);
      Word stored;
      std::memcpy(&stored, zrow + i * sizeof(Word), sizeof(Word));
      if (!(func & depth_outcome(zin, stored))) continue;
      if (zwrite) {
        const Word w = static_cast<Word>(zin);
        std::memcpy(zrow + i * sizeof(Word), &w, sizeof(Word));
      }
    }
    ++count;
    uint32_t cr, cg, cb;
    if constexpr (kClamp) {
      cr = static_cast<uint32_t>(clamp_to(r >> kFracBits, 255));
      cg = static_cast<uint32_t>(clamp_to(g >> kFracBits, 255));
      cb = static_cast<uint32_t>(clamp_to(b >> kFracBits, 255));
    } else {
      cr = static_cast<uint32_t>(r >> kFracBits);
      cg = static_cast<uint32_t>(g >> kFracBits);
      cb = static_cast<uint32_t>(b >> kFracBits);
    }
    if constexpr (kFog == SpanFog::kVertex) {
      const int64_t fr = f >> kFracBits;
      const uint32_t a = static_cast<uint32_t>(kClamp ? clamp_to(fr, kFogFull) : fr);
      cr = fog_blend(cr, fog_r, a);
      cg = fog_blend(cg, fog_g, a);
      cb = fog_blend(cb, fog_b, a);
    }
    if constexpr (kRgb565) {
      const uint16_t p = pack565(cr, cg, cb, dither, s.x0 + static_cast<int>(i), s.y);
      std::memcpy(crow + i * 2, &p, 2);
    } else {
      const uint32_t p = pack8888(cr, cg, cb);
      std::memcpy(crow + i * 4, &p, 4);
    }
  }
  passed = count;
}

using LoopFn = void (*)(const Span&, const Triangle&, const PixelState&, uint8_t*, uint8_t*, uint32_t, uint32_t&);

// The table of loops, indexed by key_index(): z (3) x fog (2) x rgb565 (2) x clamp (2).
constexpr size_t kLoops = 24;
constexpr size_t key_index(SpanZ z, SpanFog fog, bool rgb565, bool clamp) {
  return ((static_cast<size_t>(z) * 2 + static_cast<size_t>(fog)) * 2 + (rgb565 ? 1 : 0)) * 2 + (clamp ? 1 : 0);
}
template <size_t kIndex>
constexpr LoopFn loop_at() {
  constexpr auto z = static_cast<SpanZ>(kIndex / 8);
  constexpr auto fog = static_cast<SpanFog>(kIndex / 4 % 2);
  return fused_loop<z, fog, (kIndex / 2 % 2) != 0, (kIndex % 2) != 0>;
}
template <size_t... kI>
constexpr std::array<LoopFn, sizeof...(kI)> make_loops(std::index_sequence<kI...>) {
  return {loop_at<kI>()...};
}
constexpr std::array<LoopFn, kLoops> kLoopTable = make_loops(std::make_index_sequence<kLoops>{});
static_assert(key_index(SpanZ::kZ24, SpanFog::kVertex, true, true) == kLoops - 1, "table covers every key");

}  // namespace

SpanKey span_key(const Span& s, const Triangle& t, const PixelState& ps) {
  SpanKey k;
  const int64_t nm1 = s.x1 - s.x0 - 1;
  const bool need_z = ps.depth_test || ps.depth_write;
  k.z = !need_z ? SpanZ::kNone : (ps.z24 ? SpanZ::kZ24 : SpanZ::kZ16);
  k.fog = ps.fog ? SpanFog::kVertex : SpanFog::kNone;  // per-pixel fog never gets here
  k.rgb565 = ps.rgb565;
  bool in = stays_in(s.start[kPlaneR], t.plane[kPlaneR].dx, nm1, 255) &
            stays_in(s.start[kPlaneG], t.plane[kPlaneG].dx, nm1, 255) &
            stays_in(s.start[kPlaneB], t.plane[kPlaneB].dx, nm1, 255);
  if (need_z) in = in & stays_in(s.start[kPlaneZ], t.plane[kPlaneZ].dx, nm1, ps.z24 ? 0xFFFFFFu : 0xFFFFu);
  if (k.fog == SpanFog::kVertex) in = in & stays_in(s.start[kPlaneFog], t.plane[kPlaneFog].dx, nm1, kFogFull);
  k.clamp = !in;
  return k;
}

bool fused_span_applies(const Span& s, const PixelState& ps, uint32_t zaddr, uint32_t caddr) {
  // Per-pixel fog is the fixed-point fog unit's (docs/arithmetic.md, FogUnitCore), which these
  // loops do not repeat: such spans, and any installed unit, take the reference path.
  if (ps.units.zunit || ps.units.color || ps.units.fog || (ps.fog && ps.fog_per_pixel) || ps.color_bias_lsb != 0 ||
      s.x1 <= s.x0)
    return false;
  if (!(ps.depth_test || ps.depth_write)) return true;
  const uint64_t n = static_cast<uint64_t>(s.x1 - s.x0);
  const uint64_t zend = zaddr + n * depth_bytes(ps.z24), cend = caddr + n * color_bytes(ps.rgb565);
  return zend <= caddr || cend <= zaddr;
}

bool shade_span(const Span& s, const Triangle& t, const PixelState& ps, VideoMemory& mem, Counters& cnt) {
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const uint32_t zb = depth_bytes(ps.z24), cb = color_bytes(ps.rgb565);
  const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * zb;
  const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch + static_cast<uint32_t>(s.x0) * cb;
  if (!fused_span_applies(s, ps, zaddr, caddr)) return shade_span_reference(s, t, ps, mem, cnt);
  const bool need_z = ps.depth_test || ps.depth_write;
  // The reference's refusals: a row outside memory, a misaligned depth row (ZUnitCore's check).
  if (n > kMaxSpan || (need_z && (!mem.contains(zaddr, n * zb) || zaddr % zb != 0)) || !mem.contains(caddr, n * cb)) {
    return false;
  }
  const SpanKey k = span_key(s, t, ps);
  uint32_t passed = 0;
  kLoopTable[key_index(k.z, k.fog, k.rgb565, k.clamp)](s, t, ps, need_z ? mem.raw(zaddr) : nullptr, mem.raw(caddr), n,
                                                         passed);
  cnt.add(Counter::SAMPLES_RASTERIZED, n);
  cnt.add(Counter::Z_FAILED, need_z ? n - passed : 0);
  cnt.add(Counter::Z_WRITES, need_z && ps.depth_write ? passed : 0);
  cnt.add(Counter::SAMPLES_WRITTEN, passed);
  cnt.add(Counter::SPANS);
  return true;
}

}  // namespace rg1::core
