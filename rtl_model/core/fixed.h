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

// floor(n / d) for many numerators n over one divisor d, 0 < d < 2^62, |n| < 2^62: setup
// divides every plane's gradients and the walker every plane's origin by the same area, and a
// hardware divide costs several times the multiply that replaces it here (Granlund and
// Montgomery's round-up method). With 2^(L-1) < d <= 2^L, k = 62 + L and m = ceil(2^k / d)
// (so m <= 2^63 and e = m*d - 2^k < d), every 0 <= u < 2^62 has u*e < 2^62 * d <= 2^k, so
// u*m / 2^k = u/d + u*e / (d * 2^k) stays below the next multiple of 1/d: floor(u*m / 2^k) =
// floor(u / d), and u*m < 2^125. A negative n takes u = ~n = -n - 1 >= 0, since
// floor(n / d) = -(floor(u / d) + 1) = ~floor(u / d). Exact: the tests hold it to floor_div.
class SharedDivisor {
  __extension__ typedef unsigned __int128 u128;

 public:
  static constexpr int kNumBits = 62;  // |n| < 2^62 for floor()
  explicit SharedDivisor(int64_t d) {  // 0 < d < 2^62
    const int L = 64 - __builtin_clzll(static_cast<uint64_t>(d - 1) | 1) - (d == 1 ? 1 : 0);  // 2^(L-1) < d <= 2^L
    k_ = kNumBits + L;
    // m = floor((2^k - 1) / d) + 1; 2^k - 1 has the high word 2^(k-64) - 1 < d (when k >= 64),
    // so the quotient fits 64 bits and one 128 / 64 divide gives it.
    const uint64_t hi = k_ >= 64 ? (uint64_t{1} << (k_ - 64)) - 1 : 0;
    const uint64_t lo = k_ >= 64 ? ~uint64_t{0} : (uint64_t{1} << k_) - 1;
    m_ = div128_by64(hi, lo, static_cast<uint64_t>(d)) + 1;
  }
  int64_t floor(int64_t n) const {  // |n| < 2^62
    const int64_t s = n >> 63;  // 0 or -1
    const uint64_t u = static_cast<uint64_t>(n ^ s);
    const uint64_t q = static_cast<uint64_t>((static_cast<u128>(u) * m_) >> k_);
    return static_cast<int64_t>(q) ^ s;
  }

 private:
  // floor((hi * 2^64 + lo) / d) for hi < d, where the quotient fits 64 bits.
  static uint64_t div128_by64(uint64_t hi, uint64_t lo, uint64_t d) {
#if defined(__x86_64__)
    uint64_t q, r;
    __asm__("divq %4" : "=a"(q), "=d"(r) : "a"(lo), "d"(hi), "rm"(d) : "cc");
    return q;
#else
    return static_cast<uint64_t>(((static_cast<u128>(hi) << 64) | lo) / d);
#endif
  }
  uint64_t m_ = 0;
  int k_ = 0;
};

}  // namespace rg1::core
