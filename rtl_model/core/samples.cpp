#include "rtl_model/core/samples.h"

namespace rg1::core {

SamplePattern sample_pattern(AaMode mode, const SampleOffset* jitter, int jitter_count) {
  SamplePattern p;
  switch (mode) {
    case AaMode::None:
      break;
    case AaMode::Grid2x2:
      p.count = 4;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) p.s[j * 2 + i] = {static_cast<uint8_t>(4 + 8 * i), static_cast<uint8_t>(4 + 8 * j)};
      break;
    case AaMode::Grid4x4:
      p.count = 16;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) p.s[j * 4 + i] = {static_cast<uint8_t>(2 + 4 * i), static_cast<uint8_t>(2 + 4 * j)};
      break;
    case AaMode::Rotated4:
      p.count = 4;
      p.s[0] = {6, 2};
      p.s[1] = {14, 6};
      p.s[2] = {2, 10};
      p.s[3] = {10, 14};
      break;
    case AaMode::Random:
      p.count = jitter_count < 1 ? 1 : (jitter_count > 16 ? 16 : jitter_count);
      for (int i = 0; i < p.count; ++i) p.s[i] = {static_cast<uint8_t>(jitter[i].x & 15), static_cast<uint8_t>(jitter[i].y & 15)};
      break;
    case AaMode::Quincunx:
      // The centre, and the pixel's top-left corner, which the resolve shares with the three
      // neighbours that touch it.
      p.count = 2;
      p.s[0] = {8, 8};
      p.s[1] = {0, 0};
      break;
  }
  return p;
}

}  // namespace rg1::core
