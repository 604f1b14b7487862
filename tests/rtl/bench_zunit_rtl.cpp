// Speed of the verilated Z unit stepped in its C++ loop: model cycles per wall and per CPU
// second, and the unit's cycles per sample against memory latency and span length.
//   rg1_rtl_bench [samples] [--stream]   (default 4,000,000; --stream: the first figure only)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <cstring>
#include <vector>

#include "rtl_model/core/zunit_if.h"
#include "rtl_model/rtl/zunit_rtl.h"

namespace {

using rg1::core::DepthFunc;
using rg1::core::VideoMemory;
using rg1::rtl::ZRtlEnv;
using rg1::rtl::ZSample;
using rg1::rtl::ZUnitRtl;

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
  const bool stream_only = argc > 2 && std::strcmp(argv[2], "--stream") == 0;
  constexpr uint32_t kRow = 1 << 16;  // samples per depth row the stream walks over
  VideoMemory mem(kRow * 4);
  // A falling depth against a rising one: half the samples pass and write, half fail.
  std::vector<ZSample> v(n);
  for (uint32_t i = 0; i < n; ++i)
    v[i] = {(i % kRow) * 2, int64_t{(i * 2654435761u) & 0xFFFF} << 24, DepthFunc::Less, true, true,
            false};
  std::vector<uint8_t> pass(n);

  {
    ZUnitRtl rtl;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const rg1::rtl::ZRtlStats st = rtl.run(v.data(), n, mem, pass.data());
    const double s = seconds_since(t0), cpu = cpu_seconds() - c0;
    std::printf("stream, L=1: %u samples, %llu cycles (%.4f cycles/sample), %.3f s: "
                "%.2f M cycles/s, %.2f M samples/s; %.2f M cycles per CPU second\n",
                n, static_cast<unsigned long long>(st.cycles),
                static_cast<double>(st.cycles) / n, s, static_cast<double>(st.cycles) / s / 1e6,
                n / s / 1e6, static_cast<double>(st.cycles) / cpu / 1e6);
  }

  if (stream_only) return 0;

  // process_span, as shade_span would call it: the unit drains after every span.
  for (uint32_t len : {8u, 32u, 128u}) {
    ZUnitRtl rtl;
    rg1::core::ZSpan zs;
    zs.count = len;
    zs.dz = int64_t{3} << 20;
    std::vector<uint8_t> p(len);
    const uint32_t spans = n / len;
    uint64_t cycles = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    for (uint32_t k = 0; k < spans; ++k) {
      zs.addr = (k * len % (kRow - len)) * 2;
      zs.z = int64_t{(k * 40503u) & 0xFFFF} << 24;
      rg1::core::ZSpanResult r;
      rtl.process_span(zs, mem, p.data(), r);
      cycles += r.cycles;
    }
    const double s = seconds_since(t0), cpu = cpu_seconds() - c0;
    std::printf("spans of %3u, L=1: %.4f cycles/sample, %.2f M cycles/s, %.2f M samples/s; %.2f M cycles per CPU second\n",
                len, static_cast<double>(cycles) / (spans * len), static_cast<double>(cycles) / s / 1e6,
                spans * static_cast<double>(len) / s / 1e6, static_cast<double>(cycles) / cpu / 1e6);
  }

  const uint32_t m = n < 200000 ? n : 200000;
  std::printf("cycles/sample against read latency L (MaxOutstanding 8):");
  for (uint32_t lat : {1u, 2u, 4u, 7u, 8u, 12u, 16u, 32u}) {
    ZUnitRtl rtl(ZRtlEnv{lat, 0, 0, 0, 0, 0, 1});
    const rg1::rtl::ZRtlStats st = rtl.run(v.data(), m, mem, pass.data());
    std::printf(" L=%u %.3f", lat, static_cast<double>(st.cycles) / m);
  }
  std::printf("\n");
  return 0;
}
