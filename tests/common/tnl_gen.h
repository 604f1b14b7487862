// Random T&L states and vertices for the tests that hold one T&L path to another
// (tests/unit/test_core_tnl_lanes.cpp, tests/unit/test_core_tnl_prepared.cpp): every light kind,
// attenuation, range and falloff, perspective and affine projections, lighting and fog on and
// off, and now and then a special value (zero, signed zero, a denormal, a huge value, inf, NaN)
// in any field; vertices with zero and denormal normals, on the eye plane, at a light, huge.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "rtl_model/core/tnl.h"

namespace rg1::test {

using core::FogKind;
using core::LightKind;
using core::LightState;
using core::M4;
using core::TnlState;
using core::V3;
using core::VertexIn;

struct TnlGen {
  std::mt19937_64 rng;
  explicit TnlGen(uint64_t seed) : rng(seed) {}
  uint32_t u(uint32_t n) { return static_cast<uint32_t>(rng() % n); }
  float uf(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
  float value(float lo, float hi) {
    static const float special[] = {0.0f, -0.0f, 1.0f, 127.9f, 128.0f, 1e30f, -1.0f, 1e-40f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(), 300.0f};
    if (u(12) == 0) return special[u(sizeof special / sizeof special[0])];
    return uf(lo, hi);
  }
  V3 v3(float lo, float hi) { return {value(lo, hi), value(lo, hi), value(lo, hi)}; }
  V3 colour() { return u(4) == 0 ? V3{} : V3{uf(0, 1), uf(0, 1), uf(0, 1)}; }

  TnlState state() {
    TnlState s;
    for (int i = 0; i < 16; ++i) s.modelview.m[i] = (i % 5 == 0 ? 1.0f : 0.0f) + uf(-0.3f, 0.3f);
    if (u(2) == 0) s.modelview.m[11] = uf(-8.0f, -2.0f);  // the object in front of the eye
    if (u(3) != 0) {  // a perspective projection (GL's frustum), else a perturbed identity
      const float n = uf(0.01f, 1.0f), f = n * uf(2.0f, 1e4f), a = uf(0.5f, 2.0f);
      M4 p;
      for (float& x : p.m) x = 0.0f;
      p.m[0] = a;
      p.m[5] = a * uf(0.8f, 1.2f);
      p.m[10] = (f + n) / (n - f);
      p.m[11] = 2.0f * f * n / (n - f);
      p.m[14] = -1.0f;
      s.projection = p;
    } else {
      for (int i = 0; i < 16; ++i) s.projection.m[i] = (i % 5 == 0 ? 1.0f : 0.0f) + uf(-0.3f, 0.3f);
    }
    for (int i = 0; i < 9; ++i) s.normal_matrix.m[i] = (i % 4 == 0 ? 1.0f : 0.0f) + uf(-0.3f, 0.3f);
    s.global_ambient = colour();
    s.emissive = colour();
    s.ambient = colour();
    s.diffuse = u(8) == 0 ? v3(-1, 1) : colour();
    s.specular = u(16) == 0 ? v3(-1, 2) : colour();
    s.shininess = value(0, 200);
    s.lighting = u(10) != 0;
    s.spec_needs_ndotl = u(2) != 0;
    s.local_viewer = u(2) != 0;
    s.light_mask = u(3) == 0 ? u(256) : (1u << u(8)) | (1u << u(8));
    for (LightState& l : s.lights) {
      l.kind = static_cast<LightKind>(u(3));
      l.position = u(10) == 0 ? V3{} : v3(-4, 4);
      l.direction = u(10) == 0 ? V3{} : v3(-1, 1);
      l.diffuse = colour();
      l.specular = colour();
      l.att0 = value(0, 2);
      l.att1 = value(-0.1f, 1);
      l.att2 = value(-0.1f, 1);
      l.range = u(4) == 0 ? value(0, 5) : 1e30f;
      l.falloff = u(6) == 0 ? 0.0f : value(0, 64);
    }
    s.fog = static_cast<FogKind>(u(4));
    s.fog_radial = u(2) != 0;
    s.fog_start = value(-1, 5);
    s.fog_end = u(8) == 0 ? s.fog_start : value(0, 20);
    s.fog_density = u(8) == 0 ? value(-1, 1) : uf(0, 2);
    return s;
  }

  float corner() {
    static const float c[] = {0.0f, -0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 1e-40f, -1e-45f, 1.17549435e-38f, 3.4e38f, -3.4e38f,
                              1e30f, -1e20f, 1e-20f, 65504.0f, 1e7f};
    return c[u(sizeof c / sizeof c[0])];
  }
  VertexIn vertex(const TnlState& s) {
    VertexIn v;
    v.position = g3(-3, 3);
    v.normal = g3(-1, 1);
    switch (u(24)) {
      case 0: v.normal = {}; break;
      case 1: v.normal = {1e-22f, 3e-23f, 0.0f}; break;  // v·v a denormal
      case 2: v.normal = {corner(), uf(-1, 1), corner()}; break;
      case 3: v.position = {corner(), uf(-3, 3), uf(-3, 3)}; break;
      case 4: v.position = {corner(), corner(), corner()}; break;
      case 5: {  // on the eye plane: w near 0 for a perspective projection (eye z = m8 x + m9 y + m10 z + m11)
        const float* m = s.modelview.m;
        const float x = uf(-2, 2), y = uf(-2, 2);
        const float z = m[10] != 0.0f ? -(m[8] * x + m[9] * y + m[11]) / m[10] : 0.0f;
        v.position = {x, y, u(2) ? z : std::nextafter(z, std::numeric_limits<float>::infinity())};
        break;
      }
      case 6: v.position = {uf(-1e-38f, 1e-38f), 1e-41f, -1e-44f}; break;
      case 7: v.position = {uf(-1e6f, 1e6f), uf(-1e6f, 1e6f), uf(-1e7f, 1e7f)}; break;
      case 8: v.position = s.lights[u(8)].position; break;  // at a light
      default: break;
    }
    return v;
  }
  V3 g3(float lo, float hi) { return {uf(lo, hi), uf(lo, hi), uf(lo, hi)}; }
};

}  // namespace rg1::test
