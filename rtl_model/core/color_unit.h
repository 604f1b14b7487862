// Colour write as a swappable part: the samples of a span that survived Z, with their 8-bit
// colour and fog amount, in; fog blend, fault bias, RGB565 dither or RGBA8888 packing and the
// write to the colour row out. The C++ core (ColorUnitCore, below) and the verilated RTL
// (rtl::ColorUnitRtl, rtl_model/rtl/color_rtl.h) both implement it, so shade_span() takes
// either (docs/rtl.md, "Colour write").
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "rtl_model/core/color.h"
#include "rtl_model/core/memory.h"

namespace rg1::core {

// Fog amount f9 on the blend's scale: 0 leaves the colour, kFogFull replaces it.
inline constexpr uint32_t kFogFull = 256;

// c8' = (c8·(256 − f9) + F8·f9 + 128) >> 8 (docs/arithmetic.md, Fog: blend). Exact in integers;
// f9 = 0 returns c8 unchanged, so "fog off" and "fog amount 0" write the same.
inline uint32_t fog_blend(uint32_t c8, uint32_t fog8, uint32_t f9) {
  return (c8 * (kFogFull - f9) + fog8 * f9 + 128) >> 8;
}

// The fault-injection bias (PixelState::color_bias_lsb) on one 8-bit channel, saturating.
inline uint32_t bias_channel(uint32_t c8, int bias) {
  return static_cast<uint32_t>(std::clamp(static_cast<int>(c8) + bias, 0, 255));
}

// The colour half of a span, as shade_span() hands it to colour write.
struct ColorSpan {
  uint32_t addr = 0;            // byte address of sample 0's colour, a multiple of its size
  uint32_t count = 0;           // samples, at consecutive colour addresses
  int x0 = 0, y = 0;            // pixel position of sample 0: the dither index is (x & 3, y & 3)
  const uint8_t* pass = nullptr;   // count bytes: 1 = the sample survived Z and is written
  const uint32_t* rgb = nullptr;   // count words R | G << 8 | B << 16, the interpolator's 8-bit output
  const uint16_t* fog = nullptr;   // count fog amounts f9; above 256 is taken as 256; nullptr: no fog
  bool rgb565 = false, dither = false;  // FB_FORMAT.COLOR, FB_FORMAT.DITHER
  uint8_t fog_rgb[3] = {0, 0, 0};       // FOG_COLOR's R, G, B (F8)
  int bias_lsb = 0;                     // fault injection; 0 in every real run
};

struct ColorSpanResult {
  uint32_t written = 0;     // the SAMPLES_WRITTEN counter increment
  uint64_t cycles = 0;      // time the implementation took; 0 when untimed
  uint32_t mem_writes = 0;  // 32-bit colour memory transfers; 0 when not modelled
};

class ColorUnit {
 public:
  virtual ~ColorUnit() = default;
  // Writes the passing samples of the span to `mem`, in order. Returns false, and touches
  // nothing, when the colour row lies outside `mem` or `addr` is not a multiple of the sample
  // size.
  virtual bool process_span(const ColorSpan& s, VideoMemory& mem, ColorSpanResult& r) = 0;
};

// One sample's colour as the unit writes it: blend, bias, pack. `d` is the Bayer value at the
// pixel. Returns the RGBA8888 word, or the RGB565 half word in its low 16 bits.
inline uint32_t color_word(uint32_t rgb, uint32_t f9, const uint8_t fog_rgb[3], int bias, bool rgb565,
                           bool dither, int x, int y) {
  uint32_t c[3] = {rgb & 0xFFu, (rgb >> 8) & 0xFFu, (rgb >> 16) & 0xFFu};
  const uint32_t a = std::min(f9, kFogFull);
  for (int k = 0; k < 3; ++k) c[k] = bias_channel(fog_blend(c[k], fog_rgb[k], a), bias);
  return rgb565 ? pack565(c[0], c[1], c[2], dither, x, y) : pack8888(c[0], c[1], c[2]);
}

// The functional core: the colour steps of shade_span(), one sample at a time, untimed.
class ColorUnitCore final : public ColorUnit {
 public:
  bool process_span(const ColorSpan& s, VideoMemory& mem, ColorSpanResult& r) override {
    const uint32_t cb = color_bytes(s.rgb565);
    r = ColorSpanResult{};
    if (s.addr % cb != 0 || !mem.contains(s.addr, s.count * cb)) return false;
    uint8_t* row = mem.raw(s.addr);
    for (uint32_t i = 0; i < s.count; ++i) {
      if (!s.pass[i]) continue;
      const uint32_t w = color_word(s.rgb[i], s.fog ? s.fog[i] : 0, s.fog_rgb, s.bias_lsb, s.rgb565, s.dither,
                                    s.x0 + static_cast<int>(i), s.y);
      if (s.rgb565) {
        const uint16_t h = static_cast<uint16_t>(w);
        std::memcpy(row + i * 2, &h, 2);
      } else {
        std::memcpy(row + i * 4, &w, 4);
      }
      ++r.written;
    }
    return true;
  }
};

}  // namespace rg1::core
