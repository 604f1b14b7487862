// transform_and_light4 (rtl_model/core/tnl_lanes.cpp) against the scalar definition,
// transform_and_light(TnlState), and the prepared scalar path: every attribute and the binary64
// clip position, bit for bit (a NaN matching any NaN, see same()), lane by lane. Random states mix every light kind, attenuation,
// range, spot axes and falloffs (zero and NaN among them), shininess from 0 past 128, zero
// specular colours, local and infinite viewers, lighting off, every fog mode, radial fog and
// random perspective projections; random vertices mix in the corners (zero and tiny normals,
// NaN and Inf positions and normals, w near 0, huge and denormal coordinates). RG1_TNL_LANES_VERTICES
// sets the number of random vertices (default 1000000).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "rtl_model/core/tnl.h"
#include "tests/common/tnl_gen.h"

using namespace rg1::core;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

int vertices_from_env(int fallback) {
  const char* v = std::getenv("RG1_TNL_LANES_VERTICES");
  return v ? std::max(4, std::atoi(v)) : fallback;
}

using rg1::test::TnlGen;

// Bit for bit, except that any NaN matches any NaN: which operand's payload and sign a binary
// operation on two NaNs passes on is the compiler's choice of operand order (x86 returns the first
// source), not the arithmetic's, and no consumer of a vertex tells NaNs apart (a NaN clip
// coordinate drops the triangle, colours and fog clamp NaN to 0, setup quantises NaN to 0).
template <class F>
bool same(F a, F b) {
  if (a != a && b != b) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The lanes against both scalar paths; returns false on the first mismatch (reported).
::testing::AssertionResult check(const TnlState& s, const VertexIn in[4]) {
  const TnlLighting lit = prepare_lighting(s);
  ClipVertex lanes[4];
  transform_and_light4(s, lit, in, lanes);
  for (int i = 0; i < 4; ++i) {
    const ClipVertex def = transform_and_light(s, in[i]), prep = transform_and_light(s, lit, in[i]);
    for (const ClipVertex* ref : {&def, &prep}) {
      for (int j = 0; j < kAttrCount; ++j)
        if (!same(lanes[i].a[j], ref->a[j]))
          return ::testing::AssertionFailure()
                 << "lane " << i << " attribute " << j << ": " << lanes[i].a[j] << " vs " << ref->a[j] << " (position "
                 << in[i].position.x << " " << in[i].position.y << " " << in[i].position.z << ", normal " << in[i].normal.x
                 << " " << in[i].normal.y << " " << in[i].normal.z << ")";
      for (int j = 0; j < 4; ++j)
        if (!same(lanes[i].clip[j], ref->clip[j]))
          return ::testing::AssertionFailure() << "lane " << i << " clip " << j << ": " << lanes[i].clip[j] << " vs "
                                               << ref->clip[j];
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(Tnl, LanesMatchTheDefinition) {
  const int vertices = vertices_from_env(1000000);
  TnlGen g(0x1a4e5);
  int done = 0, lit_states = 0, fogged = 0;
  for (int c = 0; done < vertices; ++c) {
    const TnlState s = g.state();
    lit_states += s.lighting;
    fogged += s.fog != FogKind::Off;
    for (int k = 0; k < 8 && done < vertices; ++k, done += 4) {
      VertexIn in[4];
      for (VertexIn& v : in) v = g.vertex(s);
      ASSERT_TRUE(check(s, in)) << "state " << c << " group " << k;
    }
  }
  EXPECT_GT(lit_states, 0);
  EXPECT_GT(fogged, 0);
}

// Fixed states, one per path (each light kind alone and all together, lighting off, each fog
// mode, radial fog, linear fog with start = end, the infinite viewer, shininess 0 and 200, a
// spot of zero axis, falloff 0), with every corner in every lane beside ordinary vertices.
TEST(Tnl, LanesMatchTheDefinitionAtTheCorners) {
  std::vector<TnlState> states;
  TnlGen g(0xc0de);
  for (int kind = 0; kind < 3; ++kind)
    for (int variant = 0; variant < 6; ++variant) {
      TnlState s;
      s.modelview.m[11] = -5.0f;
      s.projection.m[10] = -1.02f;
      s.projection.m[11] = -0.2f;
      s.projection.m[14] = -1.0f;
      s.projection.m[15] = 0.0f;
      s.diffuse = {0.8f, 0.6f, 0.4f};
      s.specular = {0.5f, 0.5f, 0.5f};
      s.ambient = {0.1f, 0.1f, 0.1f};
      s.global_ambient = {0.2f, 0.2f, 0.2f};
      s.shininess = variant == 1 ? 0.0f : variant == 2 ? 200.0f : 32.0f;
      s.local_viewer = variant != 3;
      s.spec_needs_ndotl = variant != 4;
      s.lighting = variant != 5;
      s.light_mask = kind == 2 ? 0xFFu : 1u;
      for (LightState& l : s.lights) {
        l.kind = static_cast<LightKind>(kind == 2 ? g.u(3) : kind);
        l.position = {1, 2, -3};
        l.direction = variant == 3 && kind == 1 ? V3{} : V3{0.2f, -0.3f, -1.0f};
        l.diffuse = {1, 1, 1};
        l.specular = {1, 1, 1};
        l.att1 = 0.1f;
        l.att2 = 0.01f;
        l.range = variant == 4 ? 3.0f : 1e30f;
        l.falloff = variant == 2 ? 0.0f : 8.0f;
      }
      if (kind == 1)
        for (LightState& l : s.lights) l.kind = variant % 2 ? LightKind::Spot : LightKind::Point;
      s.fog = static_cast<FogKind>(variant % 4);
      s.fog_radial = variant >= 3;
      s.fog_start = 1.0f;
      s.fog_end = variant == 1 ? 1.0f : 10.0f;
      s.fog_density = 0.3f;
      states.push_back(s);
    }
  const float specials[] = {0.0f, -0.0f, kNaN, -kNaN, kInf, -kInf, 1e-45f, -1e-40f, 1.17549435e-38f, 3.4028235e38f,
                            -3.4028235e38f, 1e30f, 1e20f, 1e-20f, 5.0f, 4.999999f, 1.0f};
  const size_t ns = sizeof specials / sizeof specials[0];
  for (size_t si = 0; si < states.size(); ++si) {
    const TnlState& s = states[si];
    for (size_t a = 0; a < ns; ++a)
      for (size_t b = 0; b < ns; ++b)
        for (int lane = 0; lane < 4; ++lane)
          for (int which = 0; which < 4; ++which) {
            VertexIn in[4];
            for (VertexIn& v : in) v = {{g.uf(-1, 1), g.uf(-1, 1), g.uf(-1, 1)}, {g.uf(-1, 1), g.uf(-1, 1), g.uf(-1, 1)}};
            VertexIn& v = in[lane];
            switch (which) {
              case 0: v.position = {specials[a], specials[b], 0.5f}; break;
              case 1: v.position = {0.25f, specials[a], specials[b]}; break;
              case 2: v.normal = {specials[a], specials[b], 0.0f}; break;
              default: v.normal = {specials[a], specials[a], specials[b]}; v.position = {specials[b], 0.0f, specials[a]}; break;
            }
            ASSERT_TRUE(check(s, in)) << "state " << si << " specials " << a << " " << b << " lane " << lane << " which "
                                      << which;
          }
  }
}
