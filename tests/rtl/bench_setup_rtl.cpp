// Speed of the verilated triangle setup stepped in its C++ loop: model cycles per wall and per
// CPU second on three streams (every triangle set up; half of them back-face culled, as a
// closed mesh gives; every one culled), the unit's cycles per triangle, and the approx cost
// model's setup cycles for the same pieces (docs/timing.md, Setup: per piece and per plane;
// the clip test and clipping are not part of this unit) with its error against the RTL.
//   rg1_rtl_setup_bench [triangles]   (default 200000 per stream)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "rtl_model/core/setup.h"
#include "rtl_model/rtl/setup_rtl.h"
#include "rtl_model/sc/cost_model.h"

namespace {

using namespace rg1::core;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// This process's CPU seconds: on a shared machine the wall clock measures the load as much as
// the model, so both figures are printed.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// n triangles of ~20 px at random places of 640 x 480 with Gouraud colour and Z; a share
// `back` of them clockwise (back facing), the rest front facing.
std::vector<SetupInput> triangles(size_t n, double back, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<SetupInput> out(n);
  for (SetupInput& in : out) {
    const int32_t cx = static_cast<int32_t>(u(rng) * 640 * 16), cy = static_cast<int32_t>(u(rng) * 480 * 16);
    const int32_t d = 160 + static_cast<int32_t>(u(rng) * 160);
    const bool cw = u(rng) < back;
    const int32_t x[3] = {cx, cw ? cx + d : cx, cw ? cx : cx + d}, y[3] = {cy, cw ? cy : cy + d, cw ? cy + d : cy};
    for (int i = 0; i < 3; ++i) {
      in.xs[i] = x[i];
      in.ys[i] = y[i];
      for (int p = 0; p <= kPlaneZ; ++p) in.val[p][i] = static_cast<int64_t>(u(rng) * 65280);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? static_cast<size_t>(std::strtoull(argv[1], nullptr, 10)) : 200000;
  const rg1::sc::CostParams cost;
  SetupState s;  // 640 x 480, back-face culling, colour and Z planes
  std::printf("%-14s %10s %12s %10s %12s %12s %9s\n", "stream", "triangles", "cycles", "cyc/tri",
              "M cyc/CPU s", "M cyc/wall s", "model err");
  for (const double back : {0.0, 0.5, 1.0}) {
    const std::vector<SetupInput> in = triangles(n, back, 42);
    std::vector<SetupOutcome> o(n);
    std::vector<Triangle> t(n);
    rg1::rtl::SetupRtl rtl;
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const rg1::rtl::SetupRtlStats st = rtl.run(s, in.data(), n, o.data(), t.data());
    const double cpu = cpu_seconds() - c0, wall = seconds_since(w0);
    uint64_t model = 0;
    for (size_t i = 0; i < n; ++i) {
      // One piece through the cost model, the clipper's share (outside the unit) left out.
      rg1::chip::TriangleWork w;
      w.assembled = true;
      w.pieces = 1;
      w.rasterized = o[i] == SetupOutcome::Ok ? 1 : 0;
      model += rg1::sc::setup_cycles(cost, w, kPlaneZ + 1) - rg1::sc::clip_cycles(cost, w);
    }
    const double err = 100.0 * (static_cast<double>(model) - static_cast<double>(st.cycles)) / static_cast<double>(st.cycles);
    char name[32];
    std::snprintf(name, sizeof name, "%.0f%% culled", back * 100);
    std::printf("%-14s %10zu %12llu %10.2f %12.2f %12.2f %+8.1f%%\n", name, n,
                static_cast<unsigned long long>(st.cycles), static_cast<double>(st.cycles) / static_cast<double>(n),
                static_cast<double>(st.cycles) / cpu * 1e-6, static_cast<double>(st.cycles) / wall * 1e-6, err);
  }
  return 0;
}
