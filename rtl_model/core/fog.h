// The fog unit: each sample's fog amount f9 (0..256, the colour blend's scale) from the
// interpolator's fog planes, in fixed point (docs/arithmetic.md, Fog). The C++ core (FogUnitCore)
// and the verilated RTL (rtl::FogUnitRtl, rtl_model/rtl/fog_rtl.h) both implement FogUnit, so
// shade_span() takes either.
//
// Per vertex, T&L computed f at the vertices and the unit only rounds the interpolated plane.
// Per pixel, it computes f from the perspective-correct distance ratio r = DQ / Q (a pipelined
// restoring divider in the RTL) with one multiply-add (linear), or a multiply, an optional
// square and the 257-entry exp2 table with linear interpolation (exp, exp2). The per-triangle
// constants (FogCoeffs) come from setup's binary32 arithmetic, fog_coeffs().
#pragma once

#include <cstdint>

#include "rtl_model/core/tnl.h"

namespace rg1::core {

// What the unit computes for a sample; Step is linear fog with start == end.
enum class FogFunc : uint8_t { Off = 0, Vertex = 1, Linear = 2, Step = 3, Exp = 4, Exp2 = 5 };

// Fixed-point formats (bounds are enforced by fog_coeffs(); the unit relies on them):
//   r    u1.24, 0..2^24: d / d_max at the sample
//   Linear: f = a + g·r in 2^-40 units; a = F0 = f(r = 0), |a| <= 2^60; g = G = df/dr in
//           2^-16 units, |g| <= 2^35 (a ramp at least 2^-19 of d_max long)
//   Step:   f = 1 when r >= a (a = R0 in 2^-24 units, 0..2^24 + 1), else 0
//   Exp:    x = min((a·r) >> 24, kFogXMax), a = K = ρ·d_max·log2(e) in 2^-16 units, 0..2^40 − 1
//   Exp2:   y = min((a·r) >> 24, kFogYMax), a = K = ρ·d_max·sqrt(log2 e) likewise,
//           x = min((y·y) >> 16, kFogXMax)
//   Exp, Exp2: x in u5.16, f = 1 − 2^−x with 2^−x from fog_exp2_neg()
struct FogCoeffs {
  FogFunc func = FogFunc::Off;
  int64_t a = 0;
  int64_t g = 0;
};

inline constexpr int64_t kFogLinearAMax = int64_t{1} << 60;
inline constexpr int64_t kFogLinearGMax = int64_t{1} << 35;
inline constexpr int64_t kFogStepNever = (int64_t{1} << 24) + 1;
inline constexpr int64_t kFogKMax = (int64_t{1} << 40) - 1;
inline constexpr uint32_t kFogRatioOne = 1u << 24;
inline constexpr uint32_t kFogXMax = (32u << 16) - 1;  // 2^−x below 2^−32: f9 is 256 long before
inline constexpr uint32_t kFogYMax = (8u << 16) - 1;   // y >= 5.66 already saturates x

// Setup's part, once per triangle: the state's fog function and the triangle's largest vertex
// distance d_max (>= 0) as the unit's constants, in binary32 then rounded to the formats above
// (docs/arithmetic.md). `per_pixel` false gives FogFunc::Vertex, kind Off gives FogFunc::Off.
FogCoeffs fog_coeffs(FogKind kind, bool per_pixel, float start, float end, float density, float d_max);

// r = floor(DQ·2^24 / Q) clamped to [0, 2^24]; 0 when Q <= 0 or DQ <= 0.
uint32_t fog_ratio(int64_t dq, int64_t q);

// 2^−x for x in u5.16 (x < 2^21), in u1.24: the table entry at x's top fraction byte, linearly
// interpolated with the low byte (rounded), shifted right by x's integer part (truncated).
uint32_t fog_exp2_neg(uint32_t x);

// The table, round(2^24·2^(−j/256)) for j = 0..256 (rtl_model/core/gen_fog_table.py).
extern const uint32_t kFogExp2Table[257];

// Per vertex: the colour planes' output rounding (a + 2^23) >> 24 of the fog plane value,
// clamped to 0..256 (docs/arithmetic.md, Fog: per vertex). The add wraps at 64 bits, as the
// RTL's does.
inline uint32_t fog_f9_vertex(int64_t v) {
  const int64_t fa = static_cast<int64_t>(static_cast<uint64_t>(v) + (uint64_t{1} << 23)) >> 24;
  return static_cast<uint32_t>(fa < 0 ? 0 : (fa > 256 ? 256 : fa));
}

// fog_ratio() without the 128-bit division, for the span loops: one binary64 division and an
// exact integer correction. With 0 < dq < q, N = dq·2^24 and q both exact in binary64 (dq < 2^40,
// q < 2^53), the correctly rounded quotient lies within 2^-29 of N/q < 2^24, and rounding is
// monotonic, so its floor t is floor(N/q) or one more; N − t·q, exact in wrapping 64-bit
// arithmetic since its true value lies in (−q, q), says which. Other operands go to fog_ratio().
// FogCore.RatioFastPathMatchesTheDivision holds it to fog_ratio() on random and boundary operands.
// The division and correction alone, for operands known to satisfy 0 < dq < q, dq < 2^40, q < 2^53.
inline uint32_t fog_ratio_in_range(int64_t dq, int64_t q) {
  const uint64_t n = static_cast<uint64_t>(dq) << 24;
  uint64_t t = static_cast<uint64_t>(static_cast<double>(dq) * 16777216.0 / static_cast<double>(q));
  if (static_cast<int64_t>(n - t * static_cast<uint64_t>(q)) < 0) --t;
  return static_cast<uint32_t>(t);
}
inline uint32_t fog_ratio_fast(int64_t dq, int64_t q) {
  if (q <= 0 || dq <= 0) return 0;
  if (dq >= q) return 1u << 24;
  if (dq >= (int64_t{1} << 40) || q >= (int64_t{1} << 53)) return fog_ratio(dq, q);
  return fog_ratio_in_range(dq, q);
}

// The constants as the unit's ports see them: g sign-extended from its 37-bit port, K masked to
// its 40-bit port. fog_f9_of_ratio() takes them so; a span loop converts them once.
inline FogCoeffs fog_ports(const FogCoeffs& c) {
  FogCoeffs p = c;
  if (c.func == FogFunc::Linear) p.g = static_cast<int64_t>(static_cast<uint64_t>(c.g) << 27) >> 27;
  if (c.func == FogFunc::Exp || c.func == FogFunc::Exp2)
    p.a = static_cast<int64_t>(static_cast<uint64_t>(c.a) & static_cast<uint64_t>(kFogKMax));
  return p;
}

// One sample's per-pixel f9 from its ratio r (fog_ratio()) for a fixed function, so a span loop
// specialised on the function has no switch; fog_f9() is the same with the switch. `c` as
// fog_ports() gives it.
template <FogFunc kFunc>
inline uint32_t fog_f9_of_ratio(const FogCoeffs& c, uint32_t r) {
  static_assert(kFunc != FogFunc::Off && kFunc != FogFunc::Vertex, "per-pixel functions only");
  if constexpr (kFunc == FogFunc::Linear) {
    // g from the 37-bit port: g·r fits 61 bits. The 64-bit sum wraps as the RTL's adder does (in
    // range, see above, it never wraps).
    const int64_t f = static_cast<int64_t>(static_cast<uint64_t>(c.a) + static_cast<uint64_t>(c.g * int64_t{r}));
    const int64_t v = static_cast<int64_t>(static_cast<uint64_t>(f) + (uint64_t{1} << 31)) >> 32;
    return static_cast<uint32_t>(v < 0 ? 0 : (v > 256 ? 256 : v));
  } else if constexpr (kFunc == FogFunc::Step) {
    return int64_t{r} >= c.a ? 256u : 0u;
  } else {
    const uint64_t kr = (static_cast<uint64_t>(c.a) * r) >> 24;
    uint64_t x = 0;
    if constexpr (kFunc == FogFunc::Exp) {
      x = kr < kFogXMax ? kr : kFogXMax;
    } else {
      const uint64_t y = kr < kFogYMax ? kr : kFogYMax;
      const uint64_t y2 = (y * y) >> 16;
      x = y2 < kFogXMax ? y2 : kFogXMax;
    }
    // f = 1 − e, e in u1.24: f9 = floor(f·256 + 1/2)
    return ((kFogRatioOne - fog_exp2_neg(static_cast<uint32_t>(x))) + (1u << 15)) >> 16;
  }
}

// One sample's f9 in 0..256. `v` is the fog plane value (Vertex: the 0.16 fog amount with the
// plane's 16 extra bits) or DQ (per pixel), `q` the Q plane value (per pixel only).
uint32_t fog_f9(const FogCoeffs& c, int64_t v, int64_t q);

// A span's samples as the interpolator hands them to the unit: plane values at sample 0 and
// their steps per sample.
struct FogSpan {
  uint32_t count = 0;
  FogCoeffs c;
  int64_t v = 0, dv = 0;  // fog plane (Vertex) or DQ plane (per pixel)
  int64_t q = 0, dq = 0;  // Q plane (per pixel)
};

struct FogSpanResult {
  uint64_t cycles = 0;  // time the implementation took; 0 when untimed
};

class FogUnit {
 public:
  virtual ~FogUnit() = default;
  // Writes the span's count fog amounts to f9[0..count).
  virtual void process_span(const FogSpan& s, uint16_t* f9, FogSpanResult& r) = 0;
};

// The functional core, untimed.
class FogUnitCore final : public FogUnit {
 public:
  void process_span(const FogSpan& s, uint16_t* f9, FogSpanResult& r) override;
};

}  // namespace rg1::core
