// Small float32 vector helpers for the T&L unit with a fixed evaluation order: a dot product
// is (x*x' + y*y') + z*z', as the hardware's adder tree sums it. GLM's order is not part of
// its contract, so the cores do not use it.
#pragma once

#include "rtl_model/core/fmath.h"

namespace rg1::core {

struct V3 {
  float x = 0, y = 0, z = 0;
};

inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline V3 operator*(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(V3 a, V3 b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }

// Unit vector, or (0,0,0) when the length is 0, NaN or Inf (docs/arithmetic.md, normalize).
inline V3 normalize(V3 v) {
  const float len2 = dot(v, v);
  if (!(len2 > 0.0f) || !is_finite(len2)) return {};
  return v * rsqrt(len2);
}

// Row-major 4x4 and 3x3 matrices as the registers hold them.
struct M4 {
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};
struct M3 {
  float m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
};

struct V4 {
  float x = 0, y = 0, z = 0, w = 0;
};

inline V4 mul(const M4& a, V4 v) {
  const float* m = a.m;
  return {((m[0] * v.x + m[1] * v.y) + m[2] * v.z) + m[3] * v.w,
          ((m[4] * v.x + m[5] * v.y) + m[6] * v.z) + m[7] * v.w,
          ((m[8] * v.x + m[9] * v.y) + m[10] * v.z) + m[11] * v.w,
          ((m[12] * v.x + m[13] * v.y) + m[14] * v.z) + m[15] * v.w};
}
inline V3 mul(const M3& a, V3 v) {
  const float* m = a.m;
  return {(m[0] * v.x + m[1] * v.y) + m[2] * v.z, (m[3] * v.x + m[4] * v.y) + m[5] * v.z,
          (m[6] * v.x + m[7] * v.y) + m[8] * v.z};
}

}  // namespace rg1::core
