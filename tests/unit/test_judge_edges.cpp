// JudgeEdges: the chip-vs-golden judge leaves out the pixels the geometry makes uncertain (the
// golden model's Result::edge) and only those; colour contrast plays no part.
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

using namespace rg1;

namespace {

// An orthographic 64x48 view where one world unit is one pixel: window x = x, window y = 48 - y.
std::string flat_scene(const std::string& positions, const std::string& extra_state = "") {
  return R"({ "viewport": {"width": 64, "height": 48},
    "camera": {"eye": [32, 24, 10], "target": [32, 24, 0], "orthographic": true, "ortho_height": 48, "near": 1, "far": 20},
    "global_ambient": [1, 1, 1], "lights": [],
    "state": {"cull": "none", "clear_color": [0.5, 0.5, 0.5])" + extra_state + R"(},
    "objects": [{"mesh": {"positions": [)" + positions + R"(], "indices": [0, 1, 2]},
      "material": {"ambient": [0.53, 0.5, 0.5], "diffuse": [0, 0, 0]}}] })";
}

std::string point(double x, double y) {
  std::ostringstream o;
  o.precision(17);
  o << "[" << x << ", " << y << ", 0]";
  return o.str();
}

}  // namespace

TEST(JudgeEdges, OneSnapStepChangesOnlyMarkedPixels) {
  // Each vertex moved by one 1/16-pixel step in x and y (what a vertex near a rounding boundary
  // can do between chip and golden) may change a pixel only where the golden marked an edge.
  // The triangle is grey on grey (contrast 8 LSB), so the old contrast rule would see no edge.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-8, 72);
  std::uniform_int_distribution<int> step(-1, 1);
  int changed = 0, marked_total = 0;
  for (int n = 0; n < 200; ++n) {
    double x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = std::floor(u(rng) * 16) / 16 + 1.0 / 64;  // off the snap grid's rounding points
      y[k] = std::floor(u(rng) * 16) / 16 + 1.0 / 64;
    }
    std::string a, b;
    for (int k = 0; k < 3; ++k) {
      a += (k ? ", " : "") + point(x[k], y[k]);
      b += (k ? ", " : "") + point(x[k] + step(rng) / 16.0, y[k] + step(rng) / 16.0);
    }
    const golden::Result ga = golden::render(scene::parse_scene(flat_scene(a), "a.json", ""), golden::Options{});
    const golden::Result gb = golden::render(scene::parse_scene(flat_scene(b), "b.json", ""), golden::Options{});
    ASSERT_EQ(ga.edge.size(), 64u * 48u);
    for (size_t i = 0; i < ga.edge.size(); ++i) {
      marked_total += ga.edge[i];
      const bool differs = ga.image.rgba[4 * i] != gb.image.rgba[4 * i];
      if (!differs) continue;
      ++changed;
      EXPECT_TRUE(ga.edge[i]) << "triangle " << n << " pixel " << i % 64 << "," << i / 64 << " changed unmarked: " << a << " / " << b;
    }
  }
  EXPECT_GT(changed, 100);  // the steps did move coverage
  // The band is narrow: a small part of the 200 images of 64x48.
  EXPECT_LT(marked_total, 200 * 64 * 48 / 10);
}

TEST(JudgeEdges, LeavesOutMarkedPixelsAndHoldsEveryOtherToOneLsb) {
  const scene::Scene s = scene::parse_scene(flat_scene(point(4.3, 4.1) + ", " + point(60.2, 9.7) + ", " + point(20.6, 44.4)), "t.json", "");
  const golden::Result g = golden::render(s, golden::Options{});
  size_t marked = 0, first_marked = 0, first_plain = 0;
  for (size_t i = 0; i < g.edge.size(); ++i) {
    if (g.edge[i] && !marked++) first_marked = i;
    if (!g.edge[i] && !first_plain && i > 0) first_plain = i;
  }
  ASSERT_GT(marked, 0u);
  Image chip = g.image;
  chip.rgba[4 * first_marked] = static_cast<uint8_t>(chip.rgba[4 * first_marked] ^ 0x80);  // a coverage flip on an edge
  render::Accuracy a = render::judge(chip, g, false);
  EXPECT_TRUE(a.within_bound) << a.verdict;
  EXPECT_EQ(a.edge_pixels, 1);
  EXPECT_EQ(a.edge_marked, static_cast<int>(marked));
  // The same 8 LSB anywhere off the marked band fails, however low the contrast there.
  chip.rgba[4 * first_plain] = static_cast<uint8_t>(chip.rgba[4 * first_plain] + 8);
  a = render::judge(chip, g, false);
  EXPECT_FALSE(a.within_bound) << a.verdict;
}

TEST(JudgeEdges, SpinningCubeAtTheReportedRotationPasses) {
  // Issue 12 item 4: the cube of scenes/spin.json in RGBA8888 at rotate_deg [357.2, 1488, 148.8].
  const scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/tests/scenes/good/spin_cube_low_contrast_edge.json");
  const render::RenderResult chip = render::render_scene(s, {});
  const golden::Result g = golden::render(s, golden::Options{});
  const render::Accuracy a = render::judge(chip.frames.back(), g, false);
  EXPECT_TRUE(a.within_bound) << a.verdict;
  EXPECT_GT(a.edge_marked, 0);
}

TEST(JudgeEdges, SupersampledEdgesAreMarkedToo) {
  // Under 4x rotated-grid supersampling a pixel is uncertain when any of its samples is.
  const scene::Scene s = scene::parse_scene(flat_scene(point(4.3, 4.1) + ", " + point(60.2, 9.7) + ", " + point(20.6, 44.4),
                                                       R"(, "aa": "rotated4")"),
                                            "aa.json", "");
  const golden::Result g = golden::render(s, golden::Options{});
  const render::RenderResult chip = render::render_scene(s, {});
  ASSERT_EQ(g.edge.size(), 64u * 48u);
  size_t marked = 0;
  for (uint8_t m : g.edge) marked += m;
  EXPECT_GT(marked, 0u);
  const render::Accuracy a = render::judge(chip.frames.back(), g, false);
  EXPECT_TRUE(a.within_bound) << a.verdict;
}
