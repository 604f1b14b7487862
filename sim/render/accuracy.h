// The chip's image against the golden model's spec mode, judged by the error bound of
// docs/arithmetic.md ("Error bounds: chip against the golden spec mode").
#pragma once

#include <string>

#include "sim/compare/metrics.h"

namespace rg1::render {

// Interior pixels may differ by at most this many 8-bit LSBs per channel.
constexpr int kInteriorBoundLsb = 1;
// Edge pixels whose coverage moved may differ by anything, but there may be at most this
// fraction of the pixels the golden model drew.
constexpr double kEdgePixelFraction = 0.01;

struct Accuracy {
  Comparison cmp;
  int64_t reference_pixels = 0;   // pixels the golden model drew
  int edge_pixels_over = 0;       // edge pixels beyond the interior bound
  bool within_bound = false;
  std::string verdict;            // one line for people
};

Accuracy judge(const Image& chip, const Image& golden, int64_t golden_pixels_drawn);

}  // namespace rg1::render
