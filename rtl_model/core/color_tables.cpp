#include "rtl_model/core/color_tables.h"

namespace rg1::core {

namespace {

ColorTables build() {
  ColorTables t{};
  for (int row = 0; row <= ColorTables::kNoDither; ++row) {
    // A pixel whose threshold is `row`: kBayer4[y][x] == row for some (x, y) in the 4x4 cell.
    int x = 0, y = 0;
    const bool dither = row != ColorTables::kNoDither;
    if (dither) {
      for (int yy = 0; yy < 4; ++yy)
        for (int xx = 0; xx < 4; ++xx)
          if (kBayer4[yy][xx] == row) x = xx, y = yy;
    }
    for (uint32_t c = 0; c < 256; ++c) {
      t.n5[row][c] = static_cast<uint8_t>(to_n_bits(c, 31, dither, x, y));
      t.n6[row][c] = static_cast<uint8_t>(to_n_bits(c, 63, dither, x, y));
    }
  }
  for (uint32_t v = 0; v < 64; ++v) {
    uint8_t rgb[3];
    unpack565(static_cast<uint16_t>((v & 31u) << 11 | v << 5), rgb);
    if (v < 32) t.from5[v] = rgb[0];
    t.from6[v] = rgb[1];
  }
  return t;
}

}  // namespace

const ColorTables& color_tables() {
  static const ColorTables t = build();
  return t;
}

}  // namespace rg1::core
