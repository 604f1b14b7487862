#include "rtl_model/core/span_kernel.h"

#include <array>
#include <atomic>
#include <cstring>
#include <utility>
#include <type_traits>

#include "rtl_model/core/color.h"
#include "rtl_model/core/color_tables.h"
#include "rtl_model/core/color_unit.h"
#include "rtl_model/core/features.h"
#include "rtl_model/core/fmath.h"
#include "rtl_model/core/fog.h"
#include "rtl_model/core/span_simd.h"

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

constexpr bool per_pixel(SpanFog f) { return f != SpanFog::kNone && f != SpanFog::kVertex; }
constexpr FogFunc fog_func(SpanFog f) {
  return f == SpanFog::kLinear ? FogFunc::Linear
                               : (f == SpanFog::kStep ? FogFunc::Step : (f == SpanFog::kExp ? FogFunc::Exp : FogFunc::Exp2));
}

// The lane loops (span_simd.h): the baseline's 4 lanes, and 8 then 4 in an AVX2 copy of the same
// code. Each returns where the scalar loop takes over (fewer than 4 samples before the end).
template <SpanZ kZ, simd::FogSrc kFog, bool kRgb565, bool kFlat>
uint32_t lanes4(const simd::SpanIn& in, uint8_t* zrow, uint8_t* crow, uint32_t& passed) {
  return simd::span<simd::Lanes4, kZ, kFog, kRgb565, kFlat>(in, zrow, crow, 0, passed);
}
template <SpanZ kZ, simd::FogSrc kFog, bool kRgb565, bool kFlat>
__attribute__((target("avx2"))) uint32_t lanes8(const simd::SpanIn& in, uint8_t* zrow, uint8_t* crow,
                                                uint32_t& passed) {
  const uint32_t i = simd::span<simd::Lanes8, kZ, kFog, kRgb565, kFlat>(in, zrow, crow, 0, passed);
  return simd::span<simd::Lanes4, kZ, kFog, kRgb565, kFlat>(in, zrow, crow, i, passed);
}

bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
SpanLanes widest_lanes() { return cpu_has_avx2() ? SpanLanes::k8 : SpanLanes::k4; }
std::atomic<SpanLanes> g_lanes{widest_lanes()};

template <SpanZ kZ, simd::FogSrc kFog, bool kRgb565, bool kFlat>
uint32_t run_lanes(SpanLanes lanes, const simd::SpanIn& in, uint8_t* zrow, uint8_t* crow, uint32_t& passed) {
  return lanes == SpanLanes::k8 ? lanes8<kZ, kFog, kRgb565, kFlat>(in, zrow, crow, passed)
                                : lanes4<kZ, kFog, kRgb565, kFlat>(in, zrow, crow, passed);
}

// Aligned to a cache line: where a loop this tight starts within its 64-byte line moved its
// speed by up to 20 % between identical copies of this file in one binary (rg1_feature_bench,
// docs/benchmarks.md), so the start is pinned instead of left to the link order.
template <SpanZ kZ, SpanFog kFog, bool kRgb565, bool kFlat, bool kClamp>
__attribute__((aligned(64))) void fused_loop(const Span& s, const Triangle& t, const PixelState& ps, const FogCoeffs& fc, uint8_t* zrow,
                uint8_t* crow, uint32_t n, uint32_t& passed) {
  constexpr int64_t kZMax = kZ == SpanZ::kZ24 ? 0xFFFFFF : 0xFFFF;
  const uint32_t func = depth_func_bits(ps);
  const bool zwrite = ps.depth_write;
  const bool dither = ps.dither;
  const uint32_t fog_r = ps.fog_rgb[0], fog_g = ps.fog_rgb[1], fog_b = ps.fog_rgb[2];
  // Every plane pre-biased by the rounding half, so a sample's value is one shift.
  int64_t z = s.start[kPlaneZ] + kHalf, r = s.start[kPlaneR] + kHalf, g = s.start[kPlaneG] + kHalf,
          b = s.start[kPlaneB] + kHalf;
  const int64_t dz = t.plane[kPlaneZ].dx;
  // Flat shading: setup built no colour plane (plane_first = kPlaneZ), the colour is one value
  // in [0, 255 << 24] (no clamp), rounded once here; r, g, b are then dead and not stepped.
  const int64_t dr = kFlat ? 0 : t.plane[kPlaneR].dx, dg = kFlat ? 0 : t.plane[kPlaneG].dx,
                db = kFlat ? 0 : t.plane[kPlaneB].dx;
  [[maybe_unused]] const uint32_t flat_r = kFlat ? static_cast<uint32_t>(rounded(t.flat_rgb[0])) : 0,
                                  flat_g = kFlat ? static_cast<uint32_t>(rounded(t.flat_rgb[1])) : 0,
                                  flat_b = kFlat ? static_cast<uint32_t>(rounded(t.flat_rgb[2])) : 0;
  // The fog plane (per vertex, pre-biased), or DQ and Q as the fog unit reads them (per pixel).
  int64_t f = 0, df = 0, q = 0, dq = 0;
  if constexpr (kFog == SpanFog::kVertex) {
    f = s.start[kPlaneFog] + kHalf;
    df = t.plane[kPlaneFog].dx;
  }
  // Per pixel: when 0 < DQ < Q, DQ < 2^40 and Q < 2^53 hold at both ends of the span they hold
  // at every sample (the planes, and DQ − Q, are affine along it), so no sample needs the
  // ratio's range tests.
  [[maybe_unused]] bool ratio_in_range = false;
  [[maybe_unused]] const FogCoeffs ports = fog_ports(fc);
  if constexpr (per_pixel(kFog)) {
    f = s.start[kPlaneDQ];
    df = t.plane[kPlaneDQ].dx;
    q = s.start[kPlaneQ];
    dq = t.plane[kPlaneQ].dx;
    const int64_t nm1 = static_cast<int64_t>(n) - 1;
    constexpr int64_t kStepMax = int64_t{1} << 48;  // keeps f + nm1·df exact (nm1 < 2^11)
    if (df > -kStepMax && df < kStepMax && dq > -kStepMax && dq < kStepMax && f > -kStepMax && f < kStepMax &&
        q > -kStepMax && q < kStepMax) {
      const int64_t f1 = f + nm1 * df, q1 = q + nm1 * dq;
      ratio_in_range = f > 0 && f1 > 0 && f < q && f1 < q1 && f < (int64_t{1} << 40) && f1 < (int64_t{1} << 40) &&
                       q < (int64_t{1} << 53) && q1 < (int64_t{1} << 53);
    }
  }
  // DQ and Q flat along the span (a floor row seen without roll: w is the same across it): one
  // fog amount for every sample, so the division leaves the loop.
  [[maybe_unused]] const bool fog_flat = per_pixel(kFog) && df == 0 && dq == 0;
  [[maybe_unused]] uint32_t flat_f9 = 0;
  // Otherwise, for a span in range, every sample's f9 first, in a loop of independent divisions
  // with no branch, which the core overlaps; the main loop then reads them.
  [[maybe_unused]] uint16_t f9s[per_pixel(kFog) ? kMaxSpan : 1];
  if constexpr (per_pixel(kFog)) {
    if (fog_flat) {
      flat_f9 = fog_f9_of_ratio<fog_func(kFog)>(ports, fog_ratio_fast(f, q));
    } else if (ratio_in_range) {
      int64_t fv = f, qv = q;
      for (uint32_t i = 0; i < n; ++i, fv += df, qv += dq)
        f9s[i] = static_cast<uint16_t>(fog_f9_of_ratio<fog_func(kFog)>(ports, fog_ratio_in_range(fv, qv)));
    }
  }
  // RGB565: the packing's table row of each x mod 4 on this span's row (the dither repeats
  // every four samples).
  [[maybe_unused]] const ColorTables* ct = nullptr;
  [[maybe_unused]] int dither_row[4] = {};
  if constexpr (kRgb565) {
    ct = &color_tables();
    for (int k = 0; k < 4; ++k) dither_row[k] = ColorTables::row(dither, k, s.y);
  }
  // The unclamped keys run most of a span of 4 or more in lanes; the loop below does the rest
  // from sample i0 (or everything, with kScalar or a per-pixel fog span out of range).
  uint32_t i0 = 0, count = 0;
  if constexpr (!kClamp) {
    const SpanLanes lanes = g_lanes.load(std::memory_order_relaxed);
    if (lanes != SpanLanes::kScalar && n >= 4) {
      simd::SpanIn in{&s, &t, n, func, zwrite, {ps.fog_rgb[0], ps.fog_rgb[1], ps.fog_rgb[2]}, nullptr, 0,
                      {flat_r, flat_g, flat_b}, dither};
      if constexpr (kFog == SpanFog::kNone) {
        i0 = run_lanes<kZ, simd::FogSrc::kNone, kRgb565, kFlat>(lanes, in, zrow, crow, count);
      } else if constexpr (kFog == SpanFog::kVertex) {
        i0 = run_lanes<kZ, simd::FogSrc::kPlane, kRgb565, kFlat>(lanes, in, zrow, crow, count);
      } else if (fog_flat) {
        in.flat_f9 = flat_f9;
        i0 = run_lanes<kZ, simd::FogSrc::kFlat, kRgb565, kFlat>(lanes, in, zrow, crow, count);
      } else if (ratio_in_range) {
        in.f9 = f9s;
        i0 = run_lanes<kZ, simd::FogSrc::kArray, kRgb565, kFlat>(lanes, in, zrow, crow, count);
      }
      const int64_t k = i0;
      z += k * dz;
      r += k * dr;
      g += k * dg;
      b += k * db;
      f += k * df;
      q += k * dq;
    }
  }
  // Planes a key leaves out are dead stores here, which the compiler drops.
  for (uint32_t i = i0; i < n; ++i, z += dz, r += dr, g += dg, b += db, f += df, q += dq) {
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
    if constexpr (kFlat) {
      cr = flat_r;
      cg = flat_g;
      cb = flat_b;
    } else if constexpr (kClamp) {
      cr = static_cast<uint32_t>(clamp_to(r >> kFracBits, 255));
      cg = static_cast<uint32_t>(clamp_to(g >> kFracBits, 255));
      cb = static_cast<uint32_t>(clamp_to(b >> kFracBits, 255));
    } else {
      cr = static_cast<uint32_t>(r >> kFracBits);
      cg = static_cast<uint32_t>(g >> kFracBits);
      cb = static_cast<uint32_t>(b >> kFracBits);
    }
    if constexpr (kFog != SpanFog::kNone) {
      uint32_t a;
      if constexpr (kFog == SpanFog::kVertex) {
        const int64_t fr = f >> kFracBits;
        a = static_cast<uint32_t>(kClamp ? clamp_to(fr, kFogFull) : fr);
      } else {
        a = fog_flat ? flat_f9 : (ratio_in_range ? f9s[i] : fog_f9_of_ratio<fog_func(kFog)>(ports, fog_ratio_fast(f, q)));
      }
      cr = fog_blend(cr, fog_r, a);
      cg = fog_blend(cg, fog_g, a);
      cb = fog_blend(cb, fog_b, a);
    }
    if constexpr (kRgb565) {
      // Channels are in 0..255 here (the clamp, or stays_in for the span, and fog_blend keep
      // them there), the table's domain.
      const uint16_t p = ct->pack565(cr, cg, cb, dither_row[(s.x0 + static_cast<int>(i)) & 3]);
      std::memcpy(crow + i * 2, &p, 2);
    } else {
      const uint32_t p = pack8888(cr, cg, cb);
      std::memcpy(crow + i * 4, &p, 4);
    }
  }
  passed = count;
}

using LoopFn = void (*)(const Span&, const Triangle&, const PixelState&, const FogCoeffs&, uint8_t*, uint8_t*,
                        uint32_t, uint32_t&);

// The table of loops, indexed by key_index(): z (3) x fog (6) x rgb565 (2) x flat (2) x clamp (2).
constexpr size_t kFogPaths = 6;
constexpr size_t kLoops = 3 * kFogPaths * 8;
constexpr size_t key_index(SpanZ z, SpanFog fog, bool rgb565, bool flat, bool clamp) {
  return (((static_cast<size_t>(z) * kFogPaths + static_cast<size_t>(fog)) * 2 + (rgb565 ? 1 : 0)) * 2 + (flat ? 1 : 0)) * 2 +
         (clamp ? 1 : 0);
}
template <size_t kIndex>
constexpr LoopFn loop_at() {
  constexpr auto z = static_cast<SpanZ>(kIndex / (8 * kFogPaths));
  constexpr auto fog = static_cast<SpanFog>(kIndex / 8 % kFogPaths);
  return fused_loop<z, fog, (kIndex / 4 % 2) != 0, (kIndex / 2 % 2) != 0, (kIndex % 2) != 0>;
}
template <size_t... kI>
constexpr std::array<LoopFn, sizeof...(kI)> make_loops(std::index_sequence<kI...>) {
  return {loop_at<kI>()...};
}
constexpr std::array<LoopFn, kLoops> kLoopTable = make_loops(std::make_index_sequence<kLoops>{});
static_assert(key_index(SpanZ::kZ24, SpanFog::kExp2, true, true, true) == kLoops - 1, "table covers every key");

SpanFog fog_path(const PixelState& ps, const FogCoeffs& fc) {
  if (!kBuildFog || !ps.fog) return SpanFog::kNone;
  if (!ps.fog_per_pixel) return SpanFog::kVertex;
  switch (fc.func) {
    case FogFunc::Linear: return SpanFog::kLinear;
    case FogFunc::Step: return SpanFog::kStep;
    case FogFunc::Exp: return SpanFog::kExp;
    case FogFunc::Exp2: return SpanFog::kExp2;
    case FogFunc::Off:
    case FogFunc::Vertex: break;
  }
  return SpanFog::kNone;  // f9 = 0 everywhere: fog_blend(c, F, 0) == c
}

}  // namespace

namespace {

// True when no sample of the span needs the clamp (span_key()'s `clamp` is the negation).
bool span_in_range(const Span& s, const Triangle& t, bool need_z, bool z24, bool vertex_fog) {
  const int64_t nm1 = s.x1 - s.x0 - 1;
  // A flat colour (no plane, plane_first > kPlaneR) is in range by construction.
  bool in = t.plane_first > kPlaneR || (stays_in(s.start[kPlaneR], t.plane[kPlaneR].dx, nm1, 255) &
                                        stays_in(s.start[kPlaneG], t.plane[kPlaneG].dx, nm1, 255) &
                                        stays_in(s.start[kPlaneB], t.plane[kPlaneB].dx, nm1, 255));
  if (need_z) in = in & stays_in(s.start[kPlaneZ], t.plane[kPlaneZ].dx, nm1, z24 ? 0xFFFFFFu : 0xFFFFu);
  if (vertex_fog) in = in & stays_in(s.start[kPlaneFog], t.plane[kPlaneFog].dx, nm1, kFogFull);
  return in;
}

// The state's part of fused_span_applies(): no installed unit (the RTL is driven by the
// reference path), no fault bias.
bool fused_state(const PixelState& ps) {
  return !(ps.units.zunit || ps.units.color || ps.units.fog || ps.color_bias_lsb != 0);
}

// The fog unit's constants, as the reference forms them per span.
FogCoeffs span_fog_coeffs(const Triangle& t, const PixelState& ps) {
  return kBuildFog && ps.fog && ps.fog_per_pixel ? fog_coeffs(ps.fog_kind, true, ps.fog_start, ps.fog_end, ps.fog_density, t.fog_dmax)
                                    : FogCoeffs{};
}

}  // namespace

SpanKey span_key(const Span& s, const Triangle& t, const PixelState& ps, const FogCoeffs& fog) {
  SpanKey k;
  const bool need_z = ps.depth_test || ps.depth_write;
  k.z = !need_z ? SpanZ::kNone : (ps.z24 ? SpanZ::kZ24 : SpanZ::kZ16);
  k.fog = fog_path(ps, fog);
  k.rgb565 = ps.rgb565;
  k.flat = t.plane_first > kPlaneR;
  k.clamp = !span_in_range(s, t, need_z, ps.z24, k.fog == SpanFog::kVertex);
  return k;
}

bool fused_span_applies(const Span& s, const PixelState& ps, uint32_t zaddr, uint32_t caddr) {
  if (!fused_state(ps) || s.x1 <= s.x0) return false;
  if (!(ps.depth_test || ps.depth_write)) return true;
  const uint64_t n = static_cast<uint64_t>(s.x1 - s.x0);
  const uint64_t zend = zaddr + n * depth_bytes(ps.z24), cend = caddr + n * color_bytes(ps.rgb565);
  return zend <= caddr || cend <= zaddr;
}

SpanShader::SpanShader(const Triangle& t, const PixelState& ps, const VideoMemory& mem)
    : t_(t), ps_(ps), fused_(fused_state(ps)), need_z_(ps.depth_test || ps.depth_write), z24_(ps.z24),
      zb_(depth_bytes(ps.z24)), cb_(color_bytes(ps.rgb565)) {
  if (!fused_) return;
  check_rows(mem);
  fc_ = span_fog_coeffs(t, ps);
  const SpanFog fog = fog_path(ps, fc_);
  vertex_fog_ = fog == SpanFog::kVertex;
  const SpanZ z = !need_z_ ? SpanZ::kNone : (ps.z24 ? SpanZ::kZ24 : SpanZ::kZ16);
  loop_ = key_index(z, fog, ps.rgb565, t.plane_first > kPlaneR, false);
}

void SpanShader::check_rows(const VideoMemory& mem) {
  // The rows of every span inside the bounding box lie in [first, last) of each plane: when both
  // ranges are in memory, apart, aligned and no row is longer than kMaxSpan, no span inside the
  // box can fail shade()'s per-span tests, which it then skips.
  const Rect& b = t_.bbox;
  if (!fused_ || b.empty() || b.x0 < 0 || b.y0 < 0 || static_cast<uint32_t>(b.x1 - b.x0) > kMaxSpan) return;
  auto range = [&](uint32_t base, uint32_t pitch, uint32_t bytes, uint64_t& first, uint64_t& last) {
    first = base + uint64_t(uint32_t(b.y0)) * pitch + uint64_t(uint32_t(b.x0)) * bytes;
    last = base + uint64_t(uint32_t(b.y1 - 1)) * pitch + uint64_t(uint32_t(b.x1)) * bytes;
    // shade() forms addresses in 32 bits: the box must not wrap them.
    return last <= UINT32_MAX && last <= mem.size();
  };
  uint64_t c0, c1, z0 = 0, z1 = 0;
  if (!range(ps_.color_base, ps_.color_pitch, cb_, c0, c1)) return;
  if (need_z_) {
    if (!range(ps_.depth_base, ps_.depth_pitch, zb_, z0, z1)) return;
    if (ps_.depth_base % zb_ != 0 || ps_.depth_pitch % zb_ != 0) return;
    if (!(z1 <= c0 || c1 <= z0)) return;
  }
  rows_ok_ = true;
}

bool SpanShader::shade(const Span& s, VideoMemory& mem, Counters& cnt) const {
  const PixelState& ps = ps_;
  if (!fused_ || s.x1 <= s.x0) return shade_span_reference(s, t_, ps, mem, cnt);
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * zb_;
  const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch + static_cast<uint32_t>(s.x0) * cb_;
  const Rect& b = t_.bbox;
  if (rows_ok_ && s.y >= b.y0 && s.y < b.y1 && s.x0 >= b.x0 && s.x1 <= b.x1) {
    run(s, mem, cnt, zaddr, caddr, n);
    return true;
  }
  if (need_z_) {
    // Rows that overlap go to the reference, which finishes the Z row before it writes colour.
    const uint64_t zend = zaddr + uint64_t{n} * zb_, cend = caddr + uint64_t{n} * cb_;
    if (!(zend <= caddr || cend <= zaddr)) return shade_span_reference(s, t_, ps, mem, cnt);
  }
  // The reference's refusals: a row outside memory, a misaligned depth row (ZUnitCore's check).
  if (n > kMaxSpan || (need_z_ && (!mem.contains(zaddr, n * zb_) || zaddr % zb_ != 0)) || !mem.contains(caddr, n * cb_)) {
    return false;
  }
  run(s, mem, cnt, zaddr, caddr, n);
  return true;
}

void SpanShader::run(const Span& s, VideoMemory& mem, Counters& cnt, uint32_t zaddr, uint32_t caddr, uint32_t n) const {
  const bool clamp = !span_in_range(s, t_, need_z_, z24_, vertex_fog_);
  uint32_t passed = 0;
  kLoopTable[loop_ + (clamp ? 1 : 0)](s, t_, ps_, fc_, need_z_ ? mem.raw(zaddr) : nullptr, mem.raw(caddr), n, passed);
  cnt.add(Counter::SAMPLES_RASTERIZED, n);
  cnt.add(Counter::Z_FAILED, need_z_ ? n - passed : 0);
  cnt.add(Counter::Z_WRITES, need_z_ && ps_.depth_write ? passed : 0);
  cnt.add(Counter::SAMPLES_WRITTEN, passed);
  cnt.add(Counter::SPANS);
}

bool SpanShader::shade_triangle(int ox, int oy, VideoMemory& mem, Counters& cnt, uint32_t& spans, uint32_t& samples,
                                SpanSink* sink) const {
  // Inside the box every walker span goes to run() (shade()'s first test), since rows_ok_.
  if (!fused_ || !rows_ok_) return false;
  SpanWalker walker(t_, ox, oy);
  const Rect& bb = t_.bbox;
  const int64_t wm1 = bb.x1 - bb.x0 - 1, hm1 = bb.y1 - bb.y0 - 1;  // < 2048 (rows_ok_, viewport)
  // The plane's rounded value at the four corners in [0, max], with origin and steps below 2^48
  // so that no corner value overflows: then every sample in the box is in range.
  auto box_in = [&](int p, uint64_t max) {
    constexpr int64_t kLimit = int64_t{1} << 48;
    const int64_t o = walker.row_start(p), dx = t_.plane[p].dx, dy = t_.plane[p].dy;
    auto small = [&](int64_t v) { return v > -kLimit && v < kLimit; };
    if (!(small(o) && small(dx) && small(dy))) return false;
    auto in = [&](int64_t v) { return static_cast<uint64_t>(rounded(v)) <= max; };
    return in(o) && in(o + wm1 * dx) && in(o + hm1 * dy) && in(o + wm1 * dx + hm1 * dy);
  };
  // A flat triangle has no colour planes (plane_first > kPlaneR): its one colour needs no clamp.
  const bool flat = t_.plane_first > kPlaneR;
  bool clamp_free = flat || (box_in(kPlaneR, 255) && box_in(kPlaneG, 255) && box_in(kPlaneB, 255));
  if (need_z_) clamp_free = clamp_free && box_in(kPlaneZ, z24_ ? 0xFFFFFFu : 0xFFFFu);
  if (vertex_fog_) clamp_free = clamp_free && box_in(kPlaneFog, kFogFull);
  const PixelState& ps = ps_;
  uint32_t nspans = 0, nsamples = 0, npassed = 0;
  walker.for_each([&](const Span& s) {
    const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
    const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * zb_;
    const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch + static_cast<uint32_t>(s.x0) * cb_;
    const bool clamp = !clamp_free && !span_in_range(s, t_, need_z_, z24_, vertex_fog_);
    uint32_t passed = 0;
    kLoopTable[loop_ + (clamp ? 1 : 0)](s, t_, ps, fc_, need_z_ ? mem.raw(zaddr) : nullptr, mem.raw(caddr), n, passed);
    ++nspans;
    nsamples += n;
    npassed += passed;
    if (sink) sink->span(s, passed);
  });
  // The sums of what run() adds span by span (the counters wrap alike).
  cnt.add(Counter::SAMPLES_RASTERIZED, nsamples);
  cnt.add(Counter::Z_FAILED, need_z_ ? nsamples - npassed : 0);
  cnt.add(Counter::Z_WRITES, need_z_ && ps.depth_write ? npassed : 0);
  cnt.add(Counter::SAMPLES_WRITTEN, npassed);
  cnt.add(Counter::SPANS, nspans);
  spans = nspans;
  samples = nsamples;
  return true;
}

bool span_lanes_supported(SpanLanes lanes) { return lanes != SpanLanes::k8 || cpu_has_avx2(); }
SpanLanes span_lanes() { return g_lanes.load(std::memory_order_relaxed); }
void set_span_lanes(SpanLanes lanes) {
  g_lanes.store(span_lanes_supported(lanes) ? lanes : SpanLanes::k4, std::memory_order_relaxed);
}

bool shade_span(const Span& s, const Triangle& t, const PixelState& ps, VideoMemory& mem, Counters& cnt) {
  return SpanShader(t, ps, mem).shade(s, mem, cnt);
}

}  // namespace rg1::core
