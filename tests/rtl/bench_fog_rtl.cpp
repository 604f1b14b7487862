// Speed of the verilated fog unit stepped in its C++ loop: model cycles per CPU second on a long
// stream of per-pixel samples (every function, so the divider, multipliers and table all work)
// and through process_span() (which drains after every span), and the unit's cycles per sample.
//   rg1_rtl_fog_bench [samples]   (default 4,000,000)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "rtl_model/core/fog.h"
#include "rtl_model/rtl/fog_rtl.h"

namespace {

using rg1::core::FogKind;
using rg1::rtl::FogSample;
using rg1::rtl::FogUnitRtl;

// CPU time of this process: on a shared machine, wall time measures the other users too.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  const uint32_t n = argc > 1 ? static_cast<uint32_t>(std::strtoul(argv[1], nullptr, 10)) : 4000000u;
  if (n == 0) {
    std::fprintf(stderr, "rg1_rtl_fog_bench: the sample count must be a positive integer\n");
    return 2;
  }
  const rg1::core::FogCoeffs coeffs[] = {
      rg1::core::fog_coeffs(FogKind::Linear, true, 2.0f, 30.0f, 1.0f, 40.0f),
      rg1::core::fog_coeffs(FogKind::Exp, true, 0.0f, 1.0f, 0.08f, 40.0f),
      rg1::core::fog_coeffs(FogKind::Exp2, true, 0.0f, 1.0f, 0.05f, 40.0f),
  };
  constexpr int64_t kQOne = int64_t{1} << 40;
  std::vector<FogSample> v(n);
  for (uint32_t i = 0; i < n; ++i) {
    const int64_t q = kQOne / 8 + static_cast<int64_t>((i * 2654435761u) % (7u << 20)) * (1 << 16);
    v[i] = FogSample{coeffs[i / 64 % 3], q / 1024 * (i % 1024), q};
  }
  std::vector<uint16_t> f9(n);
  {
    FogUnitRtl rtl;
    const double t0 = cpu_seconds();
    const rg1::rtl::FogRtlStats st = rtl.run(v.data(), n, f9.data());
    const double s = cpu_seconds() - t0;
    std::printf("stream: %u samples, %llu cycles (%.4f cycles/sample), %.3f CPU s: %.2f M cycles/s\n", n,
                static_cast<unsigned long long>(st.cycles), static_cast<double>(st.cycles) / n, s,
                static_cast<double>(st.cycles) / s / 1e6);
  }
  for (uint32_t len : {8u, 32u, 128u}) {
    FogUnitRtl rtl;
    rg1::core::FogSpan span;
    span.count = len;
    span.c = coeffs[1];
    span.q = kQOne / 2;
    span.dq = 1 << 20;
    span.v = kQOne / 8;
    span.dv = 1 << 24;
    const uint32_t spans = n / len;
    uint64_t cycles = 0;
    const double t0 = cpu_seconds();
    for (uint32_t k = 0; k < spans; ++k) {
      rg1::core::FogSpanResult r;
      rtl.process_span(span, f9.data(), r);
      cycles += r.cycles;
    }
    const double s = cpu_seconds() - t0;
    std::printf("spans of %3u: %.4f cycles/sample, %.2f M cycles/s\n", len,
                static_cast<double>(cycles) / (static_cast<double>(spans) * len), static_cast<double>(cycles) / s / 1e6);
  }
  return 0;
}
