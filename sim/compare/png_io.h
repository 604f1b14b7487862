// PNG files <-> rg1::Image (8-bit RGBA, row 0 at the top).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/compare/image.h"

namespace rg1 {

// Largest image read_png accepts, in pixels (8192 x 8192, 256 MiB of RGBA). A corrupt or hostile
// header can claim up to 2^31 x 2^31 pixels; refusing it up front turns what would be a huge
// allocation (or an OOM kill) into an ordinary error.
inline constexpr long long kMaxPngPixels = 8192LL * 8192LL;

// Writes `img` as an 8-bit RGBA, non-interlaced PNG. The alpha channel is written as stored.
// Throws std::runtime_error (message starts with the path) if the image is malformed (negative
// or zero size, rgba.size() != width * height * 4) or the file cannot be written; a partly
// written regular file is removed (a device or other special file is left alone).
void write_png(const std::string& path, const Image& img);

// The same PNG in memory (for data: URIs in the HTML report). Throws std::runtime_error for a
// malformed image or an encoder failure.
std::vector<uint8_t> encode_png(const Image& img);

// Reads any valid PNG (greyscale, grey+alpha, RGB, RGBA, palette; 1..16 bits; interlaced or not)
// and converts it to 8-bit RGBA:
//   - palette and low-bit greyscale are expanded; greyscale is replicated to R, G, B;
//   - a tRNS chunk becomes alpha; images without alpha get A = 255;
//   - 16-bit samples become round(v * 255 / 65535) (not the high byte, so 0x00FF reads as 1);
//   - sample values are taken as stored: gAMA, cHRM, sRGB and iCCP are ignored, because the tool
//     compares framebuffer values, not displayed colours.
// Throws std::runtime_error whose message starts with the path and says what is wrong: the file
// cannot be opened or read, it is not a PNG (bad signature), it is truncated, a chunk is corrupt
// (libpng's message), or it is larger than kMaxPngPixels.
Image read_png(const std::string& path);

}  // namespace rg1
