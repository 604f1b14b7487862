// The fused span loops (rtl_model/core/span_kernel.h) against shade_span_reference(), the
// generic Z-then-colour path: same bytes in video memory, same counters, same result, on random
// pixel states over random triangles and over synthetic spans whose planes straddle the clamp
// bounds. RG1_SPAN_KERNEL_CASES sets the number of random cases (default 1000; the full check
// is RG1_SPAN_KERNEL_CASES=200000).
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/core/span_kernel.h"

using namespace rg1::core;

namespace {

int cases_from_env(int fallback) {
  const char* v = std::getenv("RG1_SPAN_KERNEL_CASES");
  return v ? std::max(1, std::atoi(v)) : fallback;
}

constexpr int kWidth = 96, kHeight = 64;
constexpr uint32_t kMem = 1u << 16;  // depth at 0, colour at 32 KiB: room for Z24 and RGBA8888

struct Harness {
  std::mt19937_64 rng;
  explicit Harness(uint64_t seed) : rng(seed) {}

  uint32_t u(uint32_t n) { return static_cast<uint32_t>(rng() % n); }
  float uf(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }

  PixelState state() {
    PixelState ps;
    ps.depth_test = u(4) != 0;
    ps.depth_write = u(4) != 0;
    ps.depth_func = static_cast<DepthFunc>(u(8));
    ps.z24 = u(2) != 0;
    ps.rgb565 = u(2) != 0;
    ps.dither = u(2) != 0;
    ps.depth_base = 0;
    ps.depth_pitch = kWidth * depth_bytes(ps.z24);
    ps.color_base = 1u << 15;
    ps.color_pitch = kWidth * color_bytes(ps.rgb565);
    if (u(4) == 0) {
      // Planes anywhere, aligned or not: overlapping each other, running past the end of memory,
      // so that the per-triangle row check (SpanShader) meets every refusal of the per-span one.
      ps.depth_base = u(kMem);
      ps.color_base = u(kMem);
    }
    const uint32_t fog = u(3);
    ps.fog = fog != 0;
    ps.fog_per_pixel = fog == 2;
    ps.fog_kind = static_cast<FogKind>(u(4));
    ps.fog_start = uf(-2.0f, 4.0f);
    ps.fog_end = u(8) == 0 ? ps.fog_start : uf(-2.0f, 12.0f);
    ps.fog_density = uf(-0.5f, 2.0f);
    for (uint8_t& c : ps.fog_rgb) c = static_cast<uint8_t>(u(256));
    return ps;
  }

  ClipVertex vertex() {
    ClipVertex v;
    const float w = uf(0.5f, 4.0f);
    v.a[kX] = uf(-1.3f, 1.3f) * w;
    v.a[kY] = uf(-1.3f, 1.3f) * w;
    v.a[kZ] = uf(-0.1f, 1.1f) * w;  // beyond [0, w] too: Z clamps
    v.a[kW] = w;
    for (int k = kR; k <= kB; ++k) v.a[k] = uf(-0.2f, 1.2f);
    v.a[kFog] = uf(-0.1f, 1.1f);
    v.a[kDist] = uf(0.0f, 10.0f);
    return v;
  }

  void fill(VideoMemory& m) {
    for (uint32_t a = 0; a < m.size(); a += 4) m.write32(a, static_cast<uint32_t>(rng()));
  }
};

// The lane widths this CPU runs; the scalar loop first, as the reference of the others.
std::vector<SpanLanes> lane_widths() {
  std::vector<SpanLanes> w;
  for (SpanLanes l : {SpanLanes::kScalar, SpanLanes::k4, SpanLanes::k8})
    if (span_lanes_supported(l)) w.push_back(l);
  return w;
}
const char* lanes_name(SpanLanes l) { return l == SpanLanes::kScalar ? "scalar" : (l == SpanLanes::k4 ? "4 lanes" : "8 lanes"); }

// Restores the process-wide lane width when a test ends, however it ends.
struct LanesGuard {
  SpanLanes saved = span_lanes();
  ~LanesGuard() { set_span_lanes(saved); }
};

// Shades `s` with the fused path at every lane width and with the reference, on copies of
// `base`, and compares everything either path touches.
void expect_same(const Span& s, const Triangle& t, const PixelState& ps, const VideoMemory& base, const std::string& what) {
  LanesGuard guard;
  VideoMemory ref = base;
  Counters cr;
  const bool orf = shade_span_reference(s, t, ps, ref, cr);
  for (SpanLanes lanes : lane_widths()) {
    set_span_lanes(lanes);
    VideoMemory fused = base;
    Counters cf;
    const bool of = shade_span(s, t, ps, fused, cf);
    ASSERT_EQ(of, orf) << what << ", " << lanes_name(lanes);
    ASSERT_EQ(cf.v, cr.v) << what << ", " << lanes_name(lanes);
    ASSERT_EQ(std::memcmp(fused.raw(0), ref.raw(0), base.size()), 0) << what << ", " << lanes_name(lanes);
  }
}

}  // namespace

TEST(Pixel, FusedSpanMatchesReferenceOnRandomTriangles) {
  Harness h(0x5eed11);
  const int cases = cases_from_env(1000);
  VideoMemory base(kMem);
  h.fill(base);
  int spans = 0;
  for (int c = 0; c < cases; ++c) {
    const PixelState ps = h.state();
    SetupState ss;
    ss.width = kWidth;
    ss.height = kHeight;
    ss.cull = CullFace::None;
    ss.z24 = ps.z24;
    ss.flat = h.u(4) == 0;
    ss.fog_per_vertex = ps.fog && !ps.fog_per_pixel;
    ss.fog_per_pixel = ps.fog && ps.fog_per_pixel;
    const ClipVertex v0 = h.vertex(), v1 = h.vertex(), v2 = h.vertex();
    Triangle t;
    if (setup_triangle(ss, v0, v1, v2, &v0.a[kR], t) != SetupOutcome::Ok) continue;
    const int ox = static_cast<int>(h.u(16)), oy = static_cast<int>(h.u(16));
    SpanWalker walker(t, ox, oy);
    Span s;
    while (walker.next(s)) {
      expect_same(s, t, ps, base, "case " + std::to_string(c) + " row " + std::to_string(s.y));
      if (HasFatalFailure()) return;
      ++spans;
    }
  }
  EXPECT_GT(spans, cases);  // the triangles did cover something
}

TEST(Pixel, FusedSpanMatchesReferenceAtClampBounds) {
  // Synthetic planes whose ends sit on either side of 0 and of the format's maximum, with steps
  // up to the overflow guard of the clamp-free loop, so both loops of every key are taken.
  Harness h(0xc1a4b);
  const int cases = cases_from_env(1000);
  VideoMemory base(kMem);
  h.fill(base);
  int unclamped = 0, clamped = 0;
  for (int c = 0; c < cases; ++c) {
    const PixelState ps = h.state();
    Triangle t;
    t.fog_dmax = h.uf(0.0f, 20.0f);
    Span s;
    s.y = static_cast<int>(h.u(kHeight));
    s.x0 = static_cast<int>(h.u(kWidth));
    s.x1 = s.x0 + 1 + static_cast<int>(h.u(static_cast<uint32_t>(kWidth - s.x0)));
    const int64_t n = s.x1 - s.x0;
    const bool inside = h.u(2) != 0;
    for (int p = 0; p < kPlaneCount; ++p) {
      const int64_t max = p == kPlaneZ ? (ps.z24 ? 0xFFFFFF : 0xFFFF) : (p == kPlaneFog ? 256 : 255);
      // Ends in LSBs (1 << 24): in half the cases anywhere inside, else within 2 of a bound.
      auto end = [&]() -> int64_t {
        if (inside) return 1 + static_cast<int64_t>(h.u(static_cast<uint32_t>(max - 1)));
        return (h.u(2) ? 0 : max) - 2 + h.u(5);
      };
      const int64_t lo = end(), hi = end();
      // A multiply, not a shift: lo and hi may be negative (below the bound).
      const int64_t a = lo * (int64_t{1} << 24) + static_cast<int64_t>(h.u(1u << 24)) - (int64_t{1} << 23);
      const int64_t b = hi * (int64_t{1} << 24) + static_cast<int64_t>(h.u(1u << 24)) - (int64_t{1} << 23);
      s.start[p] = a;
      t.plane[p].dx = n > 1 ? (b - a) / (n - 1) : static_cast<int64_t>(h.rng() % (int64_t{1} << 30));
    }
    s.start[kPlaneQ] = 1 + static_cast<int64_t>(h.u(1u << 24));
    t.plane[kPlaneQ].dx = static_cast<int64_t>(h.u(1u << 12)) - (1 << 11);
    s.start[kPlaneDQ] = static_cast<int64_t>(h.u(1u << 24));
    t.plane[kPlaneDQ].dx = static_cast<int64_t>(h.u(1u << 12)) - (1 << 11);
    if (h.u(8) == 0) t.plane[kPlaneQ].dx = t.plane[kPlaneDQ].dx = 0;  // per-pixel fog flat along the span
    if (h.u(16) == 0) t.plane[kPlaneR].dx = int64_t{1} << (47 + h.u(3));  // around the overflow guard
    const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch +
                           static_cast<uint32_t>(s.x0) * depth_bytes(ps.z24);
    const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch +
                           static_cast<uint32_t>(s.x0) * color_bytes(ps.rgb565);
    const FogCoeffs fc = ps.fog && ps.fog_per_pixel
                             ? fog_coeffs(ps.fog_kind, true, ps.fog_start, ps.fog_end, ps.fog_density, t.fog_dmax)
                             : FogCoeffs{};
    if (fused_span_applies(s, ps, zaddr, caddr)) (span_key(s, t, ps, fc).clamp ? clamped : unclamped)++;
    expect_same(s, t, ps, base, "case " + std::to_string(c));
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(unclamped, cases / 20);
  EXPECT_GT(clamped, cases / 20);
}

TEST(Pixel, FusedSpanLeavesOverlappingRowsAndUnitsToTheReference) {
  PixelState ps;
  Span s;
  s.x0 = 0;
  s.x1 = 8;
  ps.depth_base = 0;
  EXPECT_FALSE(fused_span_applies(s, ps, 0, 8));   // colour row starts inside the depth row
  EXPECT_TRUE(fused_span_applies(s, ps, 0, 16));   // 8 Z16 samples end at byte 16
  ps.color_bias_lsb = 1;
  EXPECT_FALSE(fused_span_applies(s, ps, 0, 16));  // fault injection runs the reference
  ps.color_bias_lsb = 0;
  s.x1 = 0;
  EXPECT_FALSE(fused_span_applies(s, ps, 0, 16));  // empty span
}

TEST(Pixel, LaneLoopsMatchTheScalarLoopOnDirectedSpans) {
  // Every unclamped key the lanes take (Z none / 16 / 24 with every function and write enable;
  // fog none, per vertex, per pixel flat and varying; RGBA8888, RGB565 with and without dither;
  // Gouraud and flat) over spans of 1 to 27 samples (every tail of both widths, every dither
  // column), with plane ends on 0 and on the format's maximum and steps near the clamp-free
  // loop's overflow guard; the random stored depths make every outcome occur.
  ASSERT_TRUE(span_lanes_supported(SpanLanes::k4));
  Harness h(0x1a9e5);
  VideoMemory base(kMem);
  h.fill(base);
  int cases = 0;
  for (int format = 0; format < 3; ++format)  // RGBA8888, RGB565, RGB565 dithered
  for (int flat = 0; flat < 2; ++flat)
  for (int zk = 0; zk < 3; ++zk)
    for (uint32_t func = 0; func < 8; ++func)
      for (int fog = 0; fog < 4; ++fog)
        for (int len = 1; len <= 27; ++len) {
          PixelState ps;
          ps.rgb565 = format != 0;
          ps.dither = format == 2;
          ps.depth_test = zk != 0;
          ps.depth_write = zk != 0 && (func & 1) == 0;
          ps.depth_func = static_cast<DepthFunc>(func);
          ps.z24 = zk == 2;
          ps.depth_pitch = kWidth * depth_bytes(ps.z24);
          ps.color_base = 1u << 15;
          ps.color_pitch = kWidth * color_bytes(ps.rgb565);
          ps.fog = fog != 0;
          ps.fog_per_pixel = fog >= 2;
          ps.fog_kind = FogKind::Linear;
          ps.fog_start = 0.5f;
          ps.fog_end = 9.0f;
          for (uint8_t& c : ps.fog_rgb) c = static_cast<uint8_t>(h.u(256));
          Triangle t;
          t.fog_dmax = 10.0f;
          Span s;
          s.y = static_cast<int>(h.u(kHeight));
          s.x0 = static_cast<int>(h.u(static_cast<uint32_t>(kWidth - len + 1)));
          s.x1 = s.x0 + len;
          for (int p = 0; p < kPlaneCount; ++p) {
            const int64_t max = p == kPlaneZ ? (ps.z24 ? 0xFFFFFF : 0xFFFF) : (p == kPlaneFog ? 256 : 255);
            // From the lowest value that rounds to 0 up to the highest that rounds to max, or down.
            const int64_t lo = -(int64_t{1} << 23), hi = (max << 24) + (int64_t{1} << 23) - 1;
            const bool up = h.u(2) != 0;
            const int64_t a = up ? lo : hi;
            const int64_t span = (hi - lo) / (len > 1 ? len - 1 : 1);
            s.start[p] = a;
            t.plane[p].dx = len > 1 ? (up ? span : -span) : static_cast<int64_t>(h.rng() % (int64_t{1} << 47));
          }
          if (flat) {
            t.plane_first = kPlaneZ;  // setup's flat triangle: no colour plane, one rounded colour
            for (int k = 0; k < 3; ++k) {
              t.flat_rgb[k] = (static_cast<int64_t>(h.u(256)) << 24) + h.u(1u << 23);
              s.start[kPlaneR + k] = t.flat_rgb[k];  // as the walker starts every span of it
            }
          }
          s.start[kPlaneQ] = 1 << 23;
          t.plane[kPlaneQ].dx = fog == 3 ? 1000 : 0;
          s.start[kPlaneDQ] = 1 << 22;
          t.plane[kPlaneDQ].dx = fog == 3 ? 777 : 0;
          expect_same(s, t, ps, base, "format " + std::to_string(format) + " flat " + std::to_string(flat) + " z " +
                                          std::to_string(zk) + " func " + std::to_string(func) + " fog " +
                                          std::to_string(fog) + " length " + std::to_string(len));
          if (HasFatalFailure()) return;
          ++cases;
        }
  EXPECT_EQ(cases, 3 * 2 * 3 * 8 * 4 * 27);
}

TEST(Pixel, TriangleWalkMatchesSpanBySpan) {
  // SpanShader::shade_triangle() against SpanWalker + shade() per span, at every lane width: the
  // same bytes, counters, span and sample counts. Some planes are pushed out of range (a larger
  // step, or a shifted origin) so that both the box-wide clamp decision and the per-span one run;
  // states with planes anywhere in memory make it refuse, and then it must not have touched
  // anything.
  LanesGuard guard;
  Harness h(0x7a1c);
  const int cases = cases_from_env(1000);
  VideoMemory base(kMem);
  h.fill(base);
  int walked = 0, refused = 0;
  for (int c = 0; c < cases; ++c) {
    const PixelState ps = h.state();
    SetupState ss;
    ss.width = kWidth;
    ss.height = kHeight;
    ss.cull = CullFace::None;
    ss.z24 = ps.z24;
    ss.fog_per_vertex = ps.fog && !ps.fog_per_pixel;
    ss.fog_per_pixel = ps.fog && ps.fog_per_pixel;
    const ClipVertex v0 = h.vertex(), v1 = h.vertex(), v2 = h.vertex();
    Triangle t;
    if (setup_triangle(ss, v0, v1, v2, &v0.a[kR], t) != SetupOutcome::Ok) continue;
    if (h.u(3) == 0) {
      const int p = static_cast<int>(h.u(kPlaneFog + 1));
      if (h.u(2)) {
        t.plane[p].dx += static_cast<int64_t>(h.u(1u << 30)) - (1 << 29);
      } else {
        t.plane[p].nc += static_cast<i128>(h.u(1u << 20)) * t.area2 * 32;  // origin up by ~2^20 LSB / 2^11
      }
    }
    const int ox = static_cast<int>(h.u(16)), oy = static_cast<int>(h.u(16));
    for (SpanLanes lanes : lane_widths()) {
      set_span_lanes(lanes);
      VideoMemory whole = base, each = base;
      Counters cw, ce;
      uint32_t spans = 0, samples = 0;
      const SpanShader shader(t, ps, whole);
      const bool ok = shader.shade_triangle(ox, oy, whole, cw, spans, samples);
      const std::string what = "case " + std::to_string(c) + ", " + lanes_name(lanes);
      if (!ok) {
        ++refused;
        ASSERT_EQ(std::memcmp(whole.raw(0), base.raw(0), base.size()), 0) << what;
        ASSERT_EQ(cw.v, Counters{}.v) << what;
        continue;
      }
      ++walked;
      SpanWalker walker(t, ox, oy);
      Span s;
      uint32_t espans = 0, esamples = 0;
      while (walker.next(s)) {
        ASSERT_TRUE(shader.shade(s, each, ce)) << what;
        ++espans;
        esamples += static_cast<uint32_t>(s.x1 - s.x0);
      }
      ASSERT_EQ(spans, espans) << what;
      ASSERT_EQ(samples, esamples) << what;
      ASSERT_EQ(cw.v, ce.v) << what;
      ASSERT_EQ(std::memcmp(whole.raw(0), each.raw(0), base.size()), 0) << what;
    }
  }
  EXPECT_GT(walked, cases);
  EXPECT_GT(refused, cases / 20);
}
