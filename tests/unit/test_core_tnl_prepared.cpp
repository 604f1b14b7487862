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
#include "tests/common/tnl_gen.h"

using namespace rg1::core;

namespace {

using rg1::test::TnlGen;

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
  TnlGen g(0x71e);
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
