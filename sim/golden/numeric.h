// Small numeric rules of the arithmetic contract (docs/arithmetic.md), in double.
//
// Each helper is one row of the contract, so the rest of the golden model can read like the
// lecture's formulas while the corner cases (zero vectors, NaN, 0^0, ties) stay in one place.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace rg1::golden {

// The plane equations need 128-bit products: Z24 in 24.8 times an edge function exceeds 2^63.
__extension__ typedef __int128 i128;

// A vector whose squared length is 0, NaN or Inf has no direction: the contract's normalize
// turns it into (0,0,0), which lights as "no diffuse".
inline glm::dvec3 normalize_or_zero(const glm::dvec3& v) {
  const double len2 = glm::dot(v, v);
  if (!(len2 > 0.0) || !std::isfinite(len2)) return glm::dvec3(0.0);
  return v / std::sqrt(len2);
}

// The contract's pow: y == 0 gives 1 (so 0^0 = 1 and NaN^0 = 1), x <= 0 or NaN gives 0.
inline double pow_rule(double x, double y) {
  if (y == 0.0) return 1.0;
  if (!(x > 0.0)) return 0.0;
  return std::pow(x, y);
}

// max(x, 0) where NaN also gives 0: used for exponents (negative shininess and falloff are
// taken as 0) and for the NaN rule of the lighting result.
inline double max0(double x) { return x > 0.0 ? x : 0.0; }

// clamp to [0, 1], NaN to 0.
inline double clamp01(double x) { return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0; }

// floor(x + 0.5): the contract's "round" (round half up) for values already known to be in a
// range that fits (the callers clamp first).
inline int64_t round_half_up(double x) { return static_cast<int64_t>(std::floor(x + 0.5)); }

// floor(a / b) and ceil(a / b) for b > 0 (C++ division truncates towards zero).
inline int64_t floor_div(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
inline int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }

inline i128 floor_div128(i128 a, i128 b) {
  const i128 q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

}  // namespace rg1::golden
