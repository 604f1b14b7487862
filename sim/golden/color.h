// Colour write and read-back (docs/arithmetic.md, "Colour").
#pragma once

#include <cstdint>

namespace rg1::golden {

// The 4x4 Bayer matrix, indexed [y mod 4][x mod 4].
int bayer4(int x, int y);

// 8-bit channel to 5 or 6 bits, with or without the ordered dither at (x, y).
int to_5bit(int c8, bool dither, int x, int y);
int to_6bit(int c8, bool dither, int x, int y);

// 5 or 6 bits back to 8 (read-back, PNG).
int expand_5bit(int c5);
int expand_6bit(int c6);

// What an 8-bit colour reads back as after a write in RGB565 at (x, y).
void through_565(int rgb8[3], bool dither, int x, int y);

}  // namespace rg1::golden
