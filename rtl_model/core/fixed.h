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

// floor(n / d) and its remainder for one divisor d > 0 and several n (a triangle's planes share
// its area, a walker edge's two quotients its slope): the 64-bit divide is not pipelined, these
// products are. The quotient is estimated in binary64 and corrected exactly from the remainder.
// Why one correction step suffices: fl(fl(n) · fl(1/fl(d))) is within 4·2^-53 (plus terms of
// order 2^-106) of n / d relative, so the truncated estimate q0 is within 2^-50.9·|n/d| + 1 of it.
// When |q0| <= 2^50 (hence |n/d| < 2^50 + 2), r0 = n - q0·d lies in (-2d, 2d): two steps up and
// one down make it [0, d). Otherwise (or |n| >= 2^62, d >= 2^61) the plain division answers.
// No product overflows: |q0·d| <= |n| + |r0| < 2^62 + 2^62.
class FloorDivider {
 public:
  explicit FloorDivider(int64_t d) : d_(d), inv_(1.0 / static_cast<double>(d)), fast_(d < (int64_t{1} << 61)) {}
  int64_t divisor() const { return d_; }
  int64_t div(int64_t n, int64_t& r) const {
    constexpr int64_t kN = int64_t{1} << 62, kQ = int64_t{1} << 50;
    if (fast_ && n > -kN && n < kN) {
      int64_t q = static_cast<int64_t>(static_cast<double>(n) * inv_);
      if (q >= -kQ && q <= kQ) {
        r = n - q * d_;
        int64_t m = r >> 63;  // -1 while r < 0
        q += m;
        r += d_ & m;
        m = r >> 63;
        q += m;
        r += d_ & m;
        m = (d_ - 1 - r) >> 63;  // -1 when r >= d
        q -= m;
        r -= d_ & m;
        return q;
      }
    }
    const int64_t q = floor_div<int64_t>(n, d_);
    r = n - q * d_;
    return q;
  }
  int64_t floor(int64_t n) const {
    int64_t r;
    return div(n, r);
  }

 private:
  int64_t d_;
  double inv_;
  bool fast_;
};

// round_div<i128>(n, d) for several n over one d > 0: floor((2n + d) / 2d) through a FloorDivider
// of 2d when |n| < 2^60 and d < 2^59, else round_div_i128 (the same quotient either way).
class RoundDivider {
 public:
  explicit RoundDivider(int64_t d) : d_(d), fast_(d < (int64_t{1} << 59)), div2_(fast_ ? 2 * d : 1) {}
  i128 operator()(i128 n) const {
    constexpr int64_t kN = int64_t{1} << 60;
    if (fast_ && n > -kN && n < kN) return div2_.floor(2 * static_cast<int64_t>(n) + d_);
    return round_div_i128(n, d_);
  }

 private:
  int64_t d_;
  bool fast_;
  FloorDivider div2_;
};

}  // namespace rg1::core
