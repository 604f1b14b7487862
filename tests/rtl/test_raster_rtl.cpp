// The interpolator's RTL against the C++ walker: every span (row, extent, plane values at its
// first sample) and every sample's plane values must agree bit for bit with core::SpanWalker and
// shade_span's stepping (start + i*dx), under random valid/ready stalls on both sides. Triangles
// come from the real setup core, so the edge functions, bias bits and planes are the chip's.
//
// Random triangle count: RG1_RTL_RASTER_TRIANGLES (default 1000, a few seconds). The full run,
// quoted in docs/rtl.md:
//   RG1_RTL_RASTER_TRIANGLES=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.Raster*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtl_model/chip/walk_clock.h"
#include "rtl_model/core/raster_if.h"
#include "rtl_model/core/samples.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/rtl/raster_rtl.h"
#include "rtl_model/sc/cost_model.h"
#include "tests/rtl/fst_check.h"

namespace {

using namespace rg1::core;
using rg1::rtl::RasterRtl;
using rg1::rtl::RasterRtlEnv;
using rg1::rtl::RasterRtlStats;
using rg1::rtl::RasterSample;

uint64_t env_count(const char* name, uint64_t def) {
  const char* v = std::getenv(name);
  if (!v || !*v) return def;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v, &end, 10);
  return (end && *end == 0) ? n : def;
}

// Vectors compared over the whole binary, printed at the end of each test that adds to them.
uint64_t g_triangles = 0, g_jobs = 0, g_spans = 0, g_samples = 0;

void print_counts(const char* what) {
  std::printf("[ %s ] triangles %llu, walks %llu, spans %llu, samples %llu (running totals)\n", what,
              static_cast<unsigned long long>(g_triangles), static_cast<unsigned long long>(g_jobs),
              static_cast<unsigned long long>(g_spans), static_cast<unsigned long long>(g_samples));
}

// A clip-space vertex at window position (xw, yw) of a W x H viewport, with clip w = `w`.
ClipVertex at(double xw, double yw, int W, int H, double w = 1.0) {
  ClipVertex v;
  v.a[kX] = static_cast<float>((xw / W * 2 - 1) * w);
  v.a[kY] = static_cast<float>((1 - yw / H * 2) * w);
  v.a[kZ] = static_cast<float>(0.5 * w);
  v.a[kW] = static_cast<float>(w);
  return v;
}

// Spans of every job as the C++ core gives them.
std::vector<RasterSpan> reference(const std::vector<RasterJob>& jobs) {
  std::vector<RasterSpan> out;
  RasterCore core;
  RasterResult r;
  core.walk(jobs.data(), jobs.size(), out, r);
  return out;
}

// Runs the jobs through `rtl` and requires the spans and samples of the reference, exactly.
RasterRtlStats expect_same(RasterRtl& rtl, const std::vector<RasterJob>& jobs, const char* what) {
  const std::vector<RasterSpan> ref = reference(jobs);
  std::vector<RasterSpan> got;
  std::vector<RasterSample> samples;
  const RasterRtlStats st = rtl.run(jobs.data(), jobs.size(), got, &samples);
  g_jobs += jobs.size();
  g_spans += ref.size();
  EXPECT_EQ(got.size(), ref.size()) << what << ": span count";
  EXPECT_EQ(st.spans, ref.size()) << what;
  size_t si = 0;
  for (size_t i = 0; i < std::min(got.size(), ref.size()); ++i) {
    const RasterSpan& a = got[i];
    const RasterSpan& b = ref[i];
    const Triangle& t = *jobs[b.job].t;
    const auto where = [&] {
      return std::string(what) + ": span " + std::to_string(i) + " (job " + std::to_string(b.job) +
             ", offset " + std::to_string(jobs[b.job].ox) + "," + std::to_string(jobs[b.job].oy) +
             ", row " + std::to_string(b.span.y) + ")";
    };
    if (a.job != b.job || a.span.y != b.span.y || a.span.x0 != b.span.x0 || a.span.x1 != b.span.x1) {
      ADD_FAILURE() << where() << ": rtl job " << a.job << " y " << a.span.y << " [" << a.span.x0
                    << ", " << a.span.x1 << "), core job " << b.job << " y " << b.span.y << " ["
                    << b.span.x0 << ", " << b.span.x1 << ")";
      return st;
    }
    for (int p = 0; p < t.plane_count; ++p) {
      if (a.span.start[p] != b.span.start[p]) {
        ADD_FAILURE() << where() << ": plane " << p << " start rtl " << a.span.start[p] << ", core "
                      << b.span.start[p];
        return st;
      }
    }
    // Its samples: shade_span steps start + dx per sample.
    int64_t val[kPlaneCount];
    for (int p = 0; p < t.plane_count; ++p) val[p] = b.span.start[p];
    for (int x = b.span.x0; x < b.span.x1; ++x, ++si) {
      if (si >= samples.size()) {
        ADD_FAILURE() << where() << ": samples missing";
        return st;
      }
      const RasterSample& s = samples[si];
      if (s.x != x || s.y != b.span.y || s.job != b.job || s.first != (x == b.span.x0) ||
          s.last != (x + 1 == b.span.x1)) {
        ADD_FAILURE() << where() << ": sample at x " << x << " is rtl (" << s.x << ", " << s.y
                      << ") job " << s.job << " first " << s.first << " last " << s.last;
        return st;
      }
      for (int p = 0; p < t.plane_count; ++p) {
        if (s.plane[p] != val[p]) {
          ADD_FAILURE() << where() << ": plane " << p << " at x " << x << ": rtl " << s.plane[p]
                        << ", core " << val[p];
          return st;
        }
        val[p] += t.plane[p].dx;
      }
    }
  }
  EXPECT_EQ(samples.size(), si) << what << ": extra samples";
  EXPECT_EQ(st.samples, samples.size()) << what;
  g_samples += samples.size();
  return st;
}

// Jobs for every sample offset of `pat` over the triangles.
std::vector<RasterJob> jobs_for(const std::vector<Triangle>& tris, const SamplePattern& pat) {
  std::vector<RasterJob> jobs;
  for (const Triangle& t : tris)
    for (int k = 0; k < pat.count; ++k) jobs.push_back({&t, pat.s[k].x, pat.s[k].y});
  return jobs;
}

SamplePattern pattern(AaMode m, std::mt19937_64& rng) {
  SampleOffset jit[16];
  const int n = static_cast<int>(rng() % 16) + 1;
  for (int i = 0; i < n; ++i) jit[i] = {static_cast<uint8_t>(rng() % 16), static_cast<uint8_t>(rng() % 16)};
  return sample_pattern(m, jit, n);
}

constexpr AaMode kModes[] = {AaMode::None,     AaMode::Grid2x2, AaMode::Grid4x4,
                             AaMode::Rotated4, AaMode::Random,  AaMode::Quincunx};

// Every offset 0..15 x 0..15: the corners of the fill rule at every sub-pixel position.
SamplePattern all_offsets(int row) {
  SamplePattern p;
  p.count = 16;
  for (int i = 0; i < 16; ++i) p.s[i] = {static_cast<uint8_t>(i), static_cast<uint8_t>(row)};
  return p;
}

TEST(Rtl, RasterDirectedCornersAgreeWithTheWalker) {
  // Guard-band corners, 1 x 4096 slivers in every direction, maximum gradients, edges exactly on
  // sample rows and columns (the top-left rule), at every sample offset of every AA pattern.
  std::mt19937_64 rng(11);
  RasterRtl rtl;
  struct Case {
    const char* name;
    int W, H;
    double v[3][2];
  };
  const double G = 4096;
  const Case cases[] = {
      // The guard band is in pixels, so a small viewport gives the same edge coefficients.
      {"guard band, full", 64, 48, {{-G, -G}, {G, -G}, {-G, G}}},
      {"guard band, far corner", 64, 48, {{G, G}, {-G, G}, {G, -G}}},
      {"guard band, through the viewport", 64, 48, {{-G, 24}, {G, 10}, {32, G}}},
      {"guard band, 640 x 480", 640, 480, {{-G, -G}, {G, -G}, {-G, G}}},
      {"vertical sliver 1 x 4096", 64, 480, {{30.5, -2000}, {31.5, -2000}, {30.5, 2096}}},
      {"horizontal sliver 4096 x 1", 640, 48, {{-2000, 20.5}, {2096, 20.5}, {-2000, 21.5}}},
      {"diagonal sliver", 640, 480, {{-1500, -1500}, {2596, 2596}, {-1499, -1500}}},
      {"sliver 1/16 wide", 640, 48, {{300, -2000}, {300.0625, -2000}, {300, 2096}}},
      {"sliver on a 2048 viewport", 2048, 2048, {{1024.5, -1000}, {1025.5, -1000}, {1024.5, 3096}}},
      {"wide viewport, full width", 2048, 4, {{-10, 0}, {2060, 1}, {-10, 4}}},
      {"tall viewport, full height", 4, 2048, {{0, -10}, {1, -10}, {4, 2060}}},
      {"rectangle half on pixel edges", 64, 48, {{8, 8}, {40, 8}, {8, 30}}},
      {"rectangle half, other diagonal", 64, 48, {{40, 8}, {40, 30}, {8, 30}}},
      {"edges through pixel centres", 64, 48, {{4.5, 4.5}, {50.5, 4.5}, {4.5, 40.5}}},
      {"one pixel", 64, 48, {{10, 10}, {11, 10}, {10, 11}}},
      {"tiny, 1/16 px", 64, 48, {{10.5, 10.5}, {10.5625, 10.5}, {10.5, 10.5625}}},
  };
  for (const Case& c : cases) {
    for (int flat = 0; flat < 2; ++flat) {
      SetupState s;
      s.width = c.W;
      s.height = c.H;
      s.cull = CullFace::None;
      s.flat = flat != 0;
      s.z24 = flat != 0;
      s.fog_per_pixel = flat == 0;
      // Maximum gradients: every attribute from 0 at one vertex to 1 at another.
      ClipVertex v[3];
      for (int i = 0; i < 3; ++i) {
        v[i] = at(c.v[i][0], c.v[i][1], c.W, c.H, i == 2 ? 1.0 / 64 : 1.0);
        for (int a = kR; a <= kFog; ++a) v[i].a[a] = i == 1 ? 1.0f : 0.0f;
        v[i].a[kZ] = i == 2 ? v[i].a[kW] : 0.0f;
        v[i].a[kDist] = i == 0 ? 0.0f : 1000.0f;
      }
      const float fc[3] = {1, 0.5f, 0};
      std::vector<Triangle> tris(1);
      if (setup_triangle(s, v[0], v[1], v[2], fc, tris[0]) != SetupOutcome::Ok) {
        ADD_FAILURE() << c.name << ": setup refused it";
        continue;
      }
      ++g_triangles;
      const bool big = int64_t{tris[0].bbox.x1 - tris[0].bbox.x0} * (tris[0].bbox.y1 - tris[0].bbox.y0) > 4000;
      for (AaMode m : kModes) {
        if (big && m != AaMode::None) continue;  // CI time
        const std::vector<RasterJob> jobs = jobs_for(tris, pattern(m, rng));
        rtl.set_env(RasterRtlEnv{flat ? 0u : 96u, flat ? 0u : 128u, rng()});
        expect_same(rtl, jobs, c.name);
      }
      if (int64_t{tris[0].bbox.x1 - tris[0].bbox.x0} * (tris[0].bbox.y1 - tris[0].bbox.y0) <= 2100)
        for (int row = 0; row < 16; ++row) expect_same(rtl, jobs_for(tris, all_offsets(row)), c.name);
    }
  }
  print_counts("directed");
}

TEST(Rtl, RasterZeroAreaNeverReachesTheWalkerAndDegenerateEdgesAgree) {
  // Setup drops zero-area triangles (collinear after the snap). The walker takes anything,
  // though, so hand-made edge sets go to both: all three edges on one line (area 0), edges with
  // A = 0 (whole rows in or out), and random coefficients up to the guard band's magnitudes.
  SetupState s;
  s.width = 64;
  s.height = 48;
  s.cull = CullFace::None;
  Triangle t;
  EXPECT_EQ(setup_triangle(s, at(1, 1, 64, 48), at(20, 20.01, 64, 48), at(40, 40, 64, 48), nullptr, t),
            SetupOutcome::ZeroArea);

  std::mt19937_64 rng(12);
  RasterRtl rtl;
  std::vector<Triangle> tris;
  for (int n = 0; n < 400; ++n) {
    Triangle h{};
    h.bbox = {static_cast<int>(rng() % 40), static_cast<int>(rng() % 30), 0, 0};
    h.bbox.x1 = h.bbox.x0 + static_cast<int>(rng() % 24);  // may be empty
    h.bbox.y1 = h.bbox.y0 + static_cast<int>(rng() % 18);
    const int kind = n % 4;
    for (int k = 0; k < 3; ++k) {
      const auto coef = [&](int64_t range) { return static_cast<int64_t>(rng() % (2 * range + 1)) - range; };
      if (kind == 0) {  // one line, both sides: area 0, at most the line itself is inside
        h.A[k] = k == 0 ? 37 : (k == 1 ? -37 : 0);
        h.B[k] = k == 0 ? -21 : (k == 1 ? 21 : 0);
        h.C[k] = k == 0 ? 5000 : (k == 1 ? -5000 : 0);
      } else if (kind == 1) {  // horizontal edges only
        h.A[k] = 0;
        h.B[k] = coef(300);
        h.C[k] = coef(1 << 14);
      } else if (kind == 2) {  // guard-band magnitudes
        h.A[k] = coef(1 << 17);
        h.B[k] = coef(1 << 17);
        h.C[k] = coef(int64_t{1} << 36);
      } else {  // small coefficients: many E == 0 samples
        h.A[k] = coef(3);
        h.B[k] = coef(3);
        h.C[k] = coef(400);
      }
      h.bias[k] = static_cast<int64_t>(rng() & 1);
    }
    h.plane_count = 1 + static_cast<int>(rng() % kPlaneCount);
    for (int p = 0; p < h.plane_count; ++p) {
      h.plane[p].nc = static_cast<int64_t>(rng() >> 20);
      h.plane[p].dx = static_cast<int64_t>(rng() >> 18) - (int64_t{1} << 45);
      h.plane[p].dy = static_cast<int64_t>(rng() >> 18) - (int64_t{1} << 45);
    }
    h.area2 = 1 + static_cast<int64_t>(rng() % 1000);
    tris.push_back(h);
  }
  g_triangles += tris.size();
  for (size_t i = 0; i < tris.size(); i += 16) {
    const std::vector<Triangle> group(tris.begin() + static_cast<long>(i),
                                      tris.begin() + static_cast<long>(std::min(i + 16, tris.size())));
    rtl.set_env(RasterRtlEnv{static_cast<uint32_t>(rng() % 200), static_cast<uint32_t>(rng() % 200), rng()});
    expect_same(rtl, jobs_for(group, pattern(kModes[i / 16 % 6], rng)), "hand-made edges");
  }
  print_counts("degenerate");
}

// One random triangle through setup: a mix of small, large, guard-band, sliver and on-grid
// vertices, random attributes, formats and fog modes.
bool random_triangle(std::mt19937_64& rng, Triangle& t, int& W, int& H) {
  std::uniform_real_distribution<double> u01(0, 1);
  const int vp = static_cast<int>(rng() % 10);
  W = vp < 7 ? 64 : vp == 7 ? 640 : vp == 8 ? 2048 : 6;
  H = vp < 7 ? 48 : vp == 7 ? 480 : vp == 8 ? 6 : 2048;
  SetupState s;
  s.width = W;
  s.height = H;
  s.cull = CullFace::None;
  s.flat = rng() % 4 == 0;
  s.z24 = rng() % 2 == 0;
  const int fog = static_cast<int>(rng() % 3);
  s.fog_per_vertex = fog == 1;
  s.fog_per_pixel = fog == 2;
  if (rng() % 4 == 0) {
    s.scissor.x0 = static_cast<int>(rng() % static_cast<uint64_t>(W));
    s.scissor.y0 = static_cast<int>(rng() % static_cast<uint64_t>(H));
    s.scissor.x1 = s.scissor.x0 + 1 + static_cast<int>(rng() % static_cast<uint64_t>(W));
    s.scissor.y1 = s.scissor.y0 + 1 + static_cast<int>(rng() % static_cast<uint64_t>(H));
  }
  double x[3], y[3];
  const int kind = static_cast<int>(rng() % 6);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  for (int i = 0; i < 3; ++i) {
    switch (kind) {
      case 0:  // small, near a random point of the viewport
        x[i] = (i == 0 ? in(-4, W + 4) : x[0] + in(-12, 12));
        y[i] = (i == 0 ? in(-4, H + 4) : y[0] + in(-12, 12));
        break;
      case 1:  // anywhere in and around the viewport
        x[i] = in(-W / 4.0, W * 1.25);
        y[i] = in(-H / 4.0, H * 1.25);
        break;
      case 2:  // anywhere in the guard band; long and thin on the large viewport (CI time)
        x[i] = in(-4096, 4096);
        y[i] = (W == 640 && i > 0) ? y[0] + in(-40, 40) : in(-4096, 4096);
        break;
      case 3:  // on the 1/16 grid, often on sample rows and columns
        x[i] = std::floor(in(-2, W + 2)) + static_cast<double>(rng() % 16) / 16.0;
        y[i] = std::floor(in(-2, H + 2)) + static_cast<double>(rng() % 16) / 16.0;
        break;
      default:  // slivers up to 1 x 4096 in a random direction
        if (i == 0) {
          x[0] = in(0, W);
          y[0] = in(0, H);
        } else if (i == 1) {
          const double a = in(0, 6.283185307179586), len = in(16, 4096);
          x[1] = x[0] + len * std::cos(a);
          y[1] = y[0] + len * std::sin(a);
        } else {
          const double w = in(0.0625, 1.0), f = u01(rng);
          const double dx = x[1] - x[0], dy = y[1] - y[0], l = std::sqrt(dx * dx + dy * dy);
          x[2] = x[0] + f * dx - dy / l * w;
          y[2] = y[0] + f * dy + dx / l * w;
        }
        break;
    }
    x[i] = std::clamp(x[i], -4096.0, 4096.0);
    y[i] = std::clamp(y[i], -4096.0, 4096.0);
  }
  ClipVertex v[3];
  for (int i = 0; i < 3; ++i) {
    v[i] = at(x[i], y[i], W, H, in(0.01, 8));
    const bool extreme = rng() % 3 == 0;
    for (int a = kR; a <= kFog; ++a)
      v[i].a[a] = extreme ? static_cast<float>(rng() % 2) : static_cast<float>(u01(rng));
    v[i].a[kZ] = static_cast<float>(u01(rng)) * v[i].a[kW];
    v[i].a[kDist] = static_cast<float>(in(0, 500));
  }
  const float fc[3] = {static_cast<float>(u01(rng)), static_cast<float>(u01(rng)), static_cast<float>(u01(rng))};
  return setup_triangle(s, v[0], v[1], v[2], fc, t) == SetupOutcome::Ok;
}

TEST(Rtl, RasterRandomTrianglesAgreeWithTheWalker) {
  const uint64_t want = env_count("RG1_RTL_RASTER_TRIANGLES", 1000);
  std::mt19937_64 rng(13);
  RasterRtl rtl;
  uint64_t done = 0, batch = 0;
  while (done < want && !HasFailure()) {
    // A few triangles of one viewport and AA pattern, back to back under one stall setting.
    std::vector<Triangle> tris;
    const int count = 1 + static_cast<int>(rng() % 6);
    int W = 0, H = 0;
    for (int tries = 0; static_cast<int>(tris.size()) < count && tries < 50; ++tries) {
      Triangle t;
      int w = 0, h = 0;
      if (!random_triangle(rng, t, w, h)) continue;
      if (W && (w != W || h != H)) continue;
      W = w;
      H = h;
      tris.push_back(t);
    }
    if (tris.empty()) continue;
    AaMode m = kModes[rng() % 6];
    if (W == 640) m = rng() % 2 ? AaMode::None : AaMode::Quincunx;  // CI time
    const bool stalls = batch++ % 2 == 1;
    rtl.set_env(RasterRtlEnv{stalls ? static_cast<uint32_t>(rng() % 230) : 0u,
                             stalls ? static_cast<uint32_t>(rng() % 230) : 0u, rng()});
    expect_same(rtl, jobs_for(tris, pattern(m, rng)), "random");
    done += tris.size();
  }
  g_triangles += done;
  print_counts("random");
}

// The approx model's interpolator cost (chip::WalkClock's counts priced by sc::raster_walk_cycles
// with the default board's costs) against the RTL's clocks, triangle by triangle, each taken alone
// with every offset of its pattern back to back, as the chip gives them (raster_triangle()).
TEST(Rtl, RasterWalkClockCountsTheRtlClocks) {
  static_assert(rg1::chip::kRasterSetupClocks == rg1::rtl::kRasterLatency, "one set-up figure");
  const uint64_t want = env_count("RG1_RTL_RASTER_TRIANGLES", 1000);
  std::mt19937_64 rng(17);
  RasterRtl rtl;
  const rg1::sc::CostParams cost;
  uint64_t done = 0, walks = 0, rtl_clocks = 0, model_clocks = 0;
  while (done < want && !HasFailure()) {
    Triangle t;
    int W = 0, H = 0;
    if (!random_triangle(rng, t, W, H)) continue;
    AaMode m = kModes[rng() % 6];
    if (W == 640) m = rng() % 2 ? AaMode::None : AaMode::Quincunx;  // CI time
    const std::vector<Triangle> tris = {t};  // the jobs point into it
    const std::vector<RasterJob> jobs = jobs_for(tris, pattern(m, rng));
    const RasterRtlStats st = expect_same(rtl, jobs, "walk clock");
    // The model's counts from the C++ walker's spans, walk by walk.
    rg1::chip::TriangleWork tw;
    tw.rasterized = 1;
    rg1::chip::WalkClock clock(t.bbox);
    uint64_t samples = 0;
    for (const RasterJob& j : jobs) {
      SpanWalker walker(t, j.ox, j.oy);
      Span span;
      clock.begin();
      while (walker.next(span)) {
        clock.span(span);
        samples += static_cast<uint64_t>(span.x1 - span.x0);
      }
      clock.end(tw);
    }
    const uint64_t model = rg1::sc::raster_walk_cycles(cost, tw, static_cast<uint32_t>(jobs.size())) + samples;
    EXPECT_EQ(model, st.cycles) << "triangle " << done << ": box " << t.bbox.x0 << "," << t.bbox.y0 << " - "
                                << t.bbox.x1 << "," << t.bbox.y1 << ", " << jobs.size() << " walks, " << samples
                                << " samples";
    ++done;
    walks += jobs.size();
    rtl_clocks += st.cycles;
    model_clocks += model;
  }
  g_triangles += done;
  std::printf("[ walk clock ] %llu triangles, %llu walks: rtl %llu clocks, model %llu\n",
              static_cast<unsigned long long>(done), static_cast<unsigned long long>(walks),
              static_cast<unsigned long long>(rtl_clocks), static_cast<unsigned long long>(model_clocks));
}

TEST(Rtl, RasterStallsChangeTimeOnly) {
  // The same triangles under growing stalls on either side: identical spans and samples, and
  // more cycles the more the environment holds back.
  std::mt19937_64 rng(14);
  std::vector<Triangle> tris;
  while (tris.size() < 40) {
    Triangle t;
    int W, H;
    if (random_triangle(rng, t, W, H) && W == 64) tris.push_back(t);
  }
  g_triangles += tris.size();
  SamplePattern pat = sample_pattern(AaMode::Rotated4, nullptr, 0);
  const std::vector<RasterJob> jobs = jobs_for(tris, pat);
  uint64_t prev = 0;
  for (uint32_t stall : {0u, 64u, 128u, 192u, 240u}) {
    RasterRtl in_only(RasterRtlEnv{stall, 0, 5}), out_only(RasterRtlEnv{0, stall, 5});
    const RasterRtlStats a = expect_same(in_only, jobs, "input stalls");
    const RasterRtlStats b = expect_same(out_only, jobs, "output stalls");
    if (stall) {
      // Setup's stalls cost time only where the unit waits for a triangle: it is offered the
      // next one while it still walks the last, so light input stalls may cost nothing.
      EXPECT_GE(a.cycles, prev) << stall;
      if (stall >= 192) {
        EXPECT_GT(a.cycles, prev) << stall;
      }
      EXPECT_GT(b.cycles, prev) << stall;
    } else {
      EXPECT_EQ(a.cycles, b.cycles);
    }
    if (!stall) prev = a.cycles;
  }
  print_counts("stalls");
}

TEST(Rtl, RasterCoreAndRtlAreInterchangeable) {
  // Through the core::Rasterizer interface, as the chip would call it.
  std::mt19937_64 rng(15);
  std::vector<Triangle> tris;
  while (tris.size() < 30) {
    Triangle t;
    int W, H;
    if (random_triangle(rng, t, W, H) && W == 64) tris.push_back(t);
  }
  const std::vector<RasterJob> jobs = jobs_for(tris, sample_pattern(AaMode::Grid2x2, nullptr, 0));
  RasterCore core;
  RasterRtl rtl;
  Rasterizer* impl[2] = {&core, &rtl};
  std::vector<RasterSpan> out[2];
  RasterResult r[2];
  for (int i = 0; i < 2; ++i) impl[i]->walk(jobs.data(), jobs.size(), out[i], r[i]);
  EXPECT_EQ(r[0].cycles, 0u);
  EXPECT_EQ(r[1].cycles, rtl.cycles());
  ASSERT_EQ(out[0].size(), out[1].size());
  for (size_t i = 0; i < out[0].size(); ++i) {
    const RasterSpan &a = out[0][i], &b = out[1][i];
    ASSERT_TRUE(a.job == b.job && a.span.y == b.span.y && a.span.x0 == b.span.x0 && a.span.x1 == b.span.x1) << i;
    for (int p = 0; p < jobs[a.job].t->plane_count; ++p) ASSERT_EQ(a.span.start[p], b.span.start[p]) << i;
  }
}

TEST(Rtl, RasterRefusesWhatItCannotHold) {
  RasterRtl rtl;
  Triangle t{};
  t.bbox = {0, 0, 4096, 10};
  t.plane_count = 4;
  std::vector<RasterSpan> out;
  RasterJob j{&t, 8, 8};
  EXPECT_THROW(rtl.run(&j, 1, out), std::invalid_argument);
  t.bbox = {-1, 0, 10, 10};
  EXPECT_THROW(rtl.run(&j, 1, out), std::invalid_argument);
  t.bbox = {0, 0, 10, 10};
  j.ox = 16;
  EXPECT_THROW(rtl.run(&j, 1, out), std::invalid_argument);
  j.ox = 8;
  EXPECT_THROW(rtl.run(&j, 1, out), std::invalid_argument);  // area2 = 0: no plane equation
  t.area2 = 1;
  j.t = nullptr;
  EXPECT_THROW(rtl.run(&j, 1, out), std::invalid_argument);
  EXPECT_TRUE(out.empty());
  // The unit still works afterwards.
  j.t = &t;
  for (int k = 0; k < 3; ++k) t.A[k] = t.B[k] = t.C[k] = t.bias[k] = 0;  // every edge E = 0: all in
  rtl.run(&j, 1, out);
  EXPECT_EQ(out.size(), 10u);
}

}  // namespace

namespace {

// A triangle whose edges keep everything (E = 0 everywhere, on a top-left edge): its spans are
// exactly the rows of its bounding box, so the expected cycles follow from the box alone.
Triangle box(int x0, int y0, int x1, int y1) {
  Triangle t{};
  t.bbox = {x0, y0, x1, y1};
  t.plane_count = 4;
  t.area2 = 1;
  for (int p = 0; p < 4; ++p) t.plane[p].dx = t.plane[p].dy = int64_t{1} << 20;
  return t;
}

TEST(Rtl, RasterLatencyAndThroughputAreAsDocumented) {
  using rg1::rtl::kRasterLatency;
  // One triangle: the first sample leaves kRasterLatency clocks after the triangle came in, then
  // one sample per clock, across span boundaries without a bubble, down to 1-sample spans.
  for (int w : {1, 2, 7, 64, 2048}) {
    for (int h : {1, 5, 33}) {
      const Triangle t = box(0, 100, w, 100 + h);
      const RasterJob j{&t, 8, 8};
      RasterRtl rtl;
      std::vector<RasterSpan> out;
      const RasterRtlStats st = expect_same(rtl, {j}, "box");
      EXPECT_EQ(st.first_sample, kRasterLatency) << w << "x" << h;
      EXPECT_EQ(st.cycles, kRasterLatency + uint64_t(w) * uint64_t(h)) << w << "x" << h;
      EXPECT_EQ(st.spans, uint64_t(h));
    }
  }
  // Rows outside the triangle cost the walker one clock each: 10 leading empty rows delay the
  // first sample by 10; behind a long span they are hidden.
  {
    Triangle t = box(0, 0, 100, 20);
    t.A[0] = 0;
    t.B[0] = 1;
    t.C[0] = -16 * 10 - 8;  // E = 16*py + 8 - 168 >= 0 from row 10 on (sample offset 8)
    RasterRtl rtl;
    const RasterRtlStats st = expect_same(rtl, {RasterJob{&t, 8, 8}}, "leading empty rows");
    EXPECT_EQ(st.first_sample, kRasterLatency + 10);
    EXPECT_EQ(st.cycles, kRasterLatency + 10 + 100 * 10);
  }
  // Back to back: the next triangle is taken once the last span is in the stepper, so its set-up
  // runs while that span leaves. Tiny triangles pay the whole latency each; a last span of at
  // least kRasterLatency samples hides it.
  {
    const Triangle a = box(0, 0, 1, 1), b = box(5, 5, 6, 6);
    RasterRtl rtl;
    const RasterRtlStats st = expect_same(rtl, {RasterJob{&a, 8, 8}, RasterJob{&b, 8, 8}}, "tiny pair");
    EXPECT_EQ(st.cycles, 2 * kRasterLatency + 1);  // b comes in as a's sample leaves
    const Triangle c = box(0, 0, 40, 1), d = box(0, 1, 40, 2);
    const RasterRtlStats st2 = expect_same(rtl, {RasterJob{&c, 8, 8}, RasterJob{&d, 8, 8}}, "long pair");
    EXPECT_EQ(st2.cycles, kRasterLatency + 80);  // d's set-up hidden behind c's 40 samples
  }
}

}  // namespace

namespace {

TEST(Rtl, RasterTraceWritesAnFstWithItsSignals) {
  const std::string path = ::testing::TempDir() + "rg1_raster_trace.fst";
  std::remove(path.c_str());
  uint64_t clocks = 0;
  {
    RasterRtl rtl;
    rtl.trace_to(path);
    const Triangle t = box(0, 0, 4, 3);
    std::vector<RasterSpan> out;
    const RasterJob j{&t, 8, 8};
    rtl.run(&j, 1, out);
    EXPECT_EQ(out.size(), 3u);
    clocks = rtl.cycles();
  }
  // Always compiled in: every run can record, and the time is the unit's own clock count.
  rg1::rtl::test::expect_fst(path, clocks, {"clk_i", "in_valid_i", "in_x0_i", "out_valid_o", "out_x_o"});
}

}  // namespace
