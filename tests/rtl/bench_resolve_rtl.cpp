// Speed of the verilated AA resolve stepped in its C++ loop: model cycles per CPU second (the
// process's CPU time, so other users of the shared machine do not count) resolving whole
// frames, per mode and format, and the unit's cycles per pixel.
//   rg1_rtl_resolve_bench [frames]   (default 4: four 640x480 frames per case)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "rtl_model/core/color.h"
#include "rtl_model/core/resolve_unit.h"
#include "rtl_model/rtl/resolve_rtl.h"

namespace {

using rg1::core::AaMode;
using rg1::core::ResolveJob;
using rg1::core::VideoMemory;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  const uint32_t frames = argc > 1 ? static_cast<uint32_t>(std::strtoul(argv[1], nullptr, 10)) : 4u;
  constexpr uint32_t kW = 640, kH = 480;
  const struct {
    const char* name;
    AaMode mode;
    uint32_t count;
    bool rgb565;
  } cases[] = {
      {"grid 2x2, rgba8888", AaMode::Grid2x2, 4, false},
      {"grid 2x2, rgb565 dithered", AaMode::Grid2x2, 4, true},
      {"grid 4x4, rgba8888", AaMode::Grid4x4, 16, false},
      {"quincunx, rgb565 dithered", AaMode::Quincunx, 2, true},
  };
  uint64_t all_cycles = 0;
  double all_seconds = 0;
  for (const auto& c : cases) {
    ResolveJob j;
    const uint32_t cb = rg1::core::color_bytes(c.rgb565);
    j.width = kW;
    j.height = kH;
    j.mode = c.mode;
    j.count = c.count;
    j.rgb565 = c.rgb565;
    j.dither = c.rgb565;
    j.sample_base = 0;
    j.sample_pitch = kW * cb;
    j.plane_bytes = j.sample_pitch * kH;
    j.out_base = j.plane_bytes * c.count;
    j.out_pitch = kW * cb;
    VideoMemory mem(j.out_base + j.out_pitch * kH);
    for (uint32_t a = 0; a < j.out_base; ++a) *mem.raw(a) = static_cast<uint8_t>(a * 2654435761u >> 13);
    rg1::rtl::ResolveUnitRtl rtl;
    uint64_t cycles = 0;
    const double t0 = cpu_seconds();
    for (uint32_t f = 0; f < frames; ++f) cycles += rtl.run(j, mem).cycles;
    const double s = cpu_seconds() - t0;
    all_cycles += cycles;
    all_seconds += s;
    std::printf("%-28s %u frames %ux%u: %.4f cycles/pixel, %.3f CPU s: %.2f M cycles/s\n", c.name, frames, kW, kH,
                static_cast<double>(cycles) / (double{kW} * kH * frames), s, static_cast<double>(cycles) / s / 1e6);
  }
  std::printf("all: %llu cycles, %.3f CPU s: %.2f M cycles/s\n", static_cast<unsigned long long>(all_cycles), all_seconds,
              static_cast<double>(all_cycles) / all_seconds / 1e6);
  return 0;
}
