// Colour output in the golden model: RGBA8888, RGB565 with and without the ordered dither, the
// clear colour, and the float output.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;
using rg1::scene::ColorFormat;

// The contract's Bayer matrix, transcribed: row y mod 4, column x mod 4.
constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

Scene constant(int c8, ColorFormat fmt, bool dither) {
  Scene s = ortho_scene(16, 16);
  s.state.color_format = fmt;
  s.state.dither = dither;
  add(s, quad(-10, -10, 10, 10), unlit_material(glm::dvec3(c8 / 255.0)));
  return s;
}

TEST(Golden, Rgb565WithoutDither) {
  // 100: c5 = (100*62 + 255) / 510 = 12 -> (12*255 + 15) / 31 = 99; c6 = (100*126 + 255) / 510
  // = 25 -> (25*255 + 31) / 63 = 101.
  const auto r = draw(constant(100, ColorFormat::RGB565, false));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ASSERT_EQ(px(r, x, y), glm::ivec3(99, 101, 99));
  // The extremes survive.
  EXPECT_EQ(px(draw(constant(255, ColorFormat::RGB565, false)), 3, 3), glm::ivec3(255, 255, 255));
  EXPECT_EQ(px(draw(constant(0, ColorFormat::RGB565, false)), 3, 3), glm::ivec3(0, 0, 0));
}

TEST(Golden, DitherPatternOnAConstantColour) {
  const int c8 = 100;
  const auto r = draw(constant(c8, ColorFormat::RGB565, true));
  std::set<int> reds;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const int d = kBayer[y % 4][x % 4];
      const int c5 = (c8 * 31 * 32 + (2 * d + 1) * 255) / 8160, c6 = (c8 * 63 * 32 + (2 * d + 1) * 255) / 8160;
      const glm::ivec3 want((c5 * 255 + 15) / 31, (c6 * 255 + 31) / 63, (c5 * 255 + 15) / 31);
      ASSERT_EQ(px(r, x, y), want) << x << "," << y;
      reds.insert(px(r, x, y).x);
    }
  }
  EXPECT_EQ(reds.size(), 2u);  // 12 and 13 in five bits
  // Averaged over one 4x4 tile the (unbiased) dither reproduces c8 * 31 / 255 to within 1/32
  // of a step, for every level.
  for (int level = 0; level < 256; ++level) {
    double sum5 = 0.0;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) sum5 += (level * 31 * 32 + (2 * kBayer[y][x] + 1) * 255) / 8160;
    EXPECT_LE(std::fabs(sum5 / 16.0 - level * 31.0 / 255.0), 1.0 / 32.0 + 1e-12) << level;
  }
  // Literal spots of the pattern: c8 * 31 / 255 = 12.157, so D = 0 at (0, 0) gives 12 -> 99 and
  // D = 15 at (0, 3) gives 13 -> 107.
  EXPECT_EQ(px(r, 0, 0).x, 99);
  EXPECT_EQ(px(r, 0, 3).x, 107);
  EXPECT_EQ(px(r, 4, 7).x, 107);
}

TEST(Golden, Rgba8888KeepsEveryLevel) {
  for (int c8 : {0, 1, 17, 127, 128, 254, 255}) {
    EXPECT_EQ(px(draw(constant(c8, ColorFormat::RGBA8888, true)), 5, 5), glm::ivec3(c8)) << c8;
  }
}

TEST(Golden, ClearColourIsOneConstantWord) {
  // The clear colour is rounded to 8 bits and converted to the buffer format once: a constant
  // fill, not dithered (RGB565 100 -> c5 12 -> 99, c6 25 -> 101 everywhere).
  Scene s = ortho_scene(8, 8);
  s.state.clear_color = glm::dvec3(100.0 / 255.0);
  s.state.color_format = ColorFormat::RGBA8888;
  EXPECT_EQ(px(draw(s), 0, 0), glm::ivec3(100));
  s.state.color_format = ColorFormat::RGB565;
  s.state.dither = true;
  const auto r = draw(s);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) ASSERT_EQ(px(r, x, y), glm::ivec3(99, 101, 99)) << x << "," << y;
  EXPECT_EQ(r.image.at(0, 0)[3], 255);
}

TEST(Golden, FloatOutputAndIdeal565) {
  Scene s = constant(0, ColorFormat::RGB565, true);
  s.objects[0].material = unlit_material({0.44, 0.3, 0.123});
  Options o = ideal(2);
  o.want_linear_rgb = true;
  const auto r = draw(s, o);
  ASSERT_EQ(r.linear_rgb.size(), 16u * 16u * 3u);
  EXPECT_FLOAT_EQ(r.linear_rgb[0], 0.44f);
  EXPECT_FLOAT_EQ(r.linear_rgb[1], 0.3f);
  EXPECT_FLOAT_EQ(r.linear_rgb[2], 0.123f);
  EXPECT_EQ(px(r, 0, 0), glm::ivec3(112, 77, 31));  // Ideal ignores the scene's 565 ...
  o.color = ColorFormat::RGB565;                   // ... unless asked
  o.dither = false;
  const auto q = draw(s, o);
  EXPECT_EQ(px(q, 0, 0).x, ((112 * 62 + 255) / 510 * 255 + 15) / 31);
  Options spec;
  spec.want_linear_rgb = true;
  spec.color = ColorFormat::RGBA8888;
  EXPECT_FLOAT_EQ(draw(s, spec).linear_rgb[0], 112.0f / 255.0f);
}

}  // namespace
