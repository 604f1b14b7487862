// Speed of the verilated interpolator stepped in its C++ loop: model cycles per wall second, and
// the unit's cycles per span and per sample on triangles of a few sizes, and how many times the
// C++ walker's CPU time the model takes ("C++ x"; the walker gives spans, the RTL steps samples).
// "model" is the approx cost model's interpolator cycles for the same work (docs/timing.md, one
// pixel pipe, each triangle's walk clocked as the approx fidelity does) and "err" its error
// against the RTL's cycles.
//   rg1_rtl_raster_bench [triangles]   (default 20000 per size)
#include <chrono>
#include <cstdint>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "rtl_model/chip/walk_clock.h"
#include "rtl_model/core/raster_if.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/rtl/raster_rtl.h"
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

// n triangles of about `size` pixels across, at random places of a 640 x 480 viewport.
std::vector<Triangle> triangles(uint32_t n, double size, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  SetupState s;
  s.cull = CullFace::None;
  std::vector<Triangle> out;
  while (out.size() < n) {
    const double cx = 20 + u(rng) * 600, cy = 20 + u(rng) * 440;
    ClipVertex v[3];
    for (auto& vi : v) {
      const double x = cx + (u(rng) - 0.5) * size, y = cy + (u(rng) - 0.5) * size;
      vi.a[kX] = static_cast<float>(x / 320 - 1);
      vi.a[kY] = static_cast<float>(1 - y / 240);
      vi.a[kZ] = static_cast<float>(u(rng));
      vi.a[kW] = 1;
      vi.a[kR] = static_cast<float>(u(rng));
    }
    Triangle t;
    if (setup_triangle(s, v[0], v[1], v[2], nullptr, t) == SetupOutcome::Ok) out.push_back(t);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const uint32_t n = argc > 1 ? static_cast<uint32_t>(std::strtoul(argv[1], nullptr, 10)) : 20000u;
  std::printf("%-14s %9s %9s %10s %9s %8s %8s %10s %7s %10s %10s %7s\n", "triangles", "spans",
              "samples", "cycles", "cyc/span", "cyc/smp", "cyc/tri", "model", "err %", "Mcyc/s cpu",
              "Mcyc/s wall", "C++ x");
  const rg1::sc::CostParams cost;
  for (double size : {4.0, 16.0, 64.0, 256.0}) {
    const std::vector<Triangle> tris = triangles(n, size, 7);
    std::vector<RasterJob> jobs;
    for (const Triangle& t : tris) jobs.push_back({&t, 8, 8});
    std::vector<RasterSpan> spans;
    spans.reserve(1 << 20);

    rg1::rtl::RasterRtl rtl;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    RasterResult r;
    rtl.walk(jobs.data(), jobs.size(), spans, r);
    const double s = seconds_since(t0), cs = cpu_seconds() - c0;
    // The model as the approx fidelity charges each triangle (its walk clocked by
    // chip::WalkClock). It starts every triangle afresh, where this loop streams them back to
    // back and the RTL hides some of one walk's set-up under the span before: "err" shows that.
    uint64_t samples = 0, model = 0;
    size_t next = 0;
    for (uint32_t j = 0; j < tris.size(); ++j) {
      rg1::chip::TriangleWork tw;
      tw.rasterized = 1;
      rg1::chip::WalkClock clock(tris[j].bbox);
      clock.begin();
      for (; next < spans.size() && spans[next].job == j; ++next) {
        const auto len = static_cast<uint32_t>(spans[next].span.x1 - spans[next].span.x0);
        samples += len;
        model += rg1::sc::raster_span_cycles(cost, len, 1);
        clock.span(spans[next].span);
      }
      clock.end(tw);
      model += rg1::sc::raster_walk_cycles(cost, tw, 1);
    }

    // The C++ walker on the same jobs, for the slowdown factor.
    std::vector<RasterSpan> ref;
    ref.reserve(spans.size());
    RasterCore core;
    const double c1 = cpu_seconds();
    int reps = 0;
    double sc = 0;
    do {
      ref.clear();
      core.walk(jobs.data(), jobs.size(), ref, r);
      ++reps;
      sc = cpu_seconds() - c1;
    } while (sc < 0.2);
    sc /= reps;

    char label[32];
    std::snprintf(label, sizeof label, "%u x %gpx", n, size);
    const double cyc = static_cast<double>(rtl.cycles());
    std::printf("%-14s %9zu %9llu %10.0f %9.2f %8.3f %8.1f %10llu %7.1f %10.2f %10.2f %7.0f\n",
                label, spans.size(), static_cast<unsigned long long>(samples), cyc,
                cyc / static_cast<double>(spans.size()), cyc / static_cast<double>(samples), cyc / n,
                static_cast<unsigned long long>(model), (static_cast<double>(model) - cyc) / cyc * 100,
                cyc / cs / 1e6, cyc / s / 1e6, cs / sc);
  }
  return 0;
}
