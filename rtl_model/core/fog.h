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
