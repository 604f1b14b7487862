// Clip: the homogeneous clipper against near, far, w and the guard band.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rtl_model/core/clip.h"
#include "rtl_model/core/setup.h"

using namespace rg1::core;

namespace {
ClipVertex cv(float x, float y, float z, float w, float r = 0) {
  ClipVertex v;
  v.a[kX] = x;
  v.a[kY] = y;
  v.a[kZ] = z;
  v.a[kW] = w;
  v.a[kR] = r;
  for (int k = 0; k < 4; ++k) v.clip[k] = v.a[kX + k];
  return v;
}
const Clipper kClip(640, 480);
}  // namespace

TEST(Clip, TrivialAccept) {
  ClipPolygon p;
  EXPECT_EQ(kClip.clip(cv(0, 0, 0.5f, 1), cv(1, 0, 0.5f, 1), cv(0, 1, 0.5f, 1), p), ClipOutcome::Accepted);
  EXPECT_EQ(p.count, 3);
}

TEST(Clip, TrivialReject) {
  ClipPolygon p;
  EXPECT_EQ(kClip.clip(cv(0, 0, -1, 1), cv(1, 0, -2, 1), cv(0, 1, -0.5f, 1), p), ClipOutcome::Rejected);  // before near
  EXPECT_EQ(kClip.clip(cv(0, 0, 2, 1), cv(1, 0, 3, 1), cv(0, 1, 1.5f, 1), p), ClipOutcome::Rejected);     // past far
}

TEST(Clip, NearPlaneCutKeepsZInside) {
  ClipPolygon p;
  // One vertex behind the eye (w < 0), two in front.
  ASSERT_EQ(kClip.clip(cv(0, 0, 0.5f, 1, 0), cv(0.5f, 0, 0.5f, 1, 0), cv(0, 0.5f, -2, -1, 1), p), ClipOutcome::Clipped);
  EXPECT_EQ(p.count, 4);
  for (int i = 0; i < p.count; ++i) {
    EXPECT_GE(p.v[i].a[kZ], 0.0f);
    EXPECT_LE(p.v[i].a[kZ], p.v[i].a[kW]);
    EXPECT_GT(p.v[i].a[kW], 0.0f);
  }
}

TEST(Clip, Attributes) {
  ClipPolygon p;
  // Edge from z = 1 (r = 0) to z = -1 (r = 1) crosses z = 0 halfway: r = 0.5 there.
  ASSERT_EQ(kClip.clip(cv(0, 0, 1, 2, 0), cv(0.1f, 0, -1, 2, 1), cv(0, 0.1f, 1, 2, 0), p), ClipOutcome::Clipped);
  bool found = false;
  for (int i = 0; i < p.count; ++i)
    if (p.v[i].a[kZ] == 0.0f) {
      EXPECT_FLOAT_EQ(p.v[i].a[kR], 0.5f);
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(Clip, SharedEdgesClipIdentically) {
  // The same edge walked in both directions yields the same new vertex.
  ClipPolygon p1, p2;
  const ClipVertex a = cv(0.3f, 0.1f, 0.7f, 1), b = cv(-0.2f, 0.4f, -0.9f, 1), c = cv(0.5f, 0.5f, 0.5f, 1);
  kClip.clip(a, b, c, p1);
  kClip.clip(b, a, c, p2);
  auto has = [](const ClipPolygon& p, const ClipVertex& q) {
    for (int i = 0; i < p.count; ++i) {
      bool same = true;
      for (int k = 0; k < kAttrCount; ++k) same = same && p.v[i].a[k] == q.a[k];
      if (same) return true;
    }
    return false;
  };
  for (int i = 0; i < p1.count; ++i) EXPECT_TRUE(has(p2, p1.v[i]));
}

TEST(Clip, GuardBand) {
  ClipPolygon p;
  // Coordinates of 1e7: everything that reaches setup lies inside +-4096 px.
  ASSERT_EQ(kClip.clip(cv(-1e7f, -1e7f, 0.5f, 1), cv(1e7f, -1e7f, 0.5f, 1), cv(0, 1e7f, 0.5f, 1), p), ClipOutcome::Clipped);
  for (int i = 0; i < p.count; ++i) {
    const WindowVertex w = to_window(p.v[i], 640, 480);
    EXPECT_GE(w.xw, -kGuardBandPixels - 1);
    EXPECT_LE(w.xw, kGuardBandPixels + 1);
    EXPECT_GE(w.yw, -kGuardBandPixels - 1);
    EXPECT_LE(w.yw, kGuardBandPixels + 1);
  }
}

TEST(Clip, NonFinite) {
  ClipPolygon p;
  EXPECT_EQ(kClip.clip(cv(NAN, 0, 0.5f, 1), cv(1, 0, 0.5f, 1), cv(0, 1, 0.5f, 1), p), ClipOutcome::NonFinite);
  EXPECT_EQ(kClip.clip(cv(0, 0, 0.5f, INFINITY), cv(1, 0, 0.5f, 1), cv(0, 1, 0.5f, 1), p), ClipOutcome::NonFinite);
}

TEST(Clip, WNearZero) {
  ClipPolygon p;
  // w = 1e-30 with z = 0 is on the near plane but below the w plane: cut away.
  EXPECT_EQ(kClip.clip(cv(0, 0, 0, 1e-30f), cv(0, 0, 0, 1e-30f), cv(0, 0, 0, 1e-30f), p), ClipOutcome::Rejected);
}

TEST(Clip, Fan) {
  ClipPolygon p;
  // A triangle much larger than the guard band on every side becomes a polygon of up to
  // 3 + 7 vertices, all inside.
  ASSERT_EQ(kClip.clip(cv(-1e6f, -1e6f, 0.5f, 1), cv(1e6f, -1e6f, 0.5f, 1), cv(0, 1e6f, 0.5f, 1), p), ClipOutcome::Clipped);
  EXPECT_GE(p.count, 4);
  EXPECT_LE(p.count, kMaxClipVertices);
}

TEST(Clip, HugeEdgeKeepsTheNearPointsW) {
  // An edge from eye depth 1e7 in front to 1e7 behind (near 0.1, far 100, D3D depth): it
  // crosses z_clip = 0 at eye depth 0.1, so the new vertex has w = 0.1 and z = 0 exactly. The
  // old a + t*(b - a) in binary32 gave w = 0 here.
  const double n = 0.1, f = 100, A = -f / (f - n), B = -f * n / (f - n);
  auto at = [&](double x_eye, double z_eye) {
    ClipVertex v;
    v.clip[0] = 1.7320508 * x_eye;
    v.clip[1] = 0;
    v.clip[2] = A * z_eye + B;
    v.clip[3] = -z_eye;
    for (int k = 0; k < 4; ++k) v.a[kX + k] = static_cast<float>(v.clip[k]);
    return v;
  };
  const ClipVertex front = at(0.05, -1e7), behind = at(0.05, 1e7);
  for (int order = 0; order < 2; ++order) {
    const ClipVertex& a = order ? behind : front;
    const ClipVertex& b = order ? front : behind;
    const ClipVertex p = intersect_edge(a, b, kClip.distance(0, a), kClip.distance(0, b));
    EXPECT_EQ(p.clip[2], 0.0);
    EXPECT_NEAR(p.clip[3], 0.1, 1e-8);
    EXPECT_NEAR(p.clip[0] / p.clip[3], 1.7320508 * 0.05 / 0.1, 1e-6);  // the point's own x/w
  }
  // The whole triangle (a third vertex in front) is clipped, not rejected, and stays finite.
  ClipPolygon poly;
  EXPECT_EQ(kClip.clip(front, behind, at(-0.05, -1e7), poly), ClipOutcome::Clipped);
  for (int i = 0; i < poly.count; ++i) EXPECT_GT(poly.v[i].a[kW], 0.0f);
}

TEST(Clip, ClassifyAgreesWithClip) {
  // classify() is clip()'s outcome without the polygon; where it says Clipped, clip() cuts and
  // may still reject. Random triangles inside, across and outside every plane, some non-finite.
  std::mt19937 rng(0xc1a551);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int seen[4] = {};
  for (int c = 0; c < 20000; ++c) {
    ClipVertex v[3];
    const float spread = (c % 4 == 0) ? 20.0f : (c % 4 == 1 ? 2.0f : 1.0f);
    for (ClipVertex& x : v) {
      const float w = (c % 7 == 0) ? u(rng) : 0.5f + 2.0f * std::fabs(u(rng));
      x = cv(u(rng) * spread * w, u(rng) * spread * w, (0.5f + 0.8f * u(rng)) * w, w);
    }
    if (c % 97 == 0) v[c % 3].clip[c % 4] = (c % 2) ? NAN : INFINITY;
    ClipPolygon p;
    const ClipOutcome full = kClip.clip(v[0], v[1], v[2], p);
    const ClipOutcome quick = kClip.classify(v[0], v[1], v[2]);
    if (quick == ClipOutcome::Clipped) {
      EXPECT_TRUE(full == ClipOutcome::Clipped || full == ClipOutcome::Rejected) << c;
    } else {
      EXPECT_EQ(quick, full) << c;
    }
    ++seen[static_cast<int>(quick)];
  }
  for (int o = 0; o < 4; ++o) EXPECT_GT(seen[o], 20) << o;
}

TEST(Clip, OutcodesClassifyAsTheTriangleDoes) {
  // The chip classifies from per-vertex outcodes computed once per shared vertex: the outcome
  // must be classify()'s on random triangles near every plane and on directed corners (each
  // plane's boundary, w at kMinW, ±0, NaN, ±Inf, huge values).
  std::mt19937 rng(0x0c0de5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const Clipper clippers[] = {kClip, Clipper(1, 1), Clipper(2048, 2048), Clipper(7, 3000)};
  const double special[] = {0.0, -0.0, 1.0, -1.0, kMinW, -kMinW, 1e300, -1e300, NAN, INFINITY, -INFINITY, 4096.0, 8192.0};
  int seen[4] = {};
  for (int c = 0; c < 200000; ++c) {
    const Clipper& clip = clippers[c % 4];
    ClipVertex v[3];
    const float spread = (c % 4 == 0) ? 40.0f : (c % 4 == 1 ? 14.0f : 1.0f);
    for (ClipVertex& x : v) {
      const float w = (c % 7 == 0) ? u(rng) : 0.5f + 2.0f * std::fabs(u(rng));
      x = cv(u(rng) * spread * w, u(rng) * spread * w, (0.5f + 0.8f * u(rng)) * w, w);
      if (c % 5 == 0) x.clip[rng() % 4] = special[rng() % std::size(special)];
      // On a plane: the guard band's edges, far and near, exactly.
      if (c % 11 == 0) {
        x.clip[3] = 1.0;
        switch (rng() % 5) {
          case 0: x.clip[0] = -static_cast<double>(clip.kx_lo); break;
          case 1: x.clip[0] = static_cast<double>(clip.kx_hi); break;
          case 2: x.clip[1] = -static_cast<double>(clip.ky_hi); break;
          case 3: x.clip[1] = static_cast<double>(clip.ky_lo); break;
          default: x.clip[2] = (rng() % 2) ? 1.0 : 0.0; break;
        }
      }
    }
    const ClipOutcome whole = clip.classify(v[0], v[1], v[2]);
    ASSERT_EQ(Clipper::classify_codes(clip.outcode(v[0]), clip.outcode(v[1]), clip.outcode(v[2])), whole) << c;
    ++seen[static_cast<int>(whole)];
  }
  for (int o = 0; o < 4; ++o) EXPECT_GT(seen[o], 100) << o;
}
