// Colour write's RGB565 packing (to_n_bits) and readback's expansion (unpack565) as tables, for
// the loops that pack or expand every sample of a span or a frame (span_kernel.cpp,
// resolve_unit.cpp). Each entry is the function of its index, computed once from color.h, so a
// lookup is the function exactly; the functions stay the definition (docs/arithmetic.md).
#pragma once

#include <cstdint>

#include "rtl_model/core/color.h"

namespace rg1::core {

struct ColorTables {
  // Row of the 4x4 ordered dither's threshold D (0..15), or kNoDither for undithered packing:
  // n5[row][c8] = to_n_bits(c8, 31, ...), n6[row][c8] = to_n_bits(c8, 63, ...), c8 in 0..255.
  static constexpr int kNoDither = 16;
  uint8_t n5[17][256];
  uint8_t n6[17][256];
  // unpack565's channel expansions: 5 bits (red, blue) and 6 bits (green) to 8.
  uint8_t from5[32];
  uint8_t from6[64];

  // The table row for the sample at (x, y).
  static int row(bool dither, int x, int y) { return dither ? kBayer4[y & 3][x & 3] : kNoDither; }
  // pack565(r, g, b, dither, x, y) for channels in 0..255, with row = row(dither, x, y).
  uint16_t pack565(uint32_t r, uint32_t g, uint32_t b, int row) const {
    return static_cast<uint16_t>(n5[row][r] << 11 | n6[row][g] << 5 | n5[row][b]);
  }
  void unpack565(uint16_t p, uint32_t rgb[3]) const {
    rgb[0] = from5[p >> 11];
    rgb[1] = from6[(p >> 5) & 63u];
    rgb[2] = from5[p & 31u];
  }
};

// Built on first use (thread-safe), then shared.
const ColorTables& color_tables();

}  // namespace rg1::core
