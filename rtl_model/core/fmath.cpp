#include "rtl_model/core/fmath.h"

#include <emmintrin.h>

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
  const __m128 vx = _mm_loadu_ps(x), vy = _mm_loadu_ps(y);
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128i bits = _mm_castps_si128(vx);
  const __m128i expo = _mm_and_si128(_mm_srli_epi32(bits, 23), _mm_set1_epi32(0xFF));
  // Lanes log2_core's and exp2_core's straight path takes: y neither 0 nor NaN, x positive,
  // normal, finite and not 1 (x > 0 leaves the sign bit clear, so expo is the whole exponent).
  __m128i ok = _mm_castps_si128(_mm_and_ps(_mm_cmpneq_ps(vy, _mm_setzero_ps()), _mm_cmpord_ps(vy, vy)));
  ok = _mm_and_si128(ok, _mm_castps_si128(_mm_and_ps(_mm_cmpgt_ps(vx, _mm_setzero_ps()), _mm_cmpneq_ps(vx, one))));
  ok = _mm_andnot_si128(_mm_cmpeq_epi32(expo, _mm_setzero_si128()), ok);
  ok = _mm_andnot_si128(_mm_cmpeq_epi32(expo, _mm_set1_epi32(0xFF)), ok);

  // log2_core
  __m128i e = _mm_sub_epi32(expo, _mm_set1_epi32(127));
  __m128 m = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x007FFFFF)), _mm_set1_epi32(0x3F800000)));
  const __m128 big = _mm_cmpgt_ps(m, _mm_set1_ps(1.41421356f));
  m = _mm_or_ps(_mm_and_ps(big, _mm_mul_ps(m, _mm_set1_ps(0.5f))), _mm_andnot_ps(big, m));
  e = _mm_sub_epi32(e, _mm_castps_si128(big));  // the mask is -1 where m was halved
  const __m128 t = _mm_div_ps(_mm_sub_ps(m, one), _mm_add_ps(m, one));
  const __m128 t2 = _mm_mul_ps(t, t);
  __m128 s = _mm_set1_ps(1.0f / 9.0f);
  s = _mm_add_ps(_mm_mul_ps(s, t2), _mm_set1_ps(1.0f / 7.0f));
  s = _mm_add_ps(_mm_mul_ps(s, t2), _mm_set1_ps(1.0f / 5.0f));
  s = _mm_add_ps(_mm_mul_ps(s, t2), _mm_set1_ps(1.0f / 3.0f));
  s = _mm_add_ps(_mm_mul_ps(s, t2), one);
  const __m128 log2m = _mm_mul_ps(_mm_mul_ps(t, s), _mm_set1_ps(2.88539008f));
  const __m128 lg = _mm_add_ps(_mm_cvtepi32_ps(e), log2m);

  // exp2_core of y * log2 x, for lanes whose n = floor(a + 1/2) lies in [-126, 127]: there the
  // scale is one multiplication by 2^n (a NaN or out-of-range a fails the range test below).
  const __m128 a = _mm_mul_ps(vy, lg);
  const __m128 ah = _mm_add_ps(a, _mm_set1_ps(0.5f));
  const __m128i ni = _mm_cvttps_epi32(ah);
  const __m128i n = _mm_add_epi32(ni, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(ni), ah)));  // floor_to_i32
  ok = _mm_and_si128(ok, _mm_castps_si128(_mm_and_ps(_mm_cmpge_ps(a, _mm_set1_ps(-126.5f)),
                                                     _mm_cmplt_ps(a, _mm_set1_ps(127.5f)))));
  const __m128 f = _mm_sub_ps(a, _mm_cvtepi32_ps(n));
  const __m128 yl = _mm_mul_ps(f, _mm_set1_ps(0.693147181f));
  __m128 p = _mm_set1_ps(1.0f / 5040.0f);
  p = _mm_add_ps(_mm_mul_ps(p, yl), _mm_set1_ps(1.0f / 720.0f));
  p = _mm_add_ps(_mm_mul_ps(p, yl), _mm_set1_ps(1.0f / 120.0f));
  p = _mm_add_ps(_mm_mul_ps(p, yl), _mm_set1_ps(1.0f / 24.0f));
  p = _mm_add_ps(_mm_mul_ps(p, yl), _mm_set1_ps(1.0f / 6.0f));
  p = _mm_add_ps(_mm_mul_ps(p, yl), _mm_set1_ps(0.5f));
  p = _mm_add_ps(_mm_mul_ps(p, yl), one);
  p = _mm_add_ps(_mm_mul_ps(p, yl), one);
  const __m128 scale = _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(n, _mm_set1_epi32(127)), 23));
  _mm_storeu_ps(out, _mm_mul_ps(p, scale));

  const int lanes_ok = _mm_movemask_ps(_mm_castsi128_ps(ok));
  if (lanes_ok != 0xF) {
    for (int i = 0; i < 4; ++i) {
      if (!((lanes_ok >> i) & 1)) out[i] = pow_core(x[i], y[i]);
    }
  }
}

float exp_core(float x) { return exp2_core(x * 1.44269504f); }

}  // namespace rg1::core
