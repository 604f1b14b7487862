// The fused span loop in lanes (span_kernel.cpp's fused_loop, for its unclamped keys):
// L samples per step with the compiler's vector types, 4 lanes of 32 bits on the x86-64 baseline
// (SSE2) and 8 with AVX2, picked when the program starts. The scalar fused_loop stays the
// reference; Pixel.FusedSpan* (at every width) and Pixel.LaneLoopsMatchTheScalarLoopOnDirectedSpans
// compare both widths with it and with shade_span_reference().
//
// Why 32-bit lanes are exact: in an unclamped span every sample's rounded plane value lies in
// [0, max] (span_in_range() checked both ends of the affine run). For a block starting at the
// biased 64-bit value B and a step dx = D·2^24 + d (0 <= d < 2^24), lane j's value is
//   floor((B + j·dx) / 2^24) = (B >> 24) + j·D + ((B mod 2^24) + j·d) >> 24
// exactly; the last term's sum stays below 2^27 for j < 8, and the whole sum, computed modulo
// 2^32, is the true value because that lies in [0, 2^24].
//
// RGB565 packs by to_n_bits_by_multiply() (color.h) rather than color_tables(), whose lookups
// lanes cannot make.
#pragma once

#include <cstdint>
#include <cstring>

#include "rtl_model/core/raster.h"

// Every function here is inlined into lanes4() or lanes8() (span_kernel.cpp), so no vector crosses
// a call: the 32-byte vectors' ABI, which depends on whether AVX is enabled, never applies. GCC
// reports it at the end of the including file, so the setting is left on for that file (this
// header is span_kernel.cpp's alone).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rg1::core::simd {

// Where a sample's fog amount comes from (a key's fog path, for the loops that have lanes).
enum class FogSrc : uint8_t { kNone, kPlane, kArray, kFlat };

struct Lanes4 {
  static constexpr int L = 4;
  typedef uint32_t U __attribute__((vector_size(16)));
  typedef int32_t I __attribute__((vector_size(16)));
  typedef uint16_t H __attribute__((vector_size(8)));
};
struct Lanes8 {
  static constexpr int L = 8;
  typedef uint32_t U __attribute__((vector_size(32)));
  typedef int32_t I __attribute__((vector_size(32)));
  typedef uint16_t H __attribute__((vector_size(16)));
};

// What the lanes read, prepared once per span by the caller.
struct SpanIn {
  const Span* s;
  const Triangle* t;
  uint32_t n;
  uint32_t func;    // depth_func_bits()
  bool zwrite;
  uint8_t fog_rgb[3];
  const uint16_t* f9;  // FogSrc::kArray: n amounts
  uint32_t flat_f9;    // FogSrc::kFlat
  uint32_t flat_rgb[3];  // a flat key's colour, rounded
  bool dither;           // RGB565 keys
};

#define RG1_SIMD_INLINE inline __attribute__((always_inline))

// One plane's stepping in lanes: b is the biased value of the block's first sample.
template <class W>
struct LanePlane {
  typename W::U jd, jD;
  int64_t b, step;  // block base, and its change per block (L·dx)
  RG1_SIMD_INLINE void init(int64_t start, int64_t dx, uint32_t i0) {
    b = start + (int64_t{1} << 23) + static_cast<int64_t>(i0) * dx;
    step = dx * W::L;
    typename W::U iota;
    for (int j = 0; j < W::L; ++j) iota[j] = static_cast<uint32_t>(j);
    jd = iota * static_cast<uint32_t>(dx & 0xFFFFFF);
    jD = iota * static_cast<uint32_t>(static_cast<uint64_t>(dx >> 24));  // floor(dx / 2^24), mod 2^32
  }
  RG1_SIMD_INLINE typename W::U values() const {
    const uint32_t hi = static_cast<uint32_t>(static_cast<uint64_t>(b >> 24)), lo = static_cast<uint32_t>(b & 0xFFFFFF);
    const typename W::U vlo = lo + jd;
    return (hi + jD) + (vlo >> 24);
  }
  RG1_SIMD_INLINE void next() { b += step; }
};

// Each lane's dither_bias() for a block whose first sample is in column c of threshold row y:
// v[dither][y][c][j] for the sample in column (c + j) mod 4, for up to 8 lanes.
struct DitherBiasTable {
  uint32_t v[2][4][4][8];
};
constexpr DitherBiasTable dither_bias_table() {
  DitherBiasTable t{};
  for (int d = 0; d < 2; ++d)
    for (int y = 0; y < 4; ++y)
      for (int c = 0; c < 4; ++c)
        for (int j = 0; j < 8; ++j) t.v[d][y][c][j] = dither_bias(d != 0, kBayer4[y][(c + j) & 3]);
  return t;
}
inline constexpr DitherBiasTable kDitherBias = dither_bias_table();

// to_n_bits_by_multiply() of each lane, with b the lanes' dither biases.
template <class W>
RG1_SIMD_INLINE typename W::U to_n_bits(const typename W::U& c, uint32_t n, const typename W::U& b) {
  return ((c * n + b) * kDiv255Mul) >> kDiv255Shift;
}

// One block of L samples at zrow / crow (kZ's words; RGBA8888, or RGB565 with `bias` the lanes'
// dither biases); returns the lanes that passed the depth test (all ones).
template <class W, SpanZ kZ, FogSrc kFog, bool kRgb565, bool kFlat>
RG1_SIMD_INLINE typename W::U block(const SpanIn& in, LanePlane<W>& pz, LanePlane<W>& pr, LanePlane<W>& pg,
                                    LanePlane<W>& pb, LanePlane<W>& pf, uint8_t* zrow,
                                    uint8_t* crow, const uint16_t* f9, const typename W::U& bias) {
  using U = typename W::U;
  U pass = U{} - 1u;
  if constexpr (kZ != SpanZ::kNone) {
    const U zin = pz.values();
    U stored;
    if constexpr (kZ == SpanZ::kZ24) {
      std::memcpy(&stored, zrow, sizeof stored);
    } else {
      typename W::H h;
      std::memcpy(&h, zrow, sizeof h);
      stored = __builtin_convertvector(h, U);
    }
    const U lt = reinterpret_cast<U>(zin < stored), eq = reinterpret_cast<U>(zin == stored),
            gt = reinterpret_cast<U>(zin > stored);
    const U m_lt = U{} - (in.func & 1u), m_eq = U{} - ((in.func >> 1) & 1u), m_gt = U{} - ((in.func >> 2) & 1u);
    pass &= (lt & m_lt) | (eq & m_eq) | (gt & m_gt);
    if (in.zwrite) {
      const U out = (zin & pass) | (stored & ~pass);
      if constexpr (kZ == SpanZ::kZ24) {
        std::memcpy(zrow, &out, sizeof out);
      } else {
        const typename W::H h = __builtin_convertvector(out, typename W::H);
        std::memcpy(zrow, &h, sizeof h);
      }
    }
    pz.next();
  }
  U r, g, b;
  if constexpr (kFlat) {
    r = U{} + in.flat_rgb[0];
    g = U{} + in.flat_rgb[1];
    b = U{} + in.flat_rgb[2];
  } else {
    r = pr.values();
    g = pg.values();
    b = pb.values();
    pr.next();
    pg.next();
    pb.next();
  }
  if constexpr (kFog != FogSrc::kNone) {
    U a;
    if constexpr (kFog == FogSrc::kPlane) {
      a = pf.values();
      pf.next();
    } else if constexpr (kFog == FogSrc::kArray) {
      typename W::H h;
      std::memcpy(&h, f9, sizeof h);
      a = __builtin_convertvector(h, U);
    } else {
      a = U{} + in.flat_f9;
    }
    const U keep = 256u - a;
    // fog_blend() in lanes: every product and sum stays below 2^17.
    r = (r * keep + static_cast<uint32_t>(in.fog_rgb[0]) * a + 128u) >> 8;
    g = (g * keep + static_cast<uint32_t>(in.fog_rgb[1]) * a + 128u) >> 8;
    b = (b * keep + static_cast<uint32_t>(in.fog_rgb[2]) * a + 128u) >> 8;
  }
  if constexpr (kRgb565) {
    using H = typename W::H;
    const U p = (to_n_bits<W>(r, 31, bias) << 11) | (to_n_bits<W>(g, 63, bias) << 5) | to_n_bits<W>(b, 31, bias);
    const H h = __builtin_convertvector(p, H);
    if constexpr (kZ == SpanZ::kNone) {
      std::memcpy(crow, &h, sizeof h);
    } else {
      const H keep = __builtin_convertvector(pass, H);
      H old;
      std::memcpy(&old, crow, sizeof old);
      const H out = (h & keep) | (old & ~keep);
      std::memcpy(crow, &out, sizeof out);
    }
  } else {
    (void)bias;
    const U p = r | (g << 8) | (b << 16) | 0xFF000000u;
    if constexpr (kZ == SpanZ::kNone) {
      std::memcpy(crow, &p, sizeof p);
    } else {
      U old;
      std::memcpy(&old, crow, sizeof old);
      const U out = (p & pass) | (old & ~pass);
      std::memcpy(crow, &out, sizeof out);
    }
  }
  return pass;
}

// Samples [i0, i) of the span in blocks of L, i the last multiple of L past i0 that fits; the
// caller's scalar loop does the rest. Adds the samples that passed to `passed`; returns i.
template <class W, SpanZ kZ, FogSrc kFog, bool kRgb565, bool kFlat>
RG1_SIMD_INLINE uint32_t span(const SpanIn& in, uint8_t* zrow, uint8_t* crow, uint32_t i0, uint32_t& passed) {
  using U = typename W::U;
  constexpr int L = W::L;
  constexpr uint32_t zb = kZ == SpanZ::kZ24 ? 4 : 2, cb = kRgb565 ? 2 : 4;
  if (i0 + L > in.n) return i0;
  const Span& s = *in.s;
  const Triangle& t = *in.t;
  LanePlane<W> pz, pr, pg, pb, pf;
  if constexpr (kZ != SpanZ::kNone) pz.init(s.start[kPlaneZ], t.plane[kPlaneZ].dx, i0);
  if constexpr (!kFlat) {
    pr.init(s.start[kPlaneR], t.plane[kPlaneR].dx, i0);
    pg.init(s.start[kPlaneG], t.plane[kPlaneG].dx, i0);
    pb.init(s.start[kPlaneB], t.plane[kPlaneB].dx, i0);
  }
  if constexpr (kFog == FogSrc::kPlane) pf.init(s.start[kPlaneFog], t.plane[kPlaneFog].dx, i0);
  // The dither repeats every 4 samples and L is a multiple of 4, so every block starts on the
  // same column of the threshold row.
  U bias{};
  if constexpr (kRgb565)
    std::memcpy(&bias, kDitherBias.v[in.dither][s.y & 3][(s.x0 + static_cast<int>(i0)) & 3], sizeof bias);
  U count{};
  uint32_t i = i0;
  for (; i + L <= in.n; i += L) {
    count -= block<W, kZ, kFog, kRgb565, kFlat>(in, pz, pr, pg, pb, pf, zrow + i * zb, crow + i * cb,
                                                in.f9 ? in.f9 + i : nullptr, bias);
  }
  for (int j = 0; j < L; ++j) passed += count[j];
  return i;
}

}  // namespace rg1::core::simd
