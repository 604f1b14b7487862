// The per-draw lighting constants (TnlLighting, rtl_model/core/tnl.h) against the definition,
// light_vertex(TnlState) and transform_and_light(TnlState): the same bits on random states and
// vertices, with the values that take the formula's special paths mixed in (zero, negative, NaN,
// infinite and huge exponents, zero specular colours that skip pow, zero spot axes, lights at
// the vertex, tiny attenuations). RG1_TNL_CASES sets the number of random states (default 3000).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include "rtl_model/core/tnl.h"

using namespace rg1::core;

namespace {

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(uint64_t seed) : rng(seed) {}
  uint32_t u(uint32_t n) { return static_cast<uint32_t>(rng() % n); }
  float uf(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
  // Mostly ordinary values, sometimes one of the special ones.
  float value(float lo, float hi) {
    static const float special[] = {0.0f, -0.0f, 1.0f, 127.9f, 128.0f, 1e30f, -1.0f, 1e-40f,
                                    std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()};
    if (u(12) == 0) return special[u(sizeof special / sizeof special[0])];
    return uf(lo, hi);
  }
  V3 v3(float lo, float hi) { return {value(lo, hi), value(lo, hi), value(lo, hi)}; }
  V3 colour() { return u(4) == 0 ? V3{} : V3{uf(0, 1), uf(0, 1), uf(0, 1)}; }  // zero: pow is skipped

  TnlState state() {
    TnlState s;
    for (int i = 0; i < 16; ++i) s.modelview.m[i] = (i % 5 == 0 ? 1.0f : 0.0f) + uf(-0.3f, 0.3f);
    for (int i = 0; i < 9; ++i) s.normal_matrix.m[i] = (i % 4 == 0 ? 1.0f : 0.0f) + uf(-0.3f, 0.3f);
    s.global_ambient = colour();
    s.emissive = colour();
    s.ambient = colour();
    s.diffuse = u(8) == 0 ? v3(-1, 1) : colour();
    s.specular = colour();
    s.shininess = value(0, 200);
    s.spec_needs_ndotl = u(2) != 0;
    s.local_viewer = u(2) != 0;
    s.light_mask = u(256);
    for (LightState& l : s.lights) {
      l.kind = static_cast<LightKind>(u(3));
      l.position = u(10) == 0 ? V3{} : v3(-4, 4);  // sometimes at a vertex near the origin
      l.direction = u(10) == 0 ? V3{} : v3(-1, 1);
      l.diffuse = colour();
      l.specular = colour();
      l.att0 = value(0, 2);
      l.att1 = value(-0.1f, 1);
      l.att2 = value(-0.1f, 1);
      l.range = u(4) == 0 ? value(0, 5) : 1e30f;
      l.falloff = value(0, 64);
    }
    return s;
  }
};

bool same(float a, float b) {
  uint32_t x, y;
  std::memcpy(&x, &a, 4);
  std::memcpy(&y, &b, 4);
  return x == y;
}

}  // namespace

TEST(Tnl, PreparedLightingMatchesTheDefinition) {
  const char* env = std::getenv("RG1_TNL_CASES");
  const int cases = env ? std::max(1, std::atoi(env)) : 3000;
  Gen g(0x71e);
  int skipped = 0;
  for (int c = 0; c < cases; ++c) {
    const TnlState s = g.state();
    const TnlLighting lit = prepare_lighting(s);
    for (int i = 0; i < lit.count; ++i) skipped += !lit.lights[static_cast<size_t>(i)].specular_on;
    for (int k = 0; k < 20; ++k) {
      VertexIn v;
      v.position = k == 0 ? V3{} : g.v3(-3, 3);
      v.normal = k == 1 ? V3{} : g.v3(-1, 1);
      const ClipVertex a = transform_and_light(s, v), b = transform_and_light(s, lit, v);
      for (int j = 0; j < kAttrCount; ++j)
        ASSERT_TRUE(same(a.a[j], b.a[j])) << "case " << c << " vertex " << k << " attribute " << j << ": " << a.a[j]
                                          << " vs " << b.a[j];
      const V3 p = g.v3(-3, 3), n = normalize(k == 2 ? V3{1e-22f, 3e-23f, 0.0f} : g.v3(-1, 1));
      const V3 la = light_vertex(s, p, n), lb = light_vertex(lit, p, n);
      ASSERT_TRUE(same(la.x, lb.x) && same(la.y, lb.y) && same(la.z, lb.z)) << "case " << c << " vertex " << k;
    }
  }
  EXPECT_GT(skipped, cases / 4);  // the pow-skipping path was taken often
}
