// fmath's exp2 and pow on four independent binary32 lanes (SSE2, the x86-64 baseline): lane i is
// exp2_core(x[i]) or pow_core(x[i], y[i]) bit for bit. The straight path is the same binary32
// operations in the same order; a lane that meets a special case (see pow_core4 in fmath.h) takes
// the scalar function. Inline, for the T&L lanes (tnl_lanes.cpp) and pow_core4.
#pragma once

#include <emmintrin.h>

#include "rtl_model/core/fmath.h"

namespace rg1::core::lanes {

// exp2_core's polynomial and scale for lanes whose a lies in [-126.5, 127.5) (n = floor(a + 1/2)
// in [-126, 127]: one multiplication by 2^n); the mask of those lanes in `ok`.
[[gnu::always_inline]] inline __m128 exp2_straight(__m128 a, __m128& ok) {
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 ah = _mm_add_ps(a, _mm_set1_ps(0.5f));
  const __m128i ni = _mm_cvttps_epi32(ah);
  const __m128i n = _mm_add_epi32(ni, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(ni), ah)));  // floor_to_i32
  ok = _mm_and_ps(_mm_cmpge_ps(a, _mm_set1_ps(-126.5f)), _mm_cmplt_ps(a, _mm_set1_ps(127.5f)));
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
  return _mm_mul_ps(p, scale);
}

inline __m128 exp2(__m128 x) {
  __m128 ok;
  const __m128 r = exp2_straight(x, ok);  // a NaN x fails ok's comparisons
  const int lanes_ok = _mm_movemask_ps(ok);
  if (lanes_ok == 0xF) return r;
  alignas(16) float xs[4], out[4];
  _mm_store_ps(xs, x);
  _mm_store_ps(out, r);
  for (int i = 0; i < 4; ++i)
    if (!((lanes_ok >> i) & 1)) out[i] = exp2_core(xs[i]);
  return _mm_load_ps(out);
}

inline __m128 pow(__m128 vx, __m128 vy) {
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

  // exp2_core of y * log2 x (a NaN or out-of-range product fails exp2_straight's range test).
  __m128 range_ok;
  const __m128 r = exp2_straight(_mm_mul_ps(vy, lg), range_ok);
  ok = _mm_and_si128(ok, _mm_castps_si128(range_ok));
  const int lanes_ok = _mm_movemask_ps(_mm_castsi128_ps(ok));
  if (lanes_ok == 0xF) return r;
  alignas(16) float xs[4], ys[4], out[4];
  _mm_store_ps(xs, vx);
  _mm_store_ps(ys, vy);
  _mm_store_ps(out, r);
  for (int i = 0; i < 4; ++i)
    if (!((lanes_ok >> i) & 1)) out[i] = pow_core(xs[i], ys[i]);
  return _mm_load_ps(out);
}

}  // namespace rg1::core::lanes
