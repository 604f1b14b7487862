// Colour write: packing to RGBA8888 or RGB565 with the 4x4 ordered dither, and the expansion
// used by readback (docs/arithmetic.md, Colour).
#pragma once

#include <cstdint>

namespace rg1::core {

inline constexpr uint8_t kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

// Bytes per colour sample.
inline uint32_t color_bytes(bool rgb565) { return rgb565 ? 2u : 4u; }

inline uint32_t pack8888(uint32_t r, uint32_t g, uint32_t b) {
  return r | (g << 8) | (b << 16) | 0xFF000000u;
}

inline uint32_t to_n_bits(uint32_t c8, uint32_t max_n, bool dither, int x, int y) {
  if (!dither) return (c8 * max_n * 2 + 255) / 510;
  // floor(c8 * max_n / 255 + (D + 1/2) / 16): the half step keeps the dither unbiased.
  const uint32_t d = kBayer4[y & 3][x & 3];
  return (c8 * max_n * 32 + (2 * d + 1) * 255) / 8160;
}

// to_n_bits() without a division, for loops that can neither divide nor look up (the span lanes,
// span_simd.h). Dithered, (32 c n + (2 D + 1) 255) / 8160 is floor((c n + b) / 255) with
// b = floor((2 D + 1) 255 / 32), because 8160 = 32·255 and c n is an integer; undithered,
// (2 c n + 255) / 510 is the same with b = 127. c n + b < 2^14 for n <= 63, and for every m below
// 2^14 floor(m / 255) = (m · 16449) >> 22: 16449 = ceil(2^22 / 255) exceeds 2^22 / 255 by
// 191/255, so m · 16449 / 2^22 exceeds m / 255 by m · 191 / (255 · 2^22), less than the 1/255 a
// quotient needs to move while m · 191 < 2^22 (Color.ToNBitsByMultiplyIsToNBits checks every input).
inline constexpr uint32_t kDiv255Mul = 16449;
inline constexpr int kDiv255Shift = 22;
constexpr uint32_t dither_bias(bool dither, uint32_t d) { return dither ? (2 * d + 1) * 255 / 32 : 127; }
inline uint32_t to_n_bits_by_multiply(uint32_t c8, uint32_t max_n, uint32_t bias) {
  return ((c8 * max_n + bias) * kDiv255Mul) >> kDiv255Shift;
}

inline uint16_t pack565(uint32_t r, uint32_t g, uint32_t b, bool dither, int x, int y) {
  return static_cast<uint16_t>((to_n_bits(r, 31, dither, x, y) << 11) |
                               (to_n_bits(g, 63, dither, x, y) << 5) | to_n_bits(b, 31, dither, x, y));
}

inline void unpack565(uint16_t p, uint8_t rgb[3]) {
  const uint32_t r = p >> 11, g = (p >> 5) & 63u, b = p & 31u;
  rgb[0] = static_cast<uint8_t>((r * 255 + 15) / 31);
  rgb[1] = static_cast<uint8_t>((g * 255 + 31) / 63);
  rgb[2] = static_cast<uint8_t>((b * 255 + 15) / 31);
}

// Interpolated 8.8 colour plus extra fraction bits to 8 bits, rounded half up, clamped.
inline uint32_t color_from_plane(int64_t v) {
  const int64_t r = (v + (int64_t{1} << 23)) >> 24;
  return static_cast<uint32_t>(r < 0 ? 0 : (r > 255 ? 255 : r));
}

}  // namespace rg1::core
