// Supersampling patterns: sample offsets inside a pixel in 1/16 px (docs/arithmetic.md,
// Supersampling). Samples are stored at full cost: one colour and one depth plane per sample.
#pragma once

#include <cstdint>

namespace rg1::core {

enum class AaMode : uint8_t { None = 0, Grid2x2 = 1, Grid4x4 = 2, Rotated4 = 3, Random = 4, Quincunx = 5 };

struct SampleOffset {
  uint8_t x, y;
};

struct SamplePattern {
  int count = 1;
  SampleOffset s[16] = {{8, 8}};
};

// `jitter` (count entries) is used for Random only.
SamplePattern sample_pattern(AaMode mode, const SampleOffset* jitter, int jitter_count);

}  // namespace rg1::core
