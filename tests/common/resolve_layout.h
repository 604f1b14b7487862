// Resolve jobs laid out as the chip lays out a frame, for the resolve tests (core against its
// reference, RTL against the core).
#pragma once

#include <cstdint>

#include "rtl_model/core/color.h"
#include "rtl_model/core/resolve_unit.h"

namespace rg1::test {

inline uint32_t planes_of(const core::ResolveJob& j) { return j.mode == core::AaMode::Quincunx ? 2u : j.count; }

// `planes` sample planes of width x height from byte 64, the output after them on a 64-byte
// boundary, its rows `pad` samples longer than the frame. Memory: the job's bytes plus 64 on
// either side.
inline core::ResolveJob layout(uint32_t w, uint32_t h, core::AaMode mode, uint32_t count, bool rgb565, bool dither,
                               uint32_t pad = 0) {
  core::ResolveJob j;
  const uint32_t cb = core::color_bytes(rgb565);
  j.width = w;
  j.height = h;
  j.mode = mode;
  j.count = mode == core::AaMode::Quincunx ? 2 : count;
  j.rgb565 = rgb565;
  j.dither = dither;
  j.sample_base = 64;
  j.sample_pitch = w * cb;
  j.plane_bytes = j.sample_pitch * h;
  j.out_base = (j.sample_base + j.plane_bytes * planes_of(j) + 63) / 64 * 64;
  j.out_pitch = (w + pad) * cb;
  return j;
}

}  // namespace rg1::test
