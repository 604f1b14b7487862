// The colour tables (rtl_model/core/color_tables.h) that the span loops and the resolve core
// pack and expand with: every entry equals the color.h function it stands for, at every dither
// position, so a lookup is the function on its whole domain.
#include <gtest/gtest.h>

#include "rtl_model/core/color.h"
#include "rtl_model/core/color_tables.h"

using namespace rg1::core;

TEST(ColorTables, PackEqualsPack565ForEveryChannelValueAndDitherPosition) {
  const ColorTables& t = color_tables();
  for (bool dither : {false, true})
    for (int y = 0; y < 8; ++y)
      for (int x = -4; x < 8; ++x)  // x & 3 as pack565 takes it, negative x included
        for (uint32_t c = 0; c < 256; ++c) {
          const int row = ColorTables::row(dither, x, y);
          ASSERT_EQ(t.pack565(c, 255 - c, c ^ 0x5A, row), pack565(c, 255 - c, c ^ 0x5A, dither, x, y))
              << "c " << c << " at (" << x << ", " << y << ") dither " << dither;
          ASSERT_EQ(t.n5[row][c], to_n_bits(c, 31, dither, x, y));
          ASSERT_EQ(t.n6[row][c], to_n_bits(c, 63, dither, x, y));
        }
}

TEST(ColorTables, UnpackEqualsUnpack565ForEveryPixel) {
  const ColorTables& t = color_tables();
  for (uint32_t p = 0; p < 65536; ++p) {
    uint8_t want[3];
    unpack565(static_cast<uint16_t>(p), want);
    uint32_t got[3];
    t.unpack565(static_cast<uint16_t>(p), got);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(got[k], want[k]) << "pixel " << p << " channel " << k;
  }
}

TEST(Color, ToNBitsByMultiplyIsToNBits) {
  // Every input the span lanes give it: each channel value, both widths, every dither threshold
  // and no dither.
  for (bool dither : {false, true})
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        for (uint32_t n : {31u, 63u})
          for (uint32_t c = 0; c < 256; ++c) {
            const uint32_t b = dither_bias(dither, kBayer4[y & 3][x & 3]);
            ASSERT_EQ(to_n_bits_by_multiply(c, n, b), to_n_bits(c, n, dither, x, y))
                << "c " << c << " n " << n << " at (" << x << ", " << y << ") dither " << dither;
          }
  // And the division it stands for on the whole range the comment in color.h claims.
  for (uint32_t m = 0; m < (1u << 14); ++m) ASSERT_EQ((m * kDiv255Mul) >> kDiv255Shift, m / 255) << m;
}
