// Rasterization in the golden model: coverage by the contract's rules, counted by brute force
// with an independent formula; culling; flat, Gouraud and Phong shading; perspective; camera.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "sim/golden/clip.h"
#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;
using rg1::scene::CullMode;
using rg1::scene::Shading;

__extension__ typedef __int128 i128;

// Independent coverage rule: a pixel centre p belongs to a triangle (in 1/16 pixel, either
// orientation) when p + (e, e^2) lies strictly inside it for an infinitesimal e > 0. That is the
// top-left rule stated geometrically: points on left edges move inside, points on a horizontal
// top edge move inside because of the e^2 downward nudge, right and bottom edges move outside.
// With e = 1/M exactly and everything scaled by M^2 the test is exact in 128-bit integers.
bool covers(const int64_t xs[3], const int64_t ys[3], int64_t px, int64_t py) {
  const i128 M = 8192;  // enough while coordinates stay below 2^11 sixteenths
  const i128 qx = px * M * M + M, qy = py * M * M + 1;
  int pos = 0, neg = 0;
  for (int k = 0; k < 3; ++k) {
    const int n = (k + 1) % 3;
    const i128 ax = xs[k] * M * M, ay = ys[k] * M * M;
    const i128 bx = xs[n] * M * M, by = ys[n] * M * M;
    const i128 cross = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
    if (cross > 0) ++pos;
    if (cross < 0) ++neg;
  }
  return pos == 3 || neg == 3;
}

int64_t snap(double w) { return static_cast<int64_t>(std::floor(w * 16.0 + 0.5)); }

// One unlit white triangle with vertices at window positions (in pixels), on black.
Scene window_triangle(int w, int h, const glm::dvec2 v[3]) {
  Scene s = ortho_scene(w, h);
  add(s, triangle(ortho_world(w, h, v[0].x, v[0].y), ortho_world(w, h, v[1].x, v[1].y),
                  ortho_world(w, h, v[2].x, v[2].y)),
      unlit_material(glm::dvec3(1.0)));
  return s;
}

TEST(Golden, CoverageMatchesBruteForceTopLeftRule) {
  const int W = 64, H = 64;  // powers of two: the orthographic mapping is exact in double
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> grid(-96, 16 * 64 + 96);  // in 1/16 px, past the edges
  std::uniform_int_distribution<int> coarse(0, 8);             // on pixel centres: many ties
  std::uniform_real_distribution<double> any(-4.0, 68.0);
  int drawn_total = 0, ties = 0;
  for (int trial = 0; trial < 300; ++trial) {
    glm::dvec2 v[3];
    for (auto& p : v) {
      if (trial % 3 == 0) {
        p = {grid(rng) / 16.0, grid(rng) / 16.0};
      } else if (trial % 3 == 1) {
        p = {coarse(rng) * 8.0 + 0.5, coarse(rng) * 8.0 + 0.5};
      } else {
        p = {any(rng), any(rng)};  // arbitrary: the snap is part of what is tested
      }
    }
    const auto r = draw(window_triangle(W, H, v));
    int64_t xs[3], ys[3];
    for (int k = 0; k < 3; ++k) {
      xs[k] = snap(v[k].x);
      ys[k] = snap(v[k].y);
    }
    const int64_t area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (ys[1] - ys[0]) * (xs[2] - xs[0]);
    int want = 0;
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        const bool in = area != 0 && covers(xs, ys, 16 * x + 8, 16 * y + 8);
        want += in;
        ASSERT_EQ(px(r, x, y).x == 255, in) << "trial " << trial << " pixel " << x << "," << y;
        // Count the samples lying exactly on an edge, to show the ties were exercised.
        if (in) {
          for (int k = 0; k < 3; ++k) {
            const int n = (k + 1) % 3;
            ties += (xs[n] - xs[k]) * (16 * y + 8 - ys[k]) - (ys[n] - ys[k]) * (16 * x + 8 - xs[k]) == 0;
          }
        }
      }
    }
    EXPECT_EQ(r.counts.pixels_drawn, want) << trial;
    EXPECT_EQ(r.counts.zero_area, area == 0 ? 1 : 0) << trial;
    drawn_total += want;
  }
  EXPECT_GT(drawn_total, 10000);
  EXPECT_GT(ties, 100);
}

TEST(Golden, SharedEdgesCoverEverySampleOnce) {
  // A fan of triangles around a pixel centre, every vertex on a pixel centre (every edge runs
  // through many samples), drawn without a depth test: a pixel covered twice is counted twice.
  const int W = 64, H = 64;
  Scene s = ortho_scene(W, H);
  s.state.depth_test = false;
  const glm::dvec2 c(32.5, 32.5);
  const glm::dvec2 ring[] = {{52.5, 32.5}, {52.5, 52.5}, {32.5, 60.5}, {12.5, 44.5},
                             {4.5, 32.5},  {12.5, 12.5}, {32.5, 4.5},  {56.5, 8.5}};
  std::set<std::pair<int, int>> union_want;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec2 a = ring[k], b = ring[(k + 1) % 8];
    add(s, triangle(ortho_world(W, H, c.x, c.y), ortho_world(W, H, a.x, a.y), ortho_world(W, H, b.x, b.y)),
        unlit_material(glm::dvec3(1.0)));
    const int64_t xs[3] = {snap(c.x), snap(a.x), snap(b.x)}, ys[3] = {snap(c.y), snap(a.y), snap(b.y)};
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (covers(xs, ys, 16 * x + 8, 16 * y + 8)) union_want.insert({x, y});
  }
  const auto r = draw(s);
  int distinct = 0;
  for (double z : r.depth) distinct += std::isnan(z) ? 0 : 1;
  EXPECT_EQ(r.counts.pixels_drawn, distinct);  // nothing drawn twice
  EXPECT_EQ(distinct, static_cast<int>(union_want.size()));  // no gap
  for (const auto& p : union_want) EXPECT_EQ(px(r, p.first, p.second).x, 255);
}

TEST(Golden, CullingFollowsTheSnappedWinding) {
  const int W = 32, H = 32;
  // Counter-clockwise seen from the camera (front): (0,0) -> (10,0) -> (0,10) in world, y up.
  Scene s = ortho_scene(W, H);
  add(s, triangle({0, 0, 0}, {10, 0, 0}, {0, 10, 0}), unlit_material(glm::dvec3(1.0)));
  add(s, triangle({-10, 0, 0}, {-10, -10, 0}, {0, -10, 0}), unlit_material(glm::dvec3(1.0)));  // front
  add(s, triangle({-10, 0, 0}, {0, 10, 0}, {-10, 10, 0}), unlit_material(glm::dvec3(1.0)));  // front
  add(s, triangle({0, 0, 0}, {10, -10, 0}, {0, -10, 0}), unlit_material(glm::dvec3(1.0)));   // back
  s.state.cull = CullMode::Back;
  auto r = draw(s);
  EXPECT_EQ(r.counts.back, 1);
  EXPECT_EQ(r.counts.rasterized, 3);
  EXPECT_EQ(px(r, 22, 24).x, 0);    // window (22.5, 24.5) is world (6.5, -8.5): the back face
  EXPECT_EQ(px(r, 18, 14).x, 255);  // world (2, 2)
  s.state.cull = CullMode::Front;
  r = draw(s);
  EXPECT_EQ(r.counts.back, 3);
  EXPECT_EQ(px(r, 22, 24).x, 255);
  EXPECT_EQ(px(r, 18, 14).x, 0);
  s.state.cull = CullMode::None;
  EXPECT_EQ(draw(s).counts.rasterized, 4);

  // A sliver whose vertices snap onto one row: zero area after the snap (culled whatever the
  // cull mode), but not in Ideal mode, which does not snap.
  Scene t = ortho_scene(W, H);
  add(t, triangle(ortho_world(W, H, 2.0, 5.0), ortho_world(W, H, 20.0, 5.01), ortho_world(W, H, 30.0, 5.02)),
      unlit_material(glm::dvec3(1.0)));
  EXPECT_EQ(draw(t).counts.zero_area, 1);
  EXPECT_EQ(draw(t, ideal(1)).counts.zero_area, 0);
}

TEST(Golden, OffscreenAndClipRejectedAreCounted) {
  const int W = 32, H = 32;
  Scene s = ortho_scene(W, H);
  // Left of the viewport but inside the guard band: set up, then offscreen.
  add(s, triangle({-100, 0, 0}, {-90, 0, 0}, {-100, 10, 0}), unlit_material(glm::dvec3(1.0)));
  // Beyond the guard band (window x < -4096): rejected by the clipper.
  add(s, triangle({-9000, 0, 0}, {-8000, 0, 0}, {-9000, 10, 0}), unlit_material(glm::dvec3(1.0)));
  // Behind the far plane.
  add(s, triangle({0, 0, -50}, {10, 0, -50}, {0, 10, -50}), unlit_material(glm::dvec3(1.0)));
  const auto r = draw(s);
  EXPECT_EQ(r.counts.triangles_in, 3);
  EXPECT_EQ(r.counts.offscreen, 1);
  EXPECT_EQ(r.counts.clip_rejected, 2);
  EXPECT_EQ(r.counts.pixels_drawn, 0);
}

TEST(Golden, GuardBandIsSymmetricInWindowY) {
  // Window y in [-4096, 4096]: a triangle just above -4096 is kept (then offscreen), one just
  // below 4096 + 32 is rejected. (Reading the x formulas with H for y would keep window y in
  // [H - 4096, H + 4096] instead and swap both outcomes.)
  const int W = 32, H = 32;
  Scene s = ortho_scene(W, H);
  add(s, triangle(ortho_world(W, H, 5, -4090), ortho_world(W, H, 9, -4090), ortho_world(W, H, 5, -4086)),
      unlit_material(glm::dvec3(1.0)));
  auto r = draw(s);
  EXPECT_EQ(r.counts.offscreen, 1);
  EXPECT_EQ(r.counts.clip_rejected, 0);
  Scene t = ortho_scene(W, H);
  add(t, triangle(ortho_world(W, H, 5, 4110), ortho_world(W, H, 9, 4110), ortho_world(W, H, 5, 4114)),
      unlit_material(glm::dvec3(1.0)));
  r = draw(t);
  EXPECT_EQ(r.counts.clip_rejected, 1);
  EXPECT_EQ(r.counts.offscreen, 0);
  // The plane distances themselves at window y = -4096 and 4096 (w = 1).
  const double yc_top = 1.0 + 8192.0 / H, yc_bottom = 1.0 - 8192.0 / H;
  EXPECT_EQ(rg1::golden::clip_plane_distance(5, {0, yc_top, 0.5, 1}, W, H), 0.0);
  EXPECT_EQ(rg1::golden::clip_plane_distance(6, {0, yc_bottom, 0.5, 1}, W, H), 0.0);
}

TEST(Golden, ClipCutsASharedEdgeAtOnePoint) {
  // Two triangles share the edge a-b, which crosses the near plane; traversed in opposite
  // directions, both must create the same vertex on it, bit for bit, or a crack could open.
  using rg1::golden::ClipVertex;
  auto v = [](double x, double y, double z, double w) {
    ClipVertex c;
    c.clip = {x, y, z, w};
    c.color = {x, y, z};
    return c;
  };
  const ClipVertex a = v(0.1, 0.2, -0.3, 0.7), b = v(0.37, -0.11, 0.9, 1.3), c = v(-0.5, 0.4, 0.6, 1.1),
                   d = v(0.6, 0.5, 0.7, 1.2);
  rg1::golden::ClipPolygon p, q;
  ASSERT_EQ(rg1::golden::clip_triangle(a, b, c, 64, 64, p), rg1::golden::ClipOutcome::Clipped);
  ASSERT_EQ(rg1::golden::clip_triangle(b, a, d, 64, 64, q), rg1::golden::ClipOutcome::Clipped);
  int shared = 0;
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < q.n; ++j)
      if (p.v[i].clip == q.v[j].clip && p.v[i].color == q.v[j].color) ++shared;
  EXPECT_EQ(shared, 2);  // b and the cut point on a-b
  for (int i = 0; i < p.n; ++i) EXPECT_GE(p.v[i].clip.z, 0.0);  // cut vertices are clamped in
}

// A triangle whose vertex colours differ: directional light along -z, normals tilted.
Scene shaded_triangle(int w, int h, const uint32_t order[3]) {
  Scene s = ortho_scene(w, h);
  s.global_ambient = glm::dvec3(0.0);
  rg1::scene::Light l;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  Mesh m = triangle({-12, -10, 0}, {14, -8, 0}, {-6, 12, 0});
  m.normals = {{0, 0, 1}, {1, 0, 1}, {1, 0, 0.25}};  // n.L = 1, 0.707, 0.243
  m.indices = {order[0], order[1], order[2]};
  Material mat;
  mat.ambient = glm::dvec3(0.0);
  mat.diffuse = {1.0, 0.5, 0.25};
  add(s, m, mat);
  return s;
}

TEST(Golden, FlatShadingTakesTheFirstVertex) {
  const uint32_t first0[3] = {0, 1, 2}, first1[3] = {1, 2, 0};
  Options flat;
  flat.shading = Shading::Flat;
  const auto a = draw(shaded_triangle(32, 32, first0), flat);
  const auto b = draw(shaded_triangle(32, 32, first1), flat);
  const double nl1 = 1.0 / std::sqrt(2.0);
  int n = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      if (std::isnan(a.depth[y * 32 + x])) continue;
      ++n;
      EXPECT_EQ(px(a, x, y), glm::ivec3(spec8(1.0), spec8(0.5), spec8(0.25)));
      EXPECT_EQ(px(b, x, y), glm::ivec3(spec8(nl1), spec8(0.5 * nl1), spec8(0.25 * nl1)));
    }
  }
  EXPECT_GT(n, 200);
}

TEST(Golden, GouraudIsTheExactScreenPlaneOfThe88Colours) {
  const int W = 32, H = 32;
  const uint32_t order[3] = {0, 1, 2};
  const Scene s = shaded_triangle(W, H, order);
  const auto r = draw(s);
  // The expected value by Cramer's rule on the plane a x + b y + c through the three snapped
  // vertices (a different route to the same exact rational the contract defines).
  const glm::dvec3 wp[3] = {{-12, -10, 0}, {14, -8, 0}, {-6, 12, 0}};
  const glm::dvec3 n[3] = {{0, 0, 1}, glm::normalize(glm::dvec3(1, 0, 1)), glm::normalize(glm::dvec3(1, 0, 0.25))};
  i128 X[3], Y[3], C[3];
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 win = ortho_window(W, H, wp[k]);
    X[k] = snap(win.x);
    Y[k] = snap(win.y);
    C[k] = static_cast<int64_t>(std::floor(n[k].z * 255.0 * 256.0 + 0.5));  // red: Md = 1
  }
  const i128 det = X[0] * (Y[1] - Y[2]) - Y[0] * (X[1] - X[2]) + (X[1] * Y[2] - X[2] * Y[1]);
  const i128 da = C[0] * (Y[1] - Y[2]) - Y[0] * (C[1] - C[2]) + (C[1] * Y[2] - C[2] * Y[1]);
  const i128 db = X[0] * (C[1] - C[2]) - C[0] * (X[1] - X[2]) + (X[1] * C[2] - X[2] * C[1]);
  const i128 dc = X[0] * (Y[1] * C[2] - Y[2] * C[1]) - Y[0] * (X[1] * C[2] - X[2] * C[1]) +
                  C[0] * (X[1] * Y[2] - X[2] * Y[1]);
  int n_checked = 0, distinct = 0, last = -1;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (std::isnan(r.depth[y * W + x])) continue;
      // value(p) = (da px + db py + dc) / det in 1/256 LSB; round half up to 8 bits.
      i128 num = da * (16 * x + 8) + db * (16 * y + 8) + dc, den = det;
      if (den < 0) {
        num = -num;
        den = -den;
      }
      i128 t = 2 * num + 256 * den, d = 512 * den;
      i128 q = t / d;
      if (t % d != 0 && t < 0) --q;
      ASSERT_EQ(px(r, x, y).x, static_cast<int>(q)) << x << "," << y;
      ++n_checked;
      if (px(r, x, y).x != last) ++distinct;
      last = px(r, x, y).x;
    }
  }
  EXPECT_GT(n_checked, 200);
  EXPECT_GT(distinct, 20);  // a real gradient, not a constant
}

// A floor (y = -1) receding from z = 0 to z = -20 under a perspective camera at the origin's
// +z side, unlit white, with linear per-vertex fog to black over eye depth 0..30: the colour is
// 1 - d/30, linear in eye depth, so perspective-correct interpolation must reproduce it exactly
// at every pixel, and screen-affine interpolation must not.
TEST(Golden, IdealModeIsPerspectiveCorrect) {
  const int W = 40, H = 40;
  Scene s = persp_scene(W, H, 5.0, 60.0);
  s.fog.mode = rg1::scene::FogMode::Linear;
  s.fog.start = 0.0;
  s.fog.end = 30.0;
  s.fog.color = glm::dvec3(0.0);
  s.fog.per_pixel = false;
  s.state.lighting = false;
  Mesh floor = quad(-3, -20, 3, 0);
  for (auto& p : floor.positions) p = {p.x, -1.0, p.y};  // (x, y) -> (x, -1, y): z from -20 to 0
  add(s, floor, unlit_material(glm::dvec3(1.0)));
  Options o = ideal();
  o.aa = rg1::scene::AAMode::None;
  const auto r = draw(s, o);
  const auto affine = draw(s);
  const double tanh = std::tan(30.0 * kPi / 180.0);
  int checked = 0, affine_off = 0;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const double xn = 2.0 * (x + 0.5) / W - 1.0, yn = 1.0 - 2.0 * (y + 0.5) / H;
      if (yn >= 0.0) continue;
      const double d = -1.0 / (yn * tanh);  // eye depth where the ray meets the floor
      const double wx = xn * tanh * d;      // world x there (aspect 1)
      const double wz = 5.0 - d;
      if (std::fabs(wx) > 2.9 || wz < -19.9 || wz > -0.1) continue;  // clear of the edges
      ASSERT_FALSE(std::isnan(r.depth[y * W + x]));
      EXPECT_EQ(px(r, x, y).x, round8(1.0 - d / 30.0)) << x << "," << y;
      // The window depth is the projection's, d -> far/(far-near) * (1 - near/d).
      EXPECT_NEAR(r.depth[y * W + x], 50.0 / 49.5 * (1.0 - 0.5 / d), 1e-12);
      affine_off += std::abs(px(affine, x, y).x - px(r, x, y).x) > 2;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(affine_off, 20);  // the screen-affine spec mode differs visibly
}

TEST(Golden, PhongFindsTheHighlightGouraudMisses) {
  // A big plane, four far corners; the eye and a point light straight above the centre.
  const int W = 33, H = 33;
  Scene s = ortho_scene(W, H);
  s.global_ambient = glm::dvec3(0.0);
  Material m;
  m.ambient = glm::dvec3(0.0);
  m.diffuse = glm::dvec3(0.25);
  m.specular = glm::dvec3(0.5);
  m.shininess = 50.0;
  add(s, quad(-60, -60, 60, 60), m);
  rg1::scene::Light l;
  l.type = LightType::Point;
  l.position = {0, 0, 10};
  s.lights.push_back(l);
  Options phong;
  phong.shading = Shading::Phong;
  const auto p = draw(s, phong);
  const auto g = draw(s);
  // At the centre L = V = n: diffuse 0.25 + specular 0.5 * 1^50.
  EXPECT_EQ(px(p, 16, 16).x, round8(0.75));
  // Three pixels off (world x = 3): L = V, H = L, n.H = n.L = 10 / sqrt(109).
  const double c = 10.0 / std::sqrt(109.0);
  EXPECT_EQ(px(p, 19, 16).x, round8(0.25 * c + 0.5 * std::pow(c, 50.0)));
  EXPECT_LT(px(g, 16, 16).x, 60);  // the corners see almost nothing
}

TEST(Golden, PhongRenormalisesTheInterpolatedNormal) {
  // Normals (1, 0, 1)/sqrt 2 on the left edge and (-1, 0, 1)/sqrt 2 on the right: half way they
  // average to (0, 0, 0.707), which renormalised faces the light (+z) squarely.
  const int W = 17, H = 17;
  Scene s = ortho_scene(W, H);
  s.global_ambient = glm::dvec3(0.0);
  Mesh m = quad(-8.5, -8.5, 8.5, 8.5);
  const glm::dvec3 l = glm::normalize(glm::dvec3(1, 0, 1)), r = glm::normalize(glm::dvec3(-1, 0, 1));
  m.normals = {l, r, r, l};
  Material mat;
  mat.ambient = glm::dvec3(0.0);
  mat.diffuse = glm::dvec3(0.8);
  add(s, m, mat);
  rg1::scene::Light light;
  light.direction = {0, 0, -1};
  s.lights.push_back(light);
  Options phong;
  phong.shading = Shading::Phong;
  const auto p = draw(s, phong);
  EXPECT_EQ(px(p, 8, 8).x, round8(0.8));
  // Gouraud interpolates the two lit colours, 0.8 / sqrt 2 at both edges.
  EXPECT_EQ(px(draw(s), 8, 8).x, spec8(0.8 / std::sqrt(2.0)));
}

TEST(Golden, CameraBasis) {
  // Right-handed world, y up, the camera looks down -z from +z: +x is right, +y is up.
  const int W = 32, H = 32;
  Scene s = persp_scene(W, H);
  add(s, quad(1, -0.5, 2, 0.5), unlit_material({1, 0, 0}));   // red at +x
  add(s, quad(-0.5, 1, 0.5, 2), unlit_material({0, 1, 0}));   // green at +y
  auto where = [&](const rg1::golden::Result& r, int ch) {
    glm::dvec2 sum(0.0);
    int n = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (px(r, x, y)[ch] == 255) {
          sum += glm::dvec2(x + 0.5, y + 0.5);
          ++n;
        }
    return n ? sum / static_cast<double>(n) : glm::dvec2(-1.0);
  };
  const auto r = draw(s);
  EXPECT_GT(where(r, 0).x, W / 2 + 4);
  EXPECT_NEAR(where(r, 0).y, H / 2, 1.0);
  EXPECT_LT(where(r, 1).y, H / 2 - 4);
  EXPECT_NEAR(where(r, 1).x, W / 2, 1.0);
  // From -z the same world shows +x on the left (and the quads' backs: no culling here).
  s.camera.eye = {0, 0, -5};
  const auto back = draw(s);
  EXPECT_LT(where(back, 0).x, W / 2 - 4);
  EXPECT_LT(where(back, 1).y, H / 2 - 4);
}

TEST(Golden, NearPlaneClippingKeepsWhatIsInFront) {
  // A floor triangle reaching behind the eye: only the part in front of the near plane is
  // drawn. In Ideal mode (no snapping) the drawn pixels are exactly those whose ray meets the
  // floor inside the triangle.
  const int W = 48, H = 48;
  Scene s = persp_scene(W, H, 5.0, 60.0);
  s.camera.near_plane = 1.0;
  const glm::dvec3 a(0, -1, -10), b(-10, -1, 15), c(10, -1, 15);  // b, c behind the eye (z > 5)
  add(s, triangle(a, b, c), unlit_material(glm::dvec3(1.0)));
  Options o = ideal();
  o.aa = rg1::scene::AAMode::None;
  const auto r = draw(s, o);
  EXPECT_EQ(r.counts.clipped, 1);
  EXPECT_GE(r.counts.setup_triangles, 1);
  const double tanh = std::tan(30.0 * kPi / 180.0);
  auto inside_xz = [&](double x, double z) {
    auto side = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 t) {
      return (q.x - p.x) * (t.y - p.y) - (q.y - p.y) * (t.x - p.x);
    };
    const glm::dvec2 A(a.x, a.z), B(b.x, b.z), C(c.x, c.z), T(x, z);
    const double s1 = side(A, B, T), s2 = side(B, C, T), s3 = side(C, A, T);
    return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
  };
  int drawn = 0;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const double xn = 2.0 * (x + 0.5) / W - 1.0, yn = 1.0 - 2.0 * (y + 0.5) / H;
      bool want = false;
      if (yn < 0.0) {
        const double d = -1.0 / (yn * tanh);
        want = d >= 1.0 && d <= 50.0 && inside_xz(xn * tanh * d, 5.0 - d);
      }
      EXPECT_EQ(!std::isnan(r.depth[y * W + x]), want) << x << "," << y;
      drawn += want;
    }
  }
  EXPECT_GT(drawn, 300);
}

}  // namespace
