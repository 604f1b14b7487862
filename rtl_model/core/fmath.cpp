#include "rtl_model/core/fmath.h"

#include "rtl_model/core/fmath_lanes.h"

namespace rg1::core {

namespace {

// The bodies, inlined into pow_core: once pow_core4 called pow_core for its special lanes, the
// compiler stopped inlining exp2_core into pow_core (a call per scalar pow, 1.7 % of the bunny).
[[gnu::always_inline]] inline float log2_body(float x) {
  if (!(x > 0.0f)) return x == 0.0f ? -u2f(0x7F800000u) : u2f(0x7FC00000u);
  if (!is_finite(x)) return x;
  uint32_t bits = f2u(x);
  int32_t e = 0;
  if ((bits & 0x7F800000u) == 0) {  // denormal: normalise by 2^23 first
    bits = f2u(x * 8388608.0f);
    e = -23;
  }
  e += static_cast<int32_t>((bits >> 23) & 0xFFu) - 127;
  float m = u2f((bits & 0x007FFFFFu) | 0x3F800000u);  // [1, 2)
  // Centre the mantissa on 1, in [sqrt(1/2), sqrt(2)), so the series argument stays small.
  if (m > 1.41421356f) {
    m = m * 0.5f;
    e += 1;
  }
  // log2(m) = 2/ln(2) * atanh(t), t = (m - 1) / (m + 1), |t| <= 0.1716: five odd terms leave
  // a truncation error below 2^-29 relative.
  const float t = (m - 1.0f) / (m + 1.0f);
  const float t2 = t * t;
  float s = 1.0f / 9.0f;
  s = s * t2 + 1.0f / 7.0f;
  s = s * t2 + 1.0f / 5.0f;
  s = s * t2 + 1.0f / 3.0f;
  s = s * t2 + 1.0f;
  const float log2m = (t * s) * 2.88539008f;  // 2 / ln 2
  return static_cast<float>(e) + log2m;
}

[[gnu::always_inline]] inline float exp2_body(float x) {
  if (x != x) return x;
  if (x >= 128.0f) return u2f(0x7F800000u);
  if (x < -150.0f) return 0.0f;
  // x = n + f with n an integer and |f| <= 1/2; 2^f by its Taylor series in f*ln2 to degree 7
  // (truncation below 2^-27 relative for |f*ln2| <= 0.347).
  const int32_t n = floor_to_i32(x + 0.5f);  // x + 0.5 in [-149.5, 128.5)
  const float nf = static_cast<float>(n);
  const float f = x - nf;
  const float y = f * 0.693147181f;
  float p = 1.0f / 5040.0f;
  p = p * y + 1.0f / 720.0f;
  p = p * y + 1.0f / 120.0f;
  p = p * y + 1.0f / 24.0f;
  p = p * y + 1.0f / 6.0f;
  p = p * y + 0.5f;
  p = p * y + 1.0f;
  p = p * y + 1.0f;
  // Scale by 2^n in two steps so that results in the denormal range are reached exactly as
  // one multiplication by a power of two would round them.
  if (n > 127) return p * u2f(0x7F000000u) * u2f(static_cast<uint32_t>(n - 127 + 127) << 23);
  if (n < -126) return p * u2f(0x00800000u) * u2f(static_cast<uint32_t>(n + 126 + 127) << 23);
  return p * u2f(static_cast<uint32_t>(n + 127) << 23);
}

}  // namespace

float log2_core(float x) { return log2_body(x); }
float exp2_core(float x) { return exp2_body(x); }

float pow_core(float x, float y) {
  if (y == 0.0f) return 1.0f;
  if (!(x > 0.0f)) return 0.0f;
  if (y != y) return 0.0f;
  if (x == 1.0f) return 1.0f;
  return exp2_body(y * log2_body(x));
}

void pow_core4(const float x[4], const float y[4], float out[4]) {
  _mm_storeu_ps(out, lanes::pow(_mm_loadu_ps(x), _mm_loadu_ps(y)));
}

float exp_core(float x) { return exp2_core(x * 1.44269504f); }

}  // namespace rg1::core
