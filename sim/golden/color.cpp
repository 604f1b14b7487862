#include "sim/golden/color.h"

namespace rg1::golden {

namespace {

constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

int reduce(int c8, int max_out, bool dither, int x, int y) {
  // Dither adds (D + 1/2)/16 of an output step before truncation, so the 16 cells of the
  // matrix average to c8 * max / 255 without bias; without dither the division rounds to
  // nearest.
  if (dither) return (c8 * max_out * 32 + (2 * bayer4(x, y) + 1) * 255) / 8160;
  return (c8 * max_out * 2 + 255) / 510;
}

}  // namespace

int bayer4(int x, int y) { return kBayer[y & 3][x & 3]; }

int to_5bit(int c8, bool dither, int x, int y) { return reduce(c8, 31, dither, x, y); }
int to_6bit(int c8, bool dither, int x, int y) { return reduce(c8, 63, dither, x, y); }

int expand_5bit(int c5) { return (c5 * 255 + 15) / 31; }
int expand_6bit(int c6) { return (c6 * 255 + 31) / 63; }

void through_565(int rgb8[3], bool dither, int x, int y) {
  rgb8[0] = expand_5bit(to_5bit(rgb8[0], dither, x, y));
  rgb8[1] = expand_6bit(to_6bit(rgb8[1], dither, x, y));
  rgb8[2] = expand_5bit(to_5bit(rgb8[2], dither, x, y));
}

}  // namespace rg1::golden
