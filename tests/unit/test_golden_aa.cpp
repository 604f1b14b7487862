// Supersampling in the golden model: the sample tables, box and quincunx resolve weights, the
// scene's jitter table, and the convergence of the dense ideal reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "sim/golden/samples.h"
#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;
using rg1::scene::AAMode;

// A tiny white triangle around window point (x, y) (pixels), reaching `r` sixteenths right
// and down of it and 1/16 up and left: it holds exactly the sample positions within that box.
Mesh dot_at(int w, int h, double x, double y, double r = 2.0) {
  const double e = 1.0 / 16.0;
  return triangle(ortho_world(w, h, x - e, y - e), ortho_world(w, h, x + r * e, y - e),
                  ortho_world(w, h, x - e, y + r * e));
}

Scene dots(int w, int h, AAMode aa, std::initializer_list<glm::dvec2> at) {
  Scene s = ortho_scene(w, h);
  s.state.aa = aa;
  for (const auto& p : at) add(s, dot_at(w, h, p.x, p.y), unlit_material(glm::dvec3(1.0)));
  return s;
}

TEST(Golden, SamplePatternTables) {
  using V = std::vector<glm::ivec2>;
  EXPECT_EQ(rg1::golden::pattern_offsets(AAMode::None, {}), V({{8, 8}}));
  EXPECT_EQ(rg1::golden::pattern_offsets(AAMode::Grid2x2, {}), V({{4, 4}, {12, 4}, {4, 12}, {12, 12}}));
  EXPECT_EQ(rg1::golden::pattern_offsets(AAMode::Rotated4, {}), V({{6, 2}, {14, 6}, {2, 10}, {10, 14}}));
  EXPECT_EQ(rg1::golden::pattern_offsets(AAMode::Quincunx, {}), V({{8, 8}, {0, 0}}));
  const V g4 = rg1::golden::pattern_offsets(AAMode::Grid4x4, {});
  ASSERT_EQ(g4.size(), 16u);
  EXPECT_EQ(g4[0], glm::ivec2(2, 2));
  EXPECT_EQ(g4[5], glm::ivec2(6, 6));
  EXPECT_EQ(g4[15], glm::ivec2(14, 14));
  EXPECT_EQ(rg1::golden::pattern_offsets(AAMode::Random, {{3, 4}, {20, -1}}), V({{3, 4}, {15, 0}}));
  EXPECT_EQ(rg1::golden::pattern_offsets(AAMode::Random, {}), V({{8, 8}}));
}

TEST(Golden, QuincunxResolveWeights) {
  // One corner sample (window (4, 4): pixel (4, 4)'s top-left, read by pixels (3..4, 3..4))
  // and one centre sample (pixel (1, 1)) covered, on black: those corner pixels get
  // (4*0 + 255 + 3*0 + 4) / 8 = 32, the centre pixel (4*255 + 4) / 8 = 128.
  const Scene s = dots(8, 8, AAMode::Quincunx, {{4.0, 4.0}, {1.5, 1.5}});
  const auto r = draw(s);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      int want = 0;
      if ((x == 3 || x == 4) && (y == 3 || y == 4)) want = 32;
      if (x == 1 && y == 1) want = 128;
      EXPECT_EQ(px(r, x, y).x, want) << x << "," << y;
    }
  }
  EXPECT_EQ(r.counts.samples_covered, 2);
  Options o = ideal();
  o.aa = AAMode::Quincunx;  // the same weights in double: 1/8 and 1/2 of 255
  const auto ri = draw(s, o);
  EXPECT_EQ(px(ri, 3, 4).x, round8(0.125));
  EXPECT_EQ(px(ri, 1, 1).x, round8(0.5));
  // Fully covered: (8 * 255 + 4) / 8 = 255, also in the last column and row.
  Scene full = ortho_scene(8, 8);
  full.state.aa = AAMode::Quincunx;
  add(full, quad(-10, -10, 10, 10), unlit_material(glm::dvec3(1.0)));
  EXPECT_EQ(px(draw(full), 0, 0).x, 255);
  EXPECT_EQ(px(draw(full), 7, 7).x, 255);
}

TEST(Golden, QuincunxClampsTheCornersAtTheRightAndBottomEdge) {
  // Two samples per pixel: the last column has no corner samples to its right and reads its
  // own column's instead. The corner of pixel (7, 2) alone: pixels (7, 1) and (7, 2) read it
  // twice, (2*255 + 4) / 8 = 64; pixels (6, 1) and (6, 2) once, 32.
  const auto r = draw(dots(8, 8, AAMode::Quincunx, {{7.0, 2.0}}));
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      int want = 0;
      if (x == 7 && (y == 1 || y == 2)) want = 64;
      if (x == 6 && (y == 1 || y == 2)) want = 32;
      EXPECT_EQ(px(r, x, y).x, want) << x << "," << y;
    }
  }
  // The same at the bottom edge: the corner of pixel (3, 7).
  const auto b = draw(dots(8, 8, AAMode::Quincunx, {{3.0, 7.0}}));
  EXPECT_EQ(px(b, 3, 7).x, 64);
  EXPECT_EQ(px(b, 2, 7).x, 64);
  EXPECT_EQ(px(b, 3, 6).x, 32);
  EXPECT_EQ(px(b, 2, 6).x, 32);
}

TEST(Golden, SupersampledRgb565IsResolvedInto565) {
  // Samples are written in RGB565; the resolve writes the display pixel in RGB565 again (with
  // the dither at the pixel). Half white, half black in 2x2: (2*255 + 2*0 + 2) / 4 = 128 ->
  // c5 = 16 -> 132 without dither.
  Scene s = ortho_scene(8, 8);
  s.state.aa = AAMode::Grid2x2;
  s.state.color_format = rg1::scene::ColorFormat::RGB565;
  s.state.dither = false;
  add(s, quad(-10, -10, 0.0 - 4.0 + 2.5, 10), unlit_material(glm::dvec3(1.0)));  // edge at window x = 2.5
  EXPECT_EQ(px(draw(s), 2, 0), glm::ivec3(132, 130, 132));  // c6 = 32 -> 129.5 -> 130
  // With dither the value is dithered twice: c8 = 98 at D = 15 gives c5 = 12 (99) in 1x, but
  // the resolve's second dither of 99 lands on 13 (107). A documented artefact.
  Scene c = ortho_scene(8, 8);
  c.state.color_format = rg1::scene::ColorFormat::RGB565;
  c.state.dither = true;
  add(c, quad(-10, -10, 10, 10), unlit_material(glm::dvec3(98.0 / 255.0)));
  EXPECT_EQ(px(draw(c), 0, 3).x, 99);
  c.state.aa = AAMode::Grid2x2;
  EXPECT_EQ(px(draw(c), 0, 3).x, 107);
}

TEST(Golden, BoxResolveWeights) {
  // Grid 2x2: the sample at (4, 4)/16 of pixel (1, 1) alone: (255 + 2) / 4 = 64.
  auto r = draw(dots(8, 8, AAMode::Grid2x2, {{1.25, 1.25}}));
  EXPECT_EQ(px(r, 1, 1).x, 64);
  EXPECT_EQ(r.counts.samples_covered, 1);
  // Two of the four: (510 + 2) / 4 = 128.
  r = draw(dots(8, 8, AAMode::Grid2x2, {{1.25, 1.25}, {1.75, 1.75}}));
  EXPECT_EQ(px(r, 1, 1).x, 128);
  // Grid 4x4: one of sixteen, (255 + 8) / 16 = 16.
  r = draw(dots(8, 8, AAMode::Grid4x4, {{2.125, 3.875}}));
  EXPECT_EQ(px(r, 2, 3).x, 16);
  EXPECT_EQ(r.counts.samples_covered, 1);
  // Rotated: the sample at (14, 6)/16.
  r = draw(dots(8, 8, AAMode::Rotated4, {{5.875, 2.375}}));
  EXPECT_EQ(px(r, 5, 2).x, 64);
  EXPECT_EQ(r.counts.samples_covered, 1);
}

TEST(Golden, RandomPatternUsesTheSceneJitterTable) {
  // Three samples: (255 + 1) / 3 = 85 for the one at (1, 1)/16 of pixel (2, 2).
  Scene s = dots(8, 8, AAMode::Random, {{2.0 + 1.0 / 16.0, 2.0 + 1.0 / 16.0}});
  s.state.jitter = {{1, 1}, {8, 8}, {15, 15}};
  auto r = draw(s);
  EXPECT_EQ(px(r, 2, 2).x, 85);
  // Move that entry of the table and the dot misses every sample.
  s.state.jitter[0] = {9, 1};
  r = draw(s);
  EXPECT_EQ(px(r, 2, 2).x, 0);
  EXPECT_EQ(r.counts.samples_covered, 0);
}

TEST(Golden, RotatedGridSeesFourStepsOnAVerticalEdge) {
  // A vertical edge swept across pixel (3, 0) in 1/16 steps: the rotated grid has a sample in
  // every column quarter (5 coverage levels), the 2x2 grid only two columns (3 levels).
  for (AAMode aa : {AAMode::Rotated4, AAMode::Grid2x2}) {
    std::set<int> levels;
    for (int k = 0; k <= 16; ++k) {
      Scene s = ortho_scene(8, 8);
      s.state.aa = aa;
      const double edge = 3.0 + k / 16.0 + 1.0 / 32.0;
      add(s, quad(-10, -10, edge - 4.0, 10), unlit_material(glm::dvec3(1.0)));
      levels.insert(px(draw(s), 3, 0).x);
    }
    EXPECT_EQ(levels.size(), aa == AAMode::Rotated4 ? 5u : 3u);
  }
}

// High-contrast edges at many angles: a rotated white square and a thin bar on black, plus a
// lit sphere for the smooth parts.
Scene edge_scene(int w, int h) {
  Scene s = ortho_scene(w, h);
  s.global_ambient = glm::dvec3(0.1);
  rg1::scene::Light l;
  l.direction = glm::normalize(glm::dvec3(-1, -1, -2));
  s.lights.push_back(l);
  rg1::scene::Transform t;
  t.rotate_deg = {0, 0, 17};
  add(s, quad(-20, -20, 4, 4), unlit_material(glm::dvec3(1.0)), t);
  rg1::scene::Transform bar;
  bar.rotate_deg = {0, 0, -61};
  bar.translate = {8, 8, 1};
  add(s, quad(-25, -0.4, 25, 0.4), unlit_material({1, 0.5, 0}), bar);
  rg1::scene::Transform ball;
  ball.translate = {14, -12, -2};
  ball.scale = glm::dvec3(8.0);
  add(s, sphere(12, 24), Material{}, ball);
  return s;
}

TEST(Golden, IdealReferenceConverges) {
  // The dense reference's own error: each doubling of the samples per axis at least halves its
  // mean difference to the next, and at 8x8 (the default) it is within 0.25 LSB of 16x16 on
  // average. (Measured on this scene: 4 vs 8 0.41, 8 vs 16 0.16, 16 vs 32 0.05 LSB.)
  const Scene s = edge_scene(64, 64);
  const auto r4 = draw(s, ideal(4)), r8 = draw(s, ideal(8)), r16 = draw(s, ideal(16)),
             r32 = draw(s, ideal(32));
  const double d48 = mean_abs_diff(r4.image, r8.image), d816 = mean_abs_diff(r8.image, r16.image),
               d1632 = mean_abs_diff(r16.image, r32.image);
  std::printf("ideal convergence, mean |diff| in LSB: 4v8 %.4f  8v16 %.4f  16v32 %.4f\n", d48, d816, d1632);
  EXPECT_LT(d816, 0.25);
  EXPECT_LT(d816, 0.6 * d48);
  EXPECT_LT(d1632, 0.6 * d816);
}

TEST(Golden, SupersamplingReducesTheErrorAgainstTheIdeal) {
  const Scene s = edge_scene(64, 64);
  const auto ref = draw(s, ideal(16));
  auto err = [&](AAMode aa) {
    Options o;
    o.aa = aa;
    return mean_abs_diff(draw(s, o).image, ref.image);
  };
  const double e1 = err(AAMode::None), e4 = err(AAMode::Grid2x2), er = err(AAMode::Rotated4),
               e16 = err(AAMode::Grid4x4), eq = err(AAMode::Quincunx);
  std::printf("spec error vs ideal 16x16, LSB: 1x %.3f 2x2 %.3f rot4 %.3f 4x4 %.3f quincunx %.3f\n", e1, e4,
              er, e16, eq);
  EXPECT_LT(e4, 0.7 * e1);
  EXPECT_LT(er, 0.7 * e1);
  EXPECT_LT(e16, 0.7 * e4);
  EXPECT_LT(eq, e1);
}

}  // namespace
