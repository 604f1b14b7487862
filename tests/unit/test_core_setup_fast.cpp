// Setup's shortcuts against the general arithmetic they replace: the 64-bit path of
// round_div_i128 against round_div<i128> on random and boundary operands, and the planes of
// constant attributes (flat shading) against the general plane sums. RG1_SETUP_FAST_CASES sets
// the random count (default 200000; the full check is RG1_SETUP_FAST_CASES=20000000).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "rtl_model/core/fixed.h"
#include "rtl_model/core/setup.h"

using namespace rg1::core;

namespace {

int cases_from_env(int fallback) {
  const char* v = std::getenv("RG1_SETUP_FAST_CASES");
  return v ? std::max(1, std::atoi(v)) : fallback;
}

void expect_round_div(i128 n, int64_t d) {
  const i128 fast = round_div_i128(n, d), wide = round_div<i128>(n, d);
  ASSERT_TRUE(fast == wide) << "n = " << static_cast<double>(n) << " d = " << d;
}

}  // namespace

TEST(Setup, RoundDivFastPathMatches128Bit) {
  const int64_t kFast = int64_t{1} << 61;
  // Boundaries: both sides of the fast-path limits, zero, exact halves, the divisor's extremes.
  const i128 ns[] = {0, 1, -1, 2, -2, 3, -3, kFast - 1, -(kFast - 1), kFast, -kFast, kFast + 1, -kFast - 1,
                     (i128{1} << 62), -(i128{1} << 62), (i128{1} << 100) + 12345, -(i128{1} << 100) - 7,
                     INT64_MAX, INT64_MIN};
  const int64_t ds[] = {1, 2, 3, 7, 1000, kFast - 1, kFast, kFast + 1, INT64_MAX / 2};
  for (i128 n : ns)
    for (int64_t d : ds) {
      expect_round_div(n, d);
      if (HasFatalFailure()) return;
    }
  for (int64_t d : {2, 6, 1000, 123456}) {  // n at every half: ties round up
    for (int64_t k = -5; k <= 5; ++k) {
      expect_round_div(i128{k} * d + d / 2, d);
      expect_round_div(i128{k} * d + d / 2 - 1, d);
      expect_round_div(i128{k} * d - d / 2, d);
    }
  }
  std::mt19937_64 rng(0xd1f);
  const int cases = cases_from_env(200000);
  for (int c = 0; c < cases; ++c) {
    // Magnitudes spread over every width up to 2^100, divisors up to 2^63.
    const int nbits = static_cast<int>(rng() % 101), dbits = 1 + static_cast<int>(rng() % 63);
    i128 n = (static_cast<i128>(rng()) << 64 | rng()) & ((i128{1} << nbits) - 1);
    if (rng() & 1) n = -n;
    int64_t d = static_cast<int64_t>(rng() & ((uint64_t{1} << dbits) - 1));
    if (d <= 0) d = 1;
    expect_round_div(n, d);
    if (HasFatalFailure()) return;
  }
}

TEST(Setup, ConstantPlanesEqualTheGeneralSums) {
  // Flat-shaded triangles through setup_fixed(): the colour planes are built from one value. Their nx, ny, nc must be
  // the sums a general plane gets, and the plane must hold the value at every sample.
  std::mt19937_64 rng(0xf1a7);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f), col(-0.1f, 1.1f), wd(0.5f, 3.0f);
  SetupState s;
  s.cull = CullFace::None;
  s.flat = true;
  int checked = 0;
  const int cases = cases_from_env(200000) / 50;
  for (int c = 0; c < cases; ++c) {
    ClipVertex v[3];
    for (ClipVertex& x : v) {
      const float w = wd(rng);
      x.a[kX] = pos(rng) * w;
      x.a[kY] = pos(rng) * w;
      x.a[kZ] = 0.5f * w;
      x.a[kW] = w;
      for (int k = kR; k <= kB; ++k) x.a[k] = col(rng);
    }
    // setup_fixed(), the RTL's contract, builds them; setup_triangle() builds none
    // (Setup.FlatShadingBuildsNoColourPlanes).
    SetupInput in;
    setup_input(s, v[0], v[1], v[2], &v[0].a[kR], in);
    Triangle t;
    if (setup_fixed(s, in, t) != SetupOutcome::Ok) continue;
    ASSERT_EQ(t.plane_first, 0);
    const int opp[3] = {1, 2, 0};
    for (int p = kPlaneR; p <= kPlaneB; ++p) {
      // The flat colour in 8.8 (docs/arithmetic.md, Setup: attributes): first vertex, clamped.
      const float c01 = std::min(std::max(v[0].a[kR + p - kPlaneR], 0.0f), 1.0f);
      const int64_t val = static_cast<int64_t>(std::floor(c01 * 65280.0f + 0.5f));
      i128 nx = 0, ny = 0, nc = 0;
      for (int i = 0; i < 3; ++i) {
        nx += static_cast<i128>(val) * t.A[opp[i]];
        ny += static_cast<i128>(val) * t.B[opp[i]];
        nc += static_cast<i128>(val) * t.C[opp[i]];
      }
      ASSERT_TRUE(t.plane[p].nx == nx && t.plane[p].ny == ny && t.plane[p].nc == nc) << c;
      ASSERT_EQ(t.plane[p].dx, 0);
      ASSERT_EQ(t.plane[p].dy, 0);
      ASSERT_EQ(plane_at(t, p, t.bbox.x1 - 1, t.bbox.y1 - 1, 3, 13), val << kPlaneExtraBits) << c;
    }
    ++checked;
  }
  EXPECT_GT(checked, cases / 4);
}
