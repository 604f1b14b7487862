// Speed of the verilated colour write unit stepped in its C++ loop: model cycles per wall
// and per CPU second on a long stream and through process_span() (which drains after every span), and the
// unit's cycles per sample.
//   rg1_rtl_color_bench [samples]   (default 4,000,000)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "rtl_model/core/color_unit.h"
#include "rtl_model/rtl/color_rtl.h"

namespace {

using rg1::core::VideoMemory;
using rg1::rtl::ColorSample;
using rg1::rtl::ColorUnitRtl;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of this process: on a shared machine, wall time measures the other users too.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  const uint32_t n = argc > 1 ? static_cast<uint32_t>(std::strtoul(argv[1], nullptr, 10)) : 4000000u;
  constexpr uint32_t kRow = 1 << 16;  // samples per colour row the stream walks over
  VideoMemory mem(kRow * 4);
  // RGB565 with dither and fog: every datapath of the unit busy.
  std::vector<ColorSample> v(n);
  for (uint32_t i = 0; i < n; ++i) {
    ColorSample& s = v[i];
    s.addr = (i % kRow) * 2;
    s.rgb = (i * 2654435761u) & 0xFFFFFF;
    s.fog = i % 257;
    s.fog_rgb = 0x808080;
    s.rgb565 = true;
    s.dither = true;
    s.x = static_cast<uint8_t>(i & 3);
    s.y = static_cast<uint8_t>(i >> 8 & 3);
  }
  {
    ColorUnitRtl rtl;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const rg1::rtl::ColorRtlStats st = rtl.run(v.data(), n, mem);
    const double s = seconds_since(t0), cpu = cpu_seconds() - c0;
    std::printf("stream: %u samples, %llu cycles (%.4f cycles/sample), %.3f s: %.2f M cycles/s, %.2f M samples/s; "
                "%.2f M cycles per CPU second\n", n,
                static_cast<unsigned long long>(st.cycles), static_cast<double>(st.cycles) / n, s,
                static_cast<double>(st.cycles) / s / 1e6, n / s / 1e6, static_cast<double>(st.cycles) / cpu / 1e6);
  }
  // process_span, as shade_span calls it, every sample passing Z.
  for (uint32_t len : {8u, 32u, 128u}) {
    ColorUnitRtl rtl;
    std::vector<uint8_t> pass(len, 1);
    std::vector<uint32_t> rgb(len);
    std::vector<uint16_t> fog(len);
    for (uint32_t i = 0; i < len; ++i) {
      rgb[i] = (i * 40503u) & 0xFFFFFF;
      fog[i] = static_cast<uint16_t>(i * 7 % 257);
    }
    rg1::core::ColorSpan cs;
    cs.count = len;
    cs.pass = pass.data();
    cs.rgb = rgb.data();
    cs.fog = fog.data();
    cs.rgb565 = true;
    cs.dither = true;
    const uint32_t spans = n / len;
    uint64_t cycles = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    for (uint32_t k = 0; k < spans; ++k) {
      cs.addr = (k * len % (kRow - len)) * 2;
      cs.y = static_cast<int>(k);
      rg1::core::ColorSpanResult r;
      rtl.process_span(cs, mem, r);
      cycles += r.cycles;
    }
    const double s = seconds_since(t0), cpu = cpu_seconds() - c0;
    std::printf("spans of %3u: %.4f cycles/sample, %.2f M cycles/s, %.2f M samples/s; %.2f M cycles per CPU second\n",
                len, static_cast<double>(cycles) / (spans * len), static_cast<double>(cycles) / s / 1e6,
                spans * static_cast<double>(len) / s / 1e6, static_cast<double>(cycles) / cpu / 1e6);
  }
  return 0;
}
