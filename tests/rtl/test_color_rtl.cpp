// The colour write unit's RTL against the C++ core: every written byte, the SAMPLES_WRITTEN
// count and the final colour memory must agree bit for bit, under every stall pattern the
// environment can produce. Reference per sample: core::ColorUnitCore on a one-sample span; per
// span: core::shade_span() with its fused C++ colour loop; per scene: the functional chip.
//
// The random vector count is RG1_RTL_COLOR_VECTORS (default 200 000, about a second); the full
// run of docs/rtl.md is
//   RG1_RTL_COLOR_VECTORS=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.Color*'
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "driver/device.h"
#include "tests/common/chip_frames.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/core/color_unit.h"
#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/rtl/color_rtl.h"
#include "tests/rtl/fst_check.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"

namespace {

using rg1::core::ColorSpan;
using rg1::core::ColorSpanResult;
using rg1::core::ColorUnitCore;
using rg1::core::VideoMemory;
using rg1::rtl::ColorRtlEnv;
using rg1::rtl::ColorRtlStats;
using rg1::rtl::ColorSample;
using rg1::rtl::ColorUnitRtl;

uint64_t g_vectors = 0;  // samples compared, over the whole binary

uint64_t random_vector_count() {
  const char* e = std::getenv("RG1_RTL_COLOR_VECTORS");
  if (!e || !*e) return 200000;
  const unsigned long long v = std::strtoull(e, nullptr, 10);
  return v ? v : 200000;
}

// The C++ core, one sample at a time, in order. Returns SAMPLES_WRITTEN.
uint32_t reference(const std::vector<ColorSample>& v, VideoMemory& mem) {
  ColorUnitCore core;
  uint32_t written = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const ColorSample& x = v[i];
    const uint8_t pass = 1;
    const uint32_t rgb = x.rgb;
    const uint16_t fog = static_cast<uint16_t>(x.fog > 0xFFFF ? 0xFFFF : x.fog);
    ColorSpan s;
    s.addr = x.addr;
    s.count = 1;
    s.x0 = x.x;
    s.y = x.y;
    s.pass = &pass;
    s.rgb = &rgb;
    s.fog = &fog;
    s.rgb565 = x.rgb565;
    s.dither = x.dither;
    for (int k = 0; k < 3; ++k) s.fog_rgb[k] = static_cast<uint8_t>(x.fog_rgb >> (8 * k));
    s.bias_lsb = x.bias;
    ColorSpanResult r;
    EXPECT_TRUE(core.process_span(s, mem, r)) << "sample " << i;
    written += r.written;
  }
  return written;
}

// Runs v through RTL and core from the same initial memory and requires identical results.
ColorRtlStats expect_same(const std::vector<ColorSample>& v, const VideoMemory& init, const ColorRtlEnv& env,
                          const char* what) {
  VideoMemory mem_ref = init, mem_rtl = init;
  const uint32_t written = reference(v, mem_ref);
  ColorUnitRtl rtl(env);
  const ColorRtlStats st = rtl.run(v.data(), v.size(), mem_rtl);
  g_vectors += v.size();
  EXPECT_EQ(st.written, written) << what;
  EXPECT_EQ(st.mem_writes, v.size()) << what;
  if (std::memcmp(mem_rtl.raw(0), mem_ref.raw(0), init.size()) != 0) {
    // Name the first differing sample: rerun one at a time.
    for (size_t i = 0; i < v.size(); ++i) {
      VideoMemory a(init.size()), b(init.size());
      const std::vector<ColorSample> one{v[i]};
      reference(one, a);
      ColorUnitRtl u;
      u.run(one.data(), 1, b);
      if (std::memcmp(a.raw(0), b.raw(0), init.size()) != 0) {
        ADD_FAILURE() << what << ": sample " << i << " differs (addr 0x" << std::hex << v[i].addr << ", rgb 0x"
                      << v[i].rgb << ", fog_rgb 0x" << v[i].fog_rgb << std::dec << ", fog " << v[i].fog << ", bias "
                      << v[i].bias << ", rgb565 " << v[i].rgb565 << ", dither " << v[i].dither << ", x "
                      << int(v[i].x) << ", y " << int(v[i].y) << ")";
        return st;
      }
    }
    ADD_FAILURE() << what << ": final colour memory differs (order of writes)";
  }
  return st;
}

// Consecutive sample slots of the format from byte 0.
uint32_t slot(uint32_t i, bool rgb565) { return i * (rgb565 ? 2u : 4u); }

TEST(Rtl, ColorEveryChannelValueDitherPositionAndFormat) {
  // Exhaustive over what packing sees: every 8-bit value in every channel at every dither
  // position, RGB565 with and without dither, and RGBA8888. No fog, no bias.
  for (int f = 0; f < 3; ++f) {
    const bool rgb565 = f != 0, dither = f == 2;
    std::vector<ColorSample> v;
    for (uint32_t c = 0; c < 256; ++c)
      for (uint8_t y = 0; y < 4; ++y)
        for (uint8_t x = 0; x < 4; ++x) {
          ColorSample s;
          s.addr = slot(static_cast<uint32_t>(v.size()), rgb565);
          s.rgb = c | (255 - c) << 8 | ((c * 97 + 31) & 0xFF) << 16;
          s.rgb565 = rgb565;
          s.dither = dither;
          s.x = x;
          s.y = y;
          v.push_back(s);
        }
    VideoMemory mem(slot(static_cast<uint32_t>(v.size()), rgb565));
    expect_same(v, mem, {}, rgb565 ? (dither ? "rgb565 dithered" : "rgb565") : "rgba8888");
  }
}

TEST(Rtl, ColorFogBlendAtEveryAmount) {
  // Every channel value against every fog amount 0..256 (0: the colour, 256: the fog colour),
  // with fog colours at both ends and between, plus amounts above 256 (taken as 256).
  const uint32_t fog_colours[] = {0x000000, 0xFFFFFF, 0x4D80FE};
  for (const uint32_t fc : fog_colours) {
    std::vector<ColorSample> v;
    for (uint32_t c = 0; c < 256; ++c)
      for (uint32_t a = 0; a <= 260; ++a) {
        ColorSample s;
        s.addr = slot(static_cast<uint32_t>(v.size()), false);
        s.rgb = c | (255 - c) << 8 | (c ^ 0x5A) << 16;
        s.fog = a <= 256 ? a : 256 + (a - 256) * 63;  // 257, 319, ... 508
        s.fog_rgb = fc;
        v.push_back(s);
      }
    VideoMemory mem(slot(static_cast<uint32_t>(v.size()), false));
    expect_same(v, mem, {}, "fog blend");
  }
  // Fog 0 and full in RGB565 with dither: the blend feeds the dither unchanged.
  std::vector<ColorSample> v;
  for (uint32_t c = 0; c < 256; ++c)
    for (uint32_t a : {0u, 1u, 255u, 256u, 511u}) {
      ColorSample s;
      s.addr = slot(static_cast<uint32_t>(v.size()), true);
      s.rgb = c * 0x010101u;
      s.fog = a;
      s.fog_rgb = 0x10E0F8;
      s.rgb565 = true;
      s.dither = (c & 1) != 0;
      s.x = static_cast<uint8_t>(c & 3);
      s.y = static_cast<uint8_t>(c >> 2 & 3);
      v.push_back(s);
    }
  VideoMemory mem(slot(static_cast<uint32_t>(v.size()), true));
  expect_same(v, mem, {}, "fog 0 and full, rgb565");
}

TEST(Rtl, ColorBiasSaturatesEveryChannel) {
  // The fault-injection bias at and beyond the channel range, on colours at the ends.
  std::vector<ColorSample> v;
  for (const int bias : {-100000, -256, -255, -254, -1, 0, 1, 254, 255, 256, 100000})
    for (const uint32_t rgb : {0x000000u, 0xFFFFFFu, 0x01FE80u, 0x7F8081u})
      for (const uint32_t fog : {0u, 128u})
        for (const bool rgb565 : {false, true}) {
          ColorSample s;
          s.addr = slot(static_cast<uint32_t>(v.size()), false);  // 4-aligned suits both formats
          s.rgb = rgb;
          s.fog = fog;
          s.fog_rgb = 0x8040C0;
          s.bias = bias;
          s.rgb565 = rgb565;
          v.push_back(s);
        }
  VideoMemory mem(slot(static_cast<uint32_t>(v.size()), false));
  expect_same(v, mem, {}, "bias");
}

TEST(Rtl, ColorRgb565NeighboursShareAWordAndRepeatsLandInOrder) {
  // Two RGB565 samples in one word, alternating halves, and the same address over and over
  // with both formats: each write's strobes must leave its neighbour alone, and the last write
  // must win, under stalls on both sides.
  std::mt19937_64 rng(5);
  std::vector<ColorSample> v;
  for (uint32_t i = 0; i < 3000; ++i) {
    ColorSample s;
    s.rgb565 = (i % 7) != 6;
    s.addr = s.rgb565 ? 8 + 2 * static_cast<uint32_t>(rng() & 1) : 8;
    s.rgb = static_cast<uint32_t>(rng());
    s.fog = static_cast<uint32_t>(rng() % 300);
    s.fog_rgb = static_cast<uint32_t>(rng());
    s.dither = (rng() & 1) != 0;
    s.x = static_cast<uint8_t>(rng());
    s.y = static_cast<uint8_t>(rng());
    v.push_back(s);
  }
  VideoMemory mem(16);
  for (uint32_t i = 0; i < 16; ++i) *mem.raw(i) = static_cast<uint8_t>(0xA0 + i);
  for (const ColorRtlEnv env : {ColorRtlEnv{0, 0, 1}, ColorRtlEnv{96, 160, 2}, ColorRtlEnv{200, 200, 3}})
    expect_same(v, mem, env, "shared word");
}

TEST(Rtl, ColorStallsChangeTimeOnly) {
  std::mt19937_64 rng(17);
  std::vector<ColorSample> v;
  for (uint32_t i = 0; i < 4000; ++i) {
    ColorSample s;
    s.rgb565 = (rng() & 1) != 0;
    s.addr = static_cast<uint32_t>(rng() % 64) * 4 + (s.rgb565 ? 2u * static_cast<uint32_t>(rng() & 1) : 0u);
    s.rgb = static_cast<uint32_t>(rng());
    s.fog = static_cast<uint32_t>(rng() % 257);
    s.fog_rgb = static_cast<uint32_t>(rng());
    s.dither = (rng() & 1) != 0;
    s.x = static_cast<uint8_t>(rng());
    s.y = static_cast<uint8_t>(rng());
    v.push_back(s);
  }
  VideoMemory init(256);
  const ColorRtlStats base = expect_same(v, init, {}, "no stalls");
  const struct {
    const char* name;
    ColorRtlEnv env;
  } cases[] = {
      {"input bubbles", {160, 0, 3}},
      {"write stalls", {0, 160, 4}},
      {"both", {96, 96, 5}},
      {"memory almost never ready", {0, 250, 6}},
      {"input almost never valid", {250, 0, 7}},
  };
  for (const auto& c : cases) {
    const ColorRtlStats st = expect_same(v, init, c.env, c.name);
    EXPECT_GT(st.cycles, base.cycles) << c.name;
  }
}

TEST(Rtl, ColorRandomStreamsAgreeWithTheCore) {
  // Random samples in a small window (so overlapping writes are frequent), random formats,
  // dither, fog amounts (ends favoured), fog colours, biases now and then, random stalls.
  std::mt19937_64 rng(2026);
  const uint64_t want = random_vector_count();
  uint64_t samples = 0;
  int run = 0;
  while (samples < want) {
    const uint32_t window = 16u << (rng() % 7);  // 16 .. 1024 bytes
    const bool mixed = (rng() % 4) == 0;
    const bool fixed565 = (rng() & 1) != 0;
    const uint32_t n = 500 + static_cast<uint32_t>(rng() % 4000);
    std::vector<ColorSample> v(n);
    const uint32_t fog_rgb = static_cast<uint32_t>(rng());
    for (ColorSample& x : v) {
      x.rgb565 = mixed ? (rng() & 1) != 0 : fixed565;
      const uint32_t align = x.rgb565 ? 2 : 4;
      x.addr = static_cast<uint32_t>(rng() % (window / align)) * align;
      switch (rng() % 8) {
        case 0: x.rgb = (rng() & 1) ? 0xFFFFFF : 0; break;
        case 1: x.rgb = static_cast<uint32_t>(rng()) | 0xFF000000u; break;  // bits above 23 ignored
        default: x.rgb = static_cast<uint32_t>(rng()) & 0xFFFFFF; break;
      }
      switch (rng() % 6) {
        case 0: x.fog = 0; break;
        case 1: x.fog = 256; break;
        case 2: x.fog = 257 + static_cast<uint32_t>(rng() % 255); break;
        default: x.fog = static_cast<uint32_t>(rng() % 257); break;
      }
      x.fog_rgb = (rng() % 8) ? fog_rgb : static_cast<uint32_t>(rng());
      x.bias = (rng() % 16) ? 0 : static_cast<int>(rng() % 601) - 300;
      x.dither = (rng() % 3) != 0;
      x.x = static_cast<uint8_t>(rng());
      x.y = static_cast<uint8_t>(rng());
    }
    VideoMemory init(window);
    for (uint32_t a = 0; a < window; ++a) *init.raw(a) = static_cast<uint8_t>(rng());
    ColorRtlEnv env;
    const uint32_t stall_levels[] = {0, 0, 16, 64, 128, 200};
    env.in_stall = stall_levels[rng() % 6];
    env.wr_stall = stall_levels[rng() % 6];
    env.seed = rng();
    const std::string what = "random run " + std::to_string(run++);
    expect_same(v, init, env, what.c_str());
    if (HasFailure()) break;
    samples += n;
  }
  RecordProperty("random_samples", static_cast<int>(samples));
  std::printf("random colour samples: %llu in %d runs\n", static_cast<unsigned long long>(samples), run);
}

// A span of random planes: colour ramps that run past both ends of 0..255, and the fog planes
// of the path asked for.
struct RandomSpan {
  rg1::core::Span s;
  rg1::core::Triangle t{};
  rg1::core::PixelState ps;
};

RandomSpan random_span(std::mt19937_64& rng, uint32_t W, uint32_t H, uint32_t color_base, int fog_path) {
  RandomSpan r;
  rg1::core::PixelState& ps = r.ps;
  ps.depth_test = (rng() % 4) != 0;
  ps.depth_write = (rng() % 2) != 0;
  ps.depth_func = static_cast<rg1::core::DepthFunc>(rng() % 8);
  ps.depth_base = 0;
  ps.depth_pitch = W * 2;
  ps.rgb565 = (rng() & 1) != 0;
  ps.dither = (rng() & 1) != 0;
  ps.color_base = color_base;
  ps.color_pitch = W * 4;
  ps.fog = fog_path != 0;
  ps.fog_per_pixel = fog_path == 2;
  ps.fog_kind = static_cast<rg1::core::FogKind>(1 + rng() % 3);
  ps.fog_start = static_cast<float>(rng() % 50) / 10.0f;
  ps.fog_end = ps.fog_start + static_cast<float>(rng() % 80) / 10.0f;
  ps.fog_density = static_cast<float>(rng() % 100) / 50.0f;
  for (uint8_t& c : ps.fog_rgb) c = static_cast<uint8_t>(rng());
  ps.color_bias_lsb = (rng() % 8) ? 0 : static_cast<int>(rng() % 11) - 5;
  using namespace rg1::core;
  r.t.plane_count = fog_path == 2 ? kPlaneCount : fog_path == 1 ? kPlaneFog + 1 : kPlaneZ + 1;
  r.t.fog_dmax = 1.0f + static_cast<float>(rng() % 100) / 10.0f;
  rg1::core::Span& s = r.s;
  s.y = static_cast<int>(rng() % H);
  s.x0 = static_cast<int>(rng() % W);
  s.x1 = s.x0 + 1 + static_cast<int>(rng() % (W - static_cast<uint32_t>(s.x0)));
  const int64_t one = int64_t{1} << 24;  // one 8-bit LSB in the colour planes
  for (int p : {kPlaneR, kPlaneG, kPlaneB}) {
    s.start[p] = static_cast<int64_t>(rng() % (300 * static_cast<uint64_t>(one))) - 20 * one;
    r.t.plane[p].dx = static_cast<int64_t>(rng() % (8 * static_cast<uint64_t>(one))) - 4 * one;
  }
  s.start[kPlaneZ] = static_cast<int64_t>(rng() % 0x10000) << 24;
  r.t.plane[kPlaneZ].dx = static_cast<int64_t>(rng() % (int64_t{1} << 30)) - (int64_t{1} << 29);
  s.start[kPlaneFog] = static_cast<int64_t>(rng() % (280 * static_cast<uint64_t>(one))) - 10 * one;
  r.t.plane[kPlaneFog].dx = static_cast<int64_t>(rng() % (4 * static_cast<uint64_t>(one))) - 2 * one;
  const int64_t q1 = int64_t{1} << 40;  // Q and DQ: 0.24 plus the extra bits
  s.start[kPlaneQ] = static_cast<int64_t>(rng() % static_cast<uint64_t>(q1)) + q1 / 8;
  s.start[kPlaneDQ] = static_cast<int64_t>(rng() % static_cast<uint64_t>(s.start[kPlaneQ]));
  r.t.plane[kPlaneQ].dx = static_cast<int64_t>(rng() % static_cast<uint64_t>(q1 >> 10)) - (q1 >> 11);
  r.t.plane[kPlaneDQ].dx = static_cast<int64_t>(rng() % static_cast<uint64_t>(q1 >> 10)) - (q1 >> 11);
  return r;
}

TEST(Rtl, ColorSpansAgreeWithShadeSpan) {
  // The real pixel pipeline as reference: shade_span() with its fused C++ colour loop on one
  // memory; shade_span() with ColorUnitCore and with ColorUnitRtl installed on two others. Z and
  // fog (none, per vertex, per pixel) run as in the chip, so the pass masks and fog amounts are
  // the pipeline's own.
  std::mt19937_64 rng(314);
  constexpr uint32_t W = 256, H = 16;
  const uint32_t color_base = W * H * 2;
  VideoMemory mem_ref(color_base + W * H * 4);
  for (uint32_t a = 0; a < mem_ref.size(); ++a) *mem_ref.raw(a) = static_cast<uint8_t>(rng());
  VideoMemory mem_core = mem_ref, mem_rtl = mem_ref;
  ColorUnitCore core;
  ColorUnitRtl rtl(ColorRtlEnv{48, 48, rng()});
  uint64_t samples = 0;
  for (int k = 0; k < 900; ++k) {
    RandomSpan r = random_span(rng, W, H, color_base, k % 3);
    rg1::core::Counters c_ref, c_core, c_rtl;
    ASSERT_TRUE(rg1::core::shade_span(r.s, r.t, r.ps, mem_ref, c_ref));
    r.ps.units.color = &core;
    ASSERT_TRUE(rg1::core::shade_span(r.s, r.t, r.ps, mem_core, c_core));
    r.ps.units.color = &rtl;
    ASSERT_TRUE(rg1::core::shade_span(r.s, r.t, r.ps, mem_rtl, c_rtl));
    EXPECT_EQ(c_ref.v, c_core.v) << "span " << k;
    EXPECT_EQ(c_ref.v, c_rtl.v) << "span " << k;
    samples += static_cast<uint32_t>(r.s.x1 - r.s.x0);
  }
  g_vectors += samples;
  EXPECT_EQ(std::memcmp(mem_ref.raw(0), mem_core.raw(0), mem_ref.size()), 0) << "ColorUnitCore differs from shade_span";
  EXPECT_EQ(std::memcmp(mem_ref.raw(0), mem_rtl.raw(0), mem_ref.size()), 0) << "ColorUnitRtl differs from shade_span";
  RecordProperty("span_samples", static_cast<int>(samples));
  std::printf("colour span samples: %llu\n", static_cast<unsigned long long>(samples));
}

TEST(Rtl, ColorRefusesWhatTheCoreRefuses) {
  ColorUnitCore core;
  ColorUnitRtl rtl;
  VideoMemory a(64), b(64);
  const uint8_t pass[4] = {1, 1, 1, 1};
  const uint32_t rgb[4] = {1, 2, 3, 4};
  ColorSpanResult r;
  struct Bad {
    uint32_t addr;
    bool rgb565;
  } const bad[] = {{1, true}, {2, false}, {60, false}, {58, true}};  // odd, not on a word, past the end (twice)
  for (const Bad& x : bad) {
    ColorSpan s;
    s.addr = x.addr;
    s.count = 4;
    s.pass = pass;
    s.rgb = rgb;
    s.rgb565 = x.rgb565;
    EXPECT_FALSE(core.process_span(s, a, r)) << x.addr;
    EXPECT_FALSE(rtl.process_span(s, b, r)) << x.addr;
  }
  EXPECT_EQ(rtl.cycles(), 0u);
  // A span with no passing sample is valid and costs the RTL nothing.
  const uint8_t none[4] = {0, 0, 0, 0};
  ColorSpan s;
  s.count = 4;
  s.pass = none;
  s.rgb = rgb;
  EXPECT_TRUE(rtl.process_span(s, b, r));
  EXPECT_EQ(r.written, 0u);
  EXPECT_EQ(rtl.cycles(), 0u);
}

TEST(Rtl, ColorThroughputIsOneSamplePerClock) {
  // Unstalled, n samples take n + 2 cycles: one per clock plus S1 and the write register.
  ColorUnitRtl rtl;
  constexpr uint32_t n = 8192;
  VideoMemory mem(n * 4);
  std::vector<ColorSample> v(n);
  for (uint32_t i = 0; i < n; ++i) {
    v[i].addr = i * 4;
    v[i].rgb = i * 2654435761u;
    v[i].fog = i % 257;
  }
  const ColorRtlStats st = rtl.run(v.data(), n, mem);
  EXPECT_EQ(st.cycles, n + 2u);
  EXPECT_EQ(st.written, n);
  EXPECT_EQ(st.mem_writes, n);
  EXPECT_EQ(rtl.run(v.data(), 1, mem).cycles, 3u);  // latency: accepted at t, written at t + 2
  // Spans through process_span drain at the end: n + 2 each.
  std::vector<uint8_t> pass(64, 1);
  std::vector<uint32_t> rgb(64, 0x123456);
  ColorSpan s;
  s.count = 64;
  s.pass = pass.data();
  s.rgb = rgb.data();
  ColorSpanResult r;
  ASSERT_TRUE(rtl.process_span(s, mem, r));
  EXPECT_EQ(r.cycles, 66u);
  std::printf("cycles/sample (%u samples): %.5f\n", n, static_cast<double>(st.cycles) / n);
}

TEST(Rtl, ColorTraceWritesAnFstWithItsSignals) {
  const std::string path = ::testing::TempDir() + "rg1_color_trace.fst";
  std::remove(path.c_str());
  uint64_t clocks = 0;
  {
    ColorUnitRtl rtl;
    rtl.trace_to(path);
    VideoMemory mem(64);
    std::vector<ColorSample> v(16);
    for (uint32_t i = 0; i < 16; ++i) v[i].addr = 4 * i;
    rtl.run(v.data(), v.size(), mem);
    clocks = rtl.cycles();
  }
  // Always compiled in: every run can record, and the time is the unit's own clock count.
  rg1::rtl::test::expect_fst(path, clocks, {"clk_i", "in_valid_i", "in_rgb_i", "mem_wr_valid_o", "mem_wr_data_o"});
}

// Whole scenes through the functional chip: the C++ cores against the verilated colour unit,
// alone and with the verilated Z unit: same image, same memory (every buffer), same counters.
using Frame = rg1::test::ChipFrame;
const auto render_frame = rg1::test::render_with_units;

TEST(Rtl, ChipScenesIdenticalWithTheRtlColourUnit) {
  using namespace rg1;
  struct Case {
    const char* file;
    scene::ColorFormat format;
    bool dither;
  } const cases[] = {
      {"scenes/demo.json", scene::ColorFormat::RGBA8888, false},
      {"scenes/demo.json", scene::ColorFormat::RGB565, true},
      {"scenes/fog.json", scene::ColorFormat::RGB565, false},
      {"scenes/fog.json", scene::ColorFormat::RGBA8888, false},
  };
  for (const Case& c : cases) {
    scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/" + c.file);
    s.viewport = {160, 120};  // a quarter of the pixels keeps the verilated run short
    s.state.color_format = c.format;
    s.state.dither = c.dither;
    const std::string what = std::string(c.file) + (c.format == scene::ColorFormat::RGB565 ? " rgb565" : " rgba8888");
    rtl::ColorUnitRtl color;
    rtl::ZUnitRtl z;
    core::PixelUnits only_color, both;
    only_color.color = &color;
    both.color = &color;
    both.zunit = &z;
    const Frame a = render_frame(s, {}), b = render_frame(s, only_color);
    const uint64_t cycles_alone = color.cycles();
    const Frame d = render_frame(s, both);
    EXPECT_EQ(a.image, b.image) << what;
    EXPECT_TRUE(a.memory == b.memory) << what;
    EXPECT_EQ(a.counters.v, b.counters.v) << what;
    EXPECT_EQ(a.image, d.image) << what << ", with the RTL Z unit";
    EXPECT_TRUE(a.memory == d.memory) << what << ", with the RTL Z unit";
    EXPECT_EQ(a.counters.v, d.counters.v) << what << ", with the RTL Z unit";
    EXPECT_GT(cycles_alone, 10000u) << what;
  }
}

// Printed last so the figure covers every test that ran in this process.
class VectorCount : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("colour RTL vs core: %llu samples compared\n", static_cast<unsigned long long>(g_vectors));
  }
};
[[maybe_unused]] const auto* const g_env = ::testing::AddGlobalTestEnvironment(new VectorCount);

}  // namespace
