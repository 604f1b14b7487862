// ZUnit and ColorWrite: depth functions and the colour formats of docs/arithmetic.md.
#include <gtest/gtest.h>

#include "rtl_model/core/color.h"
#include "rtl_model/core/zunit.h"

using namespace rg1::core;

TEST(ZUnit, CompareFunctions) {
  struct Case {
    DepthFunc f;
    bool lt, eq, gt;
  } cases[] = {{DepthFunc::Never, false, false, false},       {DepthFunc::Less, true, false, false},
               {DepthFunc::Equal, false, true, false},        {DepthFunc::LessEqual, true, true, false},
               {DepthFunc::Greater, false, false, true},      {DepthFunc::NotEqual, true, false, true},
               {DepthFunc::GreaterEqual, false, true, true},  {DepthFunc::Always, true, true, true}};
  for (const Case& c : cases) {
    EXPECT_EQ(depth_pass(c.f, 10, 11), c.lt);
    EXPECT_EQ(depth_pass(c.f, 11, 11), c.eq);
    EXPECT_EQ(depth_pass(c.f, 12, 11), c.gt);
  }
}

TEST(ZUnit, PlaneToDepthRoundsAndClamps) {
  EXPECT_EQ(depth_from_plane(int64_t{65535} << 24, false), 65535u);
  EXPECT_EQ(depth_from_plane(int64_t{70000} << 24, false), 65535u);
  EXPECT_EQ(depth_from_plane(-5, false), 0u);
  EXPECT_EQ(depth_from_plane((int64_t{100} << 24) + (int64_t{1} << 23), false), 101u);  // half up
  EXPECT_EQ(depth_from_plane((int64_t{100} << 24) + (int64_t{1} << 23) - 1, false), 100u);
  EXPECT_EQ(depth_from_plane(int64_t{0xFFFFFF} << 24, true), 0xFFFFFFu);
}

TEST(ColorWrite, Pack8888) { EXPECT_EQ(pack8888(1, 2, 3), 0xFF030201u); }

TEST(ColorWrite, Rgb565WithoutDitherRoundsToNearest) {
  for (uint32_t c = 0; c < 256; ++c) {
    const uint32_t r5 = to_n_bits(c, 31, false, 0, 0);
    EXPECT_LE(std::abs(static_cast<double>(r5) - c * 31.0 / 255.0), 0.5 + 1e-9) << c;
  }
}

TEST(ColorWrite, DitherAveragesToTheTrueValue) {
  // Over a 4x4 tile the dithered 5-bit values average to c * 31 / 255 within 1/32.
  for (uint32_t c = 0; c < 256; ++c) {
    double sum = 0;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) sum += to_n_bits(c, 31, true, x, y);
    EXPECT_NEAR(sum / 16.0, c * 31.0 / 255.0, 1.0 / 32.0 + 1e-9) << c;
  }
  EXPECT_EQ(to_n_bits(255, 31, true, 3, 3), 31u);
  EXPECT_EQ(to_n_bits(0, 31, true, 3, 0), 0u);
}

TEST(ColorWrite, DitherPatternIsTheBayerMatrix) {
  // c = 4 is 0.486 of a 5-bit step: level 1 where (D + 1/2) / 16 >= 0.514, D >= 8.
  const uint32_t c = 4;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(to_n_bits(c, 31, true, x, y), kBayer4[y][x] >= 8 ? 1u : 0u) << x << "," << y;
}

TEST(ColorWrite, Expand) {
  uint8_t rgb[3];
  unpack565(0xFFFF, rgb);
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 255);
  unpack565(0, rgb);
  EXPECT_EQ(rgb[2], 0);
  for (uint32_t c = 0; c < 256; ++c) {  // 8 -> 5 -> 8 moves a value by at most half a step
    unpack565(pack565(c, c, c, false, 0, 0), rgb);
    EXPECT_LE(std::abs(int(rgb[0]) - int(c)), 5) << c;
    EXPECT_LE(std::abs(int(rgb[1]) - int(c)), 3) << c;
  }
}

TEST(Interp, Rounding) {
  // 8.8 colour with 16 more fraction bits: half up at .5 of an 8-bit LSB, clamped to 0..255.
  EXPECT_EQ(color_from_plane(int64_t{100} << 24), 100u);
  EXPECT_EQ(color_from_plane((int64_t{100} << 24) + (int64_t{1} << 23)), 101u);
  EXPECT_EQ(color_from_plane((int64_t{100} << 24) + (int64_t{1} << 23) - 1), 100u);
  EXPECT_EQ(color_from_plane(-(int64_t{1} << 30)), 0u);
  EXPECT_EQ(color_from_plane(int64_t{300} << 24), 255u);
}
