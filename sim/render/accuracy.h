// The chip's image against the golden model's spec mode, judged by the error bound of
// docs/arithmetic.md ("Error bounds: chip against the golden spec mode").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/compare/metrics.h"
#include "sim/golden/golden.h"

namespace rg1::render {

// Pixels may differ by at most one LSB of the colour format, in 8-bit units: 1 for RGBA8888, 9
// for RGB565 (neighbouring 5-bit levels expand 8 or 9 apart).
int interior_bound_lsb(bool rgb565);
// At most this fraction of the pixels the golden model drew may differ at all: differences
// come only from values within the interpolator's error of a rounding boundary, both rare; a
// systematic 1 LSB error breaks it.
constexpr double kDifferingPixelFraction = 0.01;

struct Accuracy {
  Comparison cmp;                 // of the judged image: the exempt pixels carry the golden's colour
  int64_t reference_pixels = 0;   // pixels the golden model drew
  int interior_bound = 1;         // LSB (8-bit units)
  int masked_pixels = 0;          // differing pixels left out as visibility ties
  int edge_pixels = 0;            // differing pixels left out as geometric edges
  int edge_marked = 0;            // pixels the golden marked as geometric edges (differing or not)
  bool within_bound = false;
  std::string verdict;            // one line for people
};

// `ambiguous` marks where the golden model saw two surfaces within a depth LSB of each other,
// `edges` where a sample lies within the snap error of a triangle edge (golden::Result::edge);
// either may be empty. The chip may show either outcome there, so those pixels are left out and
// counted; every other pixel is held to the bound (docs/arithmetic.md, Error bounds).
Accuracy judge(const Image& chip, const Image& golden, int64_t golden_pixels_drawn, bool rgb565,
               const std::vector<uint8_t>& ambiguous = {}, const std::vector<uint8_t>& edges = {});

// The same with everything the golden model marked (its image, pixels drawn and both masks).
Accuracy judge(const Image& chip, const golden::Result& golden, bool rgb565);

}  // namespace rg1::render
