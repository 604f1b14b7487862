// Setup and Interp: snapping, culling, the top-left rule and the plane equations, on directed
// and random triangles, checked against brute-force evaluations written independently here.
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rtl_model/core/raster.h"
#include "rtl_model/core/setup.h"

using namespace rg1::core;

namespace {

constexpr int kVw = 64, kVh = 48;

// A clip-space vertex that lands on window position (xw, yw) with w = 1.
ClipVertex at(double xw, double yw, float r = 0, float z = 0.5f) {
  ClipVertex v;
  v.a[kX] = static_cast<float>(xw / kVw * 2 - 1);
  v.a[kY] = static_cast<float>(1 - yw / kVh * 2);
  v.a[kZ] = z;
  v.a[kW] = 1;
  v.a[kR] = r;
  return v;
}

SetupState state(CullFace cull = CullFace::None) {
  SetupState s;
  s.width = kVw;
  s.height = kVh;
  s.cull = cull;
  return s;
}

// Independent inside test on snapped integer vertices (any orientation), top-left rule.
bool inside(const int32_t x[3], const int32_t y[3], int64_t px, int64_t py) {
  int64_t e[3];
  const int64_t area = int64_t(x[1] - x[0]) * (y[2] - y[0]) - int64_t(x[2] - x[0]) * (y[1] - y[0]);
  for (int k = 0; k < 3; ++k) {
    const int a = k, b = (k + 1) % 3;
    e[k] = int64_t(x[b] - x[a]) * (py - y[a]) - int64_t(y[b] - y[a]) * (px - x[a]);
    if (area < 0) e[k] = -e[k];
  }
  for (int k = 0; k < 3; ++k) {
    if (e[k] > 0) continue;
    if (e[k] < 0) return false;
    // On the edge: inside only for left or top edges of the positively oriented triangle.
    int a = k, b = (k + 1) % 3;
    if (area < 0) std::swap(a, b);
    const bool left = y[b] < y[a], top = y[b] == y[a] && x[b] > x[a];
    if (!(left || top)) return false;
  }
  return true;
}

std::vector<int> coverage(const Triangle& t, int ox = 8, int oy = 8) {
  std::vector<int> c(kVw * kVh, 0);
  SpanWalker w(t, ox, oy);
  Span s;
  while (w.next(s))
    for (int x = s.x0; x < s.x1; ++x) c[s.y * kVw + x]++;
  return c;
}

}  // namespace

TEST(Setup, WindowTransform) {
  const WindowVertex w = to_window(at(10.25, 20.75), kVw, kVh);
  EXPECT_FLOAT_EQ(w.xw, 10.25f);
  EXPECT_FLOAT_EQ(w.yw, 20.75f);
  EXPECT_EQ(w.xs, 164);
  EXPECT_EQ(w.ys, 332);
}

TEST(Setup, SnapRoundsHalfUp) {
  EXPECT_EQ(to_window(at(1.0 + 1.0 / 32, 0), kVw, kVh).xs, 17);     // 16.5 -> 17
  EXPECT_EQ(to_window(at(1.0 + 0.99 / 32, 0), kVw, kVh).xs, 16);
}

TEST(Setup, CullingUsesTheSnappedWinding) {
  Triangle t;
  // Counter-clockwise on screen with y up = clockwise in window coordinates: front.
  const ClipVertex a = at(10, 30), b = at(30, 30), c = at(20, 10);
  EXPECT_EQ(setup_triangle(state(CullFace::Back), a, b, c, nullptr, t), SetupOutcome::Ok);
  EXPECT_TRUE(t.front);
  EXPECT_EQ(setup_triangle(state(CullFace::Back), a, c, b, nullptr, t), SetupOutcome::CulledBack);
  EXPECT_EQ(setup_triangle(state(CullFace::Front), a, b, c, nullptr, t), SetupOutcome::CulledBack);
  // Collinear after snapping (the middle vertex is 1/100 px off the line): zero area.
  EXPECT_EQ(setup_triangle(state(), at(1, 1), at(20, 20.01), at(40, 40), nullptr, t), SetupOutcome::ZeroArea);
  EXPECT_EQ(setup_triangle(state(), at(-30, 1), at(-10, 1), at(-20, 9), nullptr, t), SetupOutcome::Offscreen);
}

TEST(Setup, CoverageMatchesBruteForceOnRandomTriangles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> px(-8, kVw + 8), py(-8, kVh + 8);
  int checked = 0;
  for (int n = 0; n < 3000; ++n) {
    Triangle t;
    if (setup_triangle(state(), at(px(rng), py(rng)), at(px(rng), py(rng)), at(px(rng), py(rng)), nullptr, t) != SetupOutcome::Ok)
      continue;
    const std::vector<int> c = coverage(t);
    for (int y = 0; y < kVh; ++y)
      for (int x = 0; x < kVw; ++x)
        ASSERT_EQ(c[y * kVw + x], inside(t.x, t.y, 16 * x + 8, 16 * y + 8) ? 1 : 0) << "triangle " << n << " at " << x << "," << y;
    ++checked;
  }
  EXPECT_GT(checked, 2500);
}

TEST(Setup, FillRuleSharedEdgesCoverEachPixelOnce) {
  // Random convex quads split along a diagonal: no pixel centre is covered twice, and every
  // centre strictly inside the quad is covered once, whichever triangle owns the diagonal.
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> q(0, 1 << 30);
  int strict_checked = 0;
  for (int n = 0; n < 2000; ++n) {
    // Half of the vertices on pixel-centre lines, to hit E == 0 often.
    auto coord = [&](int max) {
      const int v = q(rng) % (max * 16);
      return (q(rng) & 1) ? (v / 16) * 16 + 8 : v;
    };
    int32_t qx[4], qy[4];
    for (int i = 0; i < 4; ++i) {
      qx[i] = coord(kVw);
      qy[i] = coord(kVh);
    }
    // Convex and counter-clockwise in window space, or skip.
    bool convex = true;
    int sign = 0;
    for (int i = 0; i < 4; ++i) {
      const int a = i, b = (i + 1) % 4, c = (i + 2) % 4;
      const int64_t cr = int64_t(qx[b] - qx[a]) * (qy[c] - qy[b]) - int64_t(qy[b] - qy[a]) * (qx[c] - qx[b]);
      const int sg = cr > 0 ? 1 : (cr < 0 ? -1 : 0);
      if (sg == 0 || (sign != 0 && sg != sign)) convex = false;
      sign = sg;
    }
    if (!convex) continue;
    ClipVertex v[4];
    for (int i = 0; i < 4; ++i) v[i] = at(qx[i] / 16.0, qy[i] / 16.0);
    std::vector<int> both(kVw * kVh, 0);
    for (int half = 0; half < 2; ++half) {
      Triangle t;
      if (setup_triangle(state(), v[0], v[half ? 2 : 1], v[half ? 3 : 2], nullptr, t) != SetupOutcome::Ok) continue;
      const std::vector<int> cv = coverage(t);
      for (size_t p = 0; p < cv.size(); ++p) both[p] += cv[p];
    }
    for (int y = 0; y < kVh; ++y)
      for (int x = 0; x < kVw; ++x) {
        ASSERT_LE(both[y * kVw + x], 1) << "quad " << n << ": pixel " << x << "," << y << " covered twice";
        bool strict = true;
        for (int i = 0; i < 4; ++i) {
          const int a = i, b = (i + 1) % 4;
          const int64_t e = int64_t(qx[b] - qx[a]) * (16 * y + 8 - qy[a]) - int64_t(qy[b] - qy[a]) * (16 * x + 8 - qx[a]);
          if (e * sign <= 0) strict = false;
        }
        if (strict) {
          ASSERT_EQ(both[y * kVw + x], 1) << "quad " << n << ": pixel " << x << "," << y << " left out";
          ++strict_checked;
        }
      }
  }
  EXPECT_GT(strict_checked, 10000);
}

TEST(Setup, RectangleOwnsCentresByTheTopLeftRule) {
  // Pixel-aligned rectangle from (2,3) to (10,7) with edges through pixel centres' lines at
  // x = 2.5 and 9.5: left edge on centres included, right edge on centres excluded.
  Triangle t1, t2;
  const ClipVertex a = at(2.5, 3.5), b = at(9.5, 3.5), c = at(9.5, 7.5), d = at(2.5, 7.5);
  ASSERT_EQ(setup_triangle(state(), a, b, c, nullptr, t1), SetupOutcome::Ok);
  ASSERT_EQ(setup_triangle(state(), a, c, d, nullptr, t2), SetupOutcome::Ok);
  std::vector<int> c1 = coverage(t1), c2 = coverage(t2);
  for (int y = 0; y < kVh; ++y)
    for (int x = 0; x < kVw; ++x) {
      const int want = (x >= 2 && x < 9 && y >= 3 && y < 7) ? 1 : 0;
      EXPECT_EQ(c1[y * kVw + x] + c2[y * kVw + x], want) << x << "," << y;
    }
}

TEST(Setup, HugeTriangleInsideTheGuardBand) {
  // Vertices 4000 px away: products stay exact, coverage is the whole viewport.
  Triangle t;
  SetupState s = state();
  ClipVertex a = at(-4000, -4000), b = at(4000, -4000), c = at(0, 4000);
  ASSERT_EQ(setup_triangle(s, a, c, b, nullptr, t), SetupOutcome::Ok);
  const std::vector<int> cv = coverage(t);
  for (int p : cv) EXPECT_EQ(p, 1);
}

TEST(Interp, ErrorBoundOnRandomSliversAndHugeTriangles) {
  // Every sample's value differs from the exact rational plane (evaluated here in 128 bits
  // without the setup's rounding) by at most (1 + i + j) / 2 units of the extra fraction.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> big(-3000, 3000), small(0, 1);
  for (int n = 0; n < 400; ++n) {
    double wx[3], wy[3];
    for (int i = 0; i < 3; ++i) {
      wx[i] = big(rng);
      wy[i] = big(rng);
    }
    if (n % 2) {  // a sliver: the third vertex 1/8 px from the middle of the first edge
      wx[2] = (wx[0] + wx[1]) / 2 + 0.125;
      wy[2] = (wy[0] + wy[1]) / 2;
    }
    ClipVertex v[3];
    for (int i = 0; i < 3; ++i) v[i] = at(wx[i], wy[i], static_cast<float>(small(rng)), static_cast<float>(small(rng)));
    Triangle t;
    if (setup_triangle(state(), v[0], v[1], v[2], nullptr, t) != SetupOutcome::Ok) continue;
    SpanWalker w(t, 8, 8);
    Span s;
    while (w.next(s)) {
      for (int attr : {kPlaneR, kPlaneZ}) {
        int64_t val = s.start[attr];
        for (int x = s.x0; x < s.x1; ++x, val += t.plane[attr].dx) {
          const int64_t exact = plane_at(t, attr, x, s.y, 8, 8);  // rounded once: within 1/2
          const int64_t ij = (x - t.bbox.x0) + (s.y - t.bbox.y0);
          ASSERT_LE(std::abs(val - exact), 1 + (1 + ij) / 2) << "triangle " << n;
        }
      }
    }
  }
}

TEST(Interp, Affine) {
  // Red 0 at the left, 1 at the right of a wide triangle: the value grows linearly with x.
  Triangle t;
  ASSERT_EQ(setup_triangle(state(), at(0, 0, 0), at(64, 0, 1), at(0, 48, 0), nullptr, t), SetupOutcome::Ok);
  EXPECT_EQ(t.plane[kPlaneR].dy, 0);
  EXPECT_EQ(t.plane[kPlaneR].dx, (int64_t{65280} << 16) / 64);
}

TEST(Interp, Flat) {
  Triangle t;
  const float flat[3] = {0.5f, 0.5f, 0.5f};
  SetupState s = state();
  s.flat = true;
  ASSERT_EQ(setup_triangle(s, at(0, 0, 0), at(64, 0, 1), at(0, 48, 0.2f), flat, t), SetupOutcome::Ok);
  // No colour plane: the one colour, as a plane through it would give it at every sample.
  EXPECT_EQ(t.plane_first, kPlaneZ);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(t.flat_rgb[k], int64_t{32640} << 16);
  SpanWalker w(t, 8, 8);
  Span span;
  ASSERT_TRUE(w.next(span));
  EXPECT_EQ(span.start[kPlaneG], int64_t{32640} << 16);
}

TEST(Setup, SpanWalkerStepsLikeSpanExtent) {
  // The walker's incremental edges against the per-row divisions of span_extent, on random
  // triangles up to the guard band and at every sample offset corner.
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> big(-4000, 4000);
  SetupState st = state();
  int rows = 0;
  for (int n = 0; n < 400; ++n) {
    Triangle t;
    if (setup_triangle(st, at(big(rng), big(rng)), at(big(rng), big(rng)), at(big(rng), big(rng)), nullptr, t) != SetupOutcome::Ok)
      continue;
    for (const int o : {0, 8, 15}) {
      SpanWalker w(t, o, 15 - o);
      Span s;
      int y = t.bbox.y0;
      while (w.next(s)) {
        for (; y < s.y; ++y) {  // rows the walker skipped must be empty
          int x0, x1;
          span_extent(t, y, o, 15 - o, x0, x1);
          ASSERT_GE(x0, x1) << "triangle " << n << " row " << y;
        }
        int x0, x1;
        span_extent(t, s.y, o, 15 - o, x0, x1);
        ASSERT_EQ(s.x0, x0) << "triangle " << n << " row " << s.y;
        ASSERT_EQ(s.x1, x1) << "triangle " << n << " row " << s.y;
        ++y;
        ++rows;
      }
    }
  }
  EXPECT_GT(rows, 1000);
}

// Found by fuzz_driver: an eye distance that overflowed binary32 (+inf) made d / d_max NaN and
// the DQ plane's conversion to int64 undefined. d = d_max is the farthest point (1), a finite d
// beside an infinite d_max is 0 (docs/arithmetic.md, Fog, per pixel).
TEST(Setup, PerPixelFogPlanesAreDefinedForAnInfiniteDistance) {
  SetupState s = state();
  s.fog_per_pixel = true;
  const float inf = std::numeric_limits<float>::infinity();
  const float dists[][3] = {{inf, 2.0f, 4.0f}, {inf, inf, 1.0f}, {inf, inf, inf}, {0.0f, 0.0f, 0.0f}};
  for (const auto& d : dists) {
    ClipVertex v[3] = {at(4, 4), at(40, 6), at(20, 30)};
    for (int i = 0; i < 3; ++i) v[i].a[kDist] = d[i];
    SetupInput in;
    setup_input(s, v[0], v[1], v[2], nullptr, in);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(in.val[kPlaneQ][i], int64_t{1} << 24) << i;  // equal w: Q = 1
      const int64_t expect = d[i] == inf ? int64_t{1} << 24 : 0;
      EXPECT_EQ(in.val[kPlaneDQ][i], expect) << "vertex " << i << " d " << d[i];
    }
    Triangle t;
    EXPECT_EQ(setup_triangle(s, v[0], v[1], v[2], nullptr, t), SetupOutcome::Ok);
  }
}
