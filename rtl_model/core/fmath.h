// The T&L unit's float32 function units: reciprocal, reciprocal square root, log2, exp2, pow.
//
// Each is a fixed sequence of IEEE binary32 operations (no libm, no fused multiply-add, see
// docs/arithmetic.md), so a result is the same bit pattern on every machine and an RTL twin
// can be checked against it bit for bit.
#pragma once

#include <cstdint>
#include <cstring>

namespace rg1::core {

inline uint32_t f2u(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
inline float u2f(uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
inline bool is_finite(float f) { return (f2u(f) & 0x7F800000u) != 0x7F800000u; }

// One correctly rounded IEEE division / square root each: exact by construction. Inline, since
// setup and T&L call them per vertex; sqrtf is an IEEE basic operation (correctly rounded), not a
// libm approximation, and the compiler emits sqrtss for it.
inline float rcp(float x) { return 1.0f / x; }
inline float rsqrt(float x) { return 1.0f / __builtin_sqrtf(x); }

// floor(x) for a binary32 x in (-2^31, 2^31), exactly: the conversion truncates, which is one too
// high for a negative non-integer. (float)i is exact: |i| < 2^24, or x is already an integer.
// Without SSE4.1 (the x86-64 baseline) the compiler makes floorf a libm call; this stays inline.
inline int32_t floor_to_i32(float x) {
  const int32_t i = static_cast<int32_t>(x);
  return i - (static_cast<float>(i) > x ? 1 : 0);
}

// log2 of x > 0 (denormals included); -inf for 0, NaN for x < 0 or NaN, +inf for +inf.
float log2_core(float x);
// 2^x; +inf above 128, 0 below -150, NaN for NaN.
float exp2_core(float x);
// x^y with the contract's special cases: y == 0 -> 1 (0^0 = 1, NaN^0 = 1); x <= 0 or NaN -> 0.
float pow_core(float x, float y);
// pow_core of four independent pairs, lane i = pow_core(x[i], y[i]) bit for bit: the same binary32
// operations in SSE2 lanes (the x86-64 baseline), and pow_core itself for a lane that meets a
// special case (y 0 or NaN, x not a positive normal finite number or 1, an exp2 argument whose
// scale leaves the normal range). Lights' pows are independent, and one lane step costs about
// one scalar pow (FMath.Pow4MatchesPowCore).
void pow_core4(const float x[4], const float y[4], float out[4]);
// e^x via exp2_core (fog).
float exp_core(float x);

// max(x, lo) and min(x, hi) in which a NaN x gives lo (resp. hi): the comparison is written so
// that NaN fails it, which is how a hardware comparator with "NaN compares false" behaves.
inline float max_nan_lo(float x, float lo) { return x > lo ? x : lo; }
inline float min_nan_hi(float x, float hi) { return x < hi ? x : hi; }
inline float clamp01(float x) { return min_nan_hi(max_nan_lo(x, 0.0f), 1.0f); }

}  // namespace rg1::core
