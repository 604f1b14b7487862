#include "rtl_model/core/fog.h"

#include "rtl_model/core/fixed.h"
#include "rtl_model/core/fmath.h"

namespace rg1::core {

const uint32_t kFogExp2Table[257] = {
#include "rtl_model/core/fog_table.inc"
};

namespace {

// round(v·2^shift) clamped to [lo, hi]; NaN gives 0. In double, where v·2^shift is exact for
// every binary32 v (shift <= 40) and the clamp happens before the conversion.
int64_t fixed_sat(float v, int shift, int64_t lo, int64_t hi) {
  if (!(v == v)) return 0;
  const double x = __builtin_floor(static_cast<double>(v) * static_cast<double>(int64_t{1} << shift) + 0.5);
  if (x <= static_cast<double>(lo)) return lo;
  if (x >= static_cast<double>(hi)) return hi;
  return static_cast<int64_t>(x);
}

constexpr float kSteepSlope = 524288.0f;  // 2^19: |g| above this is a steep ramp (fog.h)

FogCoeffs linear_coeffs(float start, float end, float d_max) {
  FogCoeffs c;
  if (end == start) {
    // A step at d = start, i.e. at r = start / d_max: R0 = ceil(r0·2^24). d_max = 0 makes r0
    // ±inf (never / always) or NaN for start = 0, taken as 0: d = 0 >= start.
    c.func = FogFunc::Step;
    const float r0 = start * rcp(d_max);
    if (!(r0 == r0)) return c;
    const double x = __builtin_ceil(static_cast<double>(r0) * 16777216.0);
    c.a = x <= 0.0 ? 0 : (x >= static_cast<double>(kFogStepNever) ? kFogStepNever : static_cast<int64_t>(x));
    return c;
  }
  c.func = FogFunc::Linear;
  // f(d) = (d − start)·inv with d = d_max·r: f = f0 + g·r.
  const float inv = rcp(end - start);
  const float g = d_max * inv;
  const float f0 = (0.0f - start) * inv;
  if (g > kSteepSlope || g < -kSteepSlope) {
    // Steeper than the format holds: keep the ramp where f crosses 0, at r0 = start / d_max,
    // and give it the largest slope. r0 outside [−1, 2] leaves f clamped over r in [0, 1]
    // either way, so it is clamped there.
    c.g = g > 0.0f ? kFogLinearGMax : -kFogLinearGMax;
    const float r0 = min_nan_hi(max_nan_lo(start * rcp(d_max), -1.0f), 2.0f);
    const int64_t r0_fixed = fixed_sat(r0, 24, -(int64_t{1} << 24), int64_t{2} << 24);
    c.a = -(c.g * r0_fixed);
    return c;
  }
  // |g| <= 2^19 and |f0| saturated at 2^20: a saturated f0 still clamps to the same end.
  c.g = fixed_sat(g, 16, -kFogLinearGMax, kFogLinearGMax);
  c.a = fixed_sat(f0, 40, -kFogLinearAMax, kFogLinearAMax);
  return c;
}

}  // namespace

FogCoeffs fog_coeffs(FogKind kind, bool per_pixel, float start, float end, float density, float d_max) {
  FogCoeffs c;
  if (kind == FogKind::Off) return c;
  if (!per_pixel) {
    c.func = FogFunc::Vertex;
    return c;
  }
  const float rho = max_nan_lo(density, 0.0f);  // as in fog_amount(): negative or NaN is 0
  switch (kind) {
    case FogKind::Off:
      break;
    case FogKind::Linear:
      return linear_coeffs(start, end, d_max);
    case FogKind::Exp:
      c.func = FogFunc::Exp;
      c.a = fixed_sat((rho * d_max) * 1.44269504f, 16, 0, kFogKMax);  // log2(e)
      break;
    case FogKind::Exp2:
      c.func = FogFunc::Exp2;
      c.a = fixed_sat((rho * d_max) * 1.20112241f, 16, 0, kFogKMax);  // sqrt(log2(e))
      break;
  }
  return c;
}

uint32_t fog_ratio(int64_t dq, int64_t q) {
  if (q <= 0 || dq <= 0) return 0;
  if (dq >= q) return kFogRatioOne;
  return static_cast<uint32_t>((static_cast<i128>(dq) << 24) / q);
}

uint32_t fog_exp2_neg(uint32_t x) {
  const uint32_t xi = x >> 16, j = (x >> 8) & 0xFFu, t = x & 0xFFu;
  const uint32_t m = kFogExp2Table[j] - (((kFogExp2Table[j] - kFogExp2Table[j + 1]) * t + 128u) >> 8);
  return xi >= 32 ? 0u : m >> xi;
}

uint32_t fog_f9(const FogCoeffs& c, int64_t v, int64_t q) {
  switch (c.func) {
    case FogFunc::Off:
      return 0;
    case FogFunc::Vertex:
      return fog_f9_vertex(v);
    case FogFunc::Linear:
      return fog_f9_of_ratio<FogFunc::Linear>(fog_ports(c), fog_ratio(v, q));
    case FogFunc::Step:
      return fog_f9_of_ratio<FogFunc::Step>(fog_ports(c), fog_ratio(v, q));
    case FogFunc::Exp:
      return fog_f9_of_ratio<FogFunc::Exp>(fog_ports(c), fog_ratio(v, q));
    case FogFunc::Exp2:
      return fog_f9_of_ratio<FogFunc::Exp2>(fog_ports(c), fog_ratio(v, q));
  }
  return 0;
}

void FogUnitCore::process_span(const FogSpan& s, uint16_t* f9, FogSpanResult& r) {
  r = FogSpanResult{};
  int64_t v = s.v, q = s.q;
  for (uint32_t i = 0; i < s.count; ++i, v += s.dv, q += s.dq) f9[i] = static_cast<uint16_t>(fog_f9(s.c, v, q));
}

}  // namespace rg1::core
