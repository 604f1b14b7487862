// Integer helpers shared by setup and the interpolator: saturating float-to-int conversion and
// floor / rounding divisions (C++ '/' truncates towards zero, the hardware's dividers do not).
#pragma once

#include <cstdint>

#include "rtl_model/core/fmath.h"

namespace rg1::core {

__extension__ typedef __int128 i128;  // GCC and Clang; setup products need 80 bits

// floor(x) as int32, saturating; NaN gives 0 (docs/arithmetic.md, Setup: snap).
inline int32_t floor_to_i32_sat(float x) {
  if (!(x == x)) return 0;
  if (x >= 2147483520.0f) return INT32_MAX;  // largest float below 2^31
  if (x <= -2147483648.0f) return INT32_MIN;
  return floor_to_i32(x);
}

template <typename T>
inline T floor_div(T n, T d) {  // d > 0
  T q = n / d;
  if ((n % d) != 0 && n < 0) q -= 1;
  return q;
}
template <typename T>
inline T ceil_div(T n, T d) {  // d > 0
  return -floor_div<T>(-n, d);
}
// n / d rounded half up, d > 0.
template <typename T>
inline T round_div(T n, T d) {
  return floor_div<T>(2 * n + d, 2 * d);
}

// round_div<i128>(n, d) for setup's plane numerators, dividing in 64 bits when |n| and d are
// below 2^61: then 2n + d and 2d fit in int64 and both widths compute the same exact quotient.
// The 128-bit divide is a library call (__divmodti4) costing several times a 64-bit idiv.
inline i128 round_div_i128(i128 n, int64_t d) {  // d > 0
  constexpr int64_t kFast = int64_t{1} << 61;
  if (n > -kFast && n < kFast && d < kFast) return round_div<int64_t>(static_cast<int64_t>(n), d);
  return round_div<i128>(n, d);
}

}  // namespace rg1::core
