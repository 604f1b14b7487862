// The Z unit's RTL against the C++ core: pass/fail, counters and the final depth memory must
// agree bit for bit, under every memory latency and stall pattern the environment can produce.
// Reference per sample: core::ZUnitCore on a one-sample span; per span: core::shade_span itself.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/zunit_if.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "tests/rtl/fst_check.h"

namespace {

using rg1::core::DepthFunc;
using rg1::core::VideoMemory;
using rg1::core::ZSpan;
using rg1::core::ZSpanResult;
using rg1::core::ZUnitCore;
using rg1::rtl::ZRtlEnv;
using rg1::rtl::ZRtlStats;
using rg1::rtl::ZSample;
using rg1::rtl::ZUnitRtl;

constexpr DepthFunc kFuncs[] = {DepthFunc::Never,        DepthFunc::Less,    DepthFunc::Equal,
                                DepthFunc::LessEqual,    DepthFunc::Greater, DepthFunc::NotEqual,
                                DepthFunc::GreaterEqual, DepthFunc::Always};

// The plane value whose rounded depth is d.
int64_t plane_of(uint32_t d) { return int64_t{d} << 24; }

// Any 64-bit pattern as a plane value, short of the top 2^23 where the C++ core's v + 2^23
// would overflow (no interpolator gets near it).
int64_t plane_from_bits(uint64_t bits) {
  const int64_t top = std::numeric_limits<int64_t>::max() - (int64_t{1} << 23);
  const int64_t v = static_cast<int64_t>(bits);
  return v > top ? top : v;
}

struct RefResult {
  std::vector<uint8_t> pass;
  uint32_t z_failed = 0, z_writes = 0;
};

// The C++ core, one sample at a time, in order.
RefResult reference(const std::vector<ZSample>& v, VideoMemory& mem) {
  ZUnitCore core;
  RefResult r;
  r.pass.resize(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const ZSample& x = v[i];
    ZSpan s;
    s.addr = x.addr;
    s.count = 1;
    s.z = x.plane;
    s.func = x.func;
    s.test = x.test;
    s.write = x.write;
    s.z24 = x.z24;
    ZSpanResult sr;
    EXPECT_TRUE(core.process_span(s, mem, &r.pass[i], sr)) << "sample " << i;
    r.z_failed += sr.z_failed;
    r.z_writes += sr.z_writes;
  }
  return r;
}

uint64_t g_vectors = 0;  // samples compared, over the whole binary

// Runs v through RTL and core from the same initial memory and requires identical results.
ZRtlStats expect_same(const std::vector<ZSample>& v, const VideoMemory& init, const ZRtlEnv& env,
                      const char* what) {
  VideoMemory mem_ref = init, mem_rtl = init;
  const RefResult ref = reference(v, mem_ref);
  ZUnitRtl rtl(env);
  std::vector<uint8_t> pass(v.size(), 0xAA);
  const ZRtlStats st = rtl.run(v.data(), v.size(), mem_rtl, pass.data());
  g_vectors += v.size();
  for (size_t i = 0; i < v.size(); ++i) {
    if (pass[i] != ref.pass[i]) {
      ADD_FAILURE() << what << ": pass differs at sample " << i << " (addr 0x" << std::hex
                    << v[i].addr << std::dec << ", func " << int(v[i].func) << ", z24 "
                    << v[i].z24 << "): rtl " << int(pass[i]) << ", core " << int(ref.pass[i]);
      break;
    }
  }
  EXPECT_EQ(st.z_failed, ref.z_failed) << what;
  EXPECT_EQ(st.z_writes, ref.z_writes) << what;
  EXPECT_EQ(std::memcmp(mem_rtl.raw(0), mem_ref.raw(0), init.size()), 0)
      << what << ": final depth memory differs";
  return st;
}

VideoMemory random_memory(uint32_t bytes, std::mt19937_64& rng) {
  VideoMemory m(bytes);
  for (uint32_t i = 0; i < bytes; ++i) *m.raw(i) = static_cast<uint8_t>(rng());
  return m;
}

TEST(Rtl, ZUnitAllFunctionsAtEqualLessGreaterZeroAndMax) {
  // Every function against stored values below, equal to and above the incoming one, at the
  // ends of the range, for both formats and all four enable combinations.
  std::vector<ZSample> v;
  VideoMemory mem(1 << 16);
  uint32_t addr = 0;
  for (bool z24 : {false, true}) {
    const uint32_t max = z24 ? 0xFFFFFFu : 0xFFFFu;
    const uint32_t zb = z24 ? 4 : 2;
    const uint32_t values[] = {0, 1, 2, max / 2, max - 1, max};
    for (DepthFunc f : kFuncs)
      for (uint32_t in : values)
        for (uint32_t old : values)
          for (int en = 0; en < 4; ++en) {
            if (z24) {
              mem.write32(addr, old);
            } else {
              mem.write16(addr, static_cast<uint16_t>(old));
            }
            v.push_back({addr, plane_of(in), f, (en & 1) != 0, (en & 2) != 0, z24});
            addr += zb;
          }
    addr = (addr + 3) & ~3u;
  }
  ASSERT_LT(addr, mem.size());
  expect_same(v, mem, {}, "directed functions");
}

TEST(Rtl, ZUnitRoundsAndClampsThePlaneValue) {
  // Around every rounding boundary, below zero, above the format's maximum, and the int64 ends
  // (the top end stops where the C++ core's v + 2^23 would overflow).
  const int64_t half = int64_t{1} << 23;
  std::vector<int64_t> planes = {std::numeric_limits<int64_t>::min(),
                                 std::numeric_limits<int64_t>::max() - half,
                                 -1, 0, 1, half - 1, half, half + 1,
                                 -half, -half - 1, -half + 1};
  for (uint32_t d : {0u, 1u, 2u, 0x7FFFu, 0xFFFEu, 0xFFFFu, 0x10000u, 0xFFFFFEu, 0xFFFFFFu,
                     0x1000000u, 0x7FFFFFFFu}) {
    for (int64_t off : {-half - 1, -half, -half + 1, int64_t{-1}, int64_t{0}, int64_t{1},
                        half - 1, half, half + 1})
      planes.push_back(plane_of(d) + off);
  }
  for (bool z24 : {false, true}) {
    std::vector<ZSample> v;
    VideoMemory mem(8 * static_cast<uint32_t>(planes.size()) + 64);
    uint32_t addr = 0;
    // ALWAYS with writes: the stored value is exactly the rounded plane value.
    for (int64_t p : planes) {
      v.push_back({addr, p, DepthFunc::Always, true, true, z24});
      addr += z24 ? 4 : 2;
    }
    // EQUAL against the rounded value the core computes: passes only when both round alike.
    for (int64_t p : planes) {
      const uint32_t d = rg1::core::depth_from_plane(p, z24);
      if (z24) {
        mem.write32(addr, d);
      } else {
        mem.write16(addr, static_cast<uint16_t>(d));
      }
      v.push_back({addr, p, DepthFunc::Equal, true, false, z24});
      addr += z24 ? 4 : 2;
    }
    expect_same(v, mem, {}, z24 ? "rounding z24" : "rounding z16");
  }
}

TEST(Rtl, ZUnitCompareSeesTheTopByteOfAZ24Word) {
  // The C++ core compares the whole stored 32-bit word; a clear with CLEAR_DEPTH above 2^24 - 1
  // leaves such words, so the RTL must compare them the same way.
  std::vector<ZSample> v;
  VideoMemory mem(4096);
  uint32_t addr = 0;
  for (DepthFunc f : kFuncs)
    for (uint32_t top : {0x01u, 0x80u, 0xFFu}) {
      mem.write32(addr, (top << 24) | 0x000123u);
      v.push_back({addr, plane_of(0x000123), f, true, true, true});
      addr += 4;
    }
  expect_same(v, mem, {}, "z24 top byte");
}

TEST(Rtl, ZUnitBackToBackSameAddressReadAfterWrite) {
  // Each sample reads what the one before it wrote, before that write has reached memory: the
  // RTL must forward it. Also two Z16 samples sharing a word, and Z16/Z24 overlapping.
  std::mt19937_64 rng(7);
  for (uint32_t latency : {1u, 2u, 3u, 5u, 7u, 8u, 12u}) {
    for (bool z24 : {false, true}) {
      std::vector<ZSample> v;
      // Same address, LESS with a falling depth: every sample passes and writes.
      for (uint32_t i = 0; i < 200; ++i)
        v.push_back({16, plane_of(60000 - 7 * i), DepthFunc::Less, true, true, z24});
      // Same address, GREATER against a rising depth with a few equal repeats.
      for (uint32_t i = 0; i < 200; ++i)
        v.push_back({16, plane_of(100 + i / 3 * 5), DepthFunc::Greater, true, true, z24});
      // Random functions on two addresses only.
      for (uint32_t i = 0; i < 400; ++i)
        v.push_back({(rng() & 1) ? 16u : 20u, plane_of(static_cast<uint32_t>(rng() % 64)),
                     kFuncs[rng() % 8], (rng() % 8) != 0, (rng() % 4) != 0, z24});
      VideoMemory mem(64);
      mem.write32(16, 0xFFFFFF);
      mem.write32(20, 0xFFFFFF);
      ZRtlEnv env;
      env.read_latency = latency;
      expect_same(v, mem, env, "same address");
    }
    // Z16 neighbours in one word, alternating, and Z24 words over the same bytes.
    std::vector<ZSample> v;
    for (uint32_t i = 0; i < 600; ++i) {
      const bool z24 = (i % 5) == 4;
      const uint32_t addr = z24 ? 8 : 8 + 2 * (i & 1);
      v.push_back({addr, plane_of(static_cast<uint32_t>(rng() % 48)), kFuncs[rng() % 8],
                   (rng() % 8) != 0, (rng() % 3) != 0, z24});
    }
    VideoMemory mem(32);
    ZRtlEnv env;
    env.read_latency = latency;
    expect_same(v, mem, env, "shared word");
  }
}

TEST(Rtl, ZUnitStallsOnMemoryAndOutputChangeTimeOnly) {
  // One vector set under many environments: identical results, more cycles when stalled.
  std::mt19937_64 rng(11);
  std::vector<ZSample> v;
  for (uint32_t i = 0; i < 2000; ++i) {
    const bool z24 = (rng() & 1) != 0;
    const uint32_t addr = static_cast<uint32_t>(rng() % 32) * 4 + (z24 ? 0u : 2u * static_cast<uint32_t>(rng() & 1));
    v.push_back({addr, plane_of(static_cast<uint32_t>(rng() % 256)), kFuncs[rng() % 8],
                 (rng() % 8) != 0, (rng() % 4) != 0, z24});
  }
  VideoMemory init = random_memory(128, rng);
  for (uint32_t i = 0; i < 128; i += 4) init.write32(i, init.raw(i)[0]);  // small depths
  const ZRtlStats base = expect_same(v, init, {}, "no stalls");
  struct Case {
    const char* name;
    ZRtlEnv env;
  } cases[] = {
      {"read request stalls", {1, 0, 160, 0, 0, 0, 3}},
      {"response stalls", {1, 0, 0, 160, 0, 0, 4}},
      {"write stalls", {1, 0, 0, 0, 160, 0, 5}},
      {"output stalls", {1, 0, 0, 0, 0, 160, 6}},
      {"input bubbles", {1, 160, 0, 0, 0, 0, 7}},
      {"all at once, slow memory", {9, 64, 96, 96, 96, 96, 8}},
      {"output almost never ready", {2, 0, 0, 0, 0, 250, 9}},
  };
  for (const Case& c : cases) {
    const ZRtlStats st = expect_same(v, init, c.env, c.name);
    EXPECT_GT(st.cycles, base.cycles) << c.name;
  }
}

TEST(Rtl, ZUnitRandomStreamsAgreeWithTheCore) {
  // Random samples in a small window (so same-word hazards are frequent), random formats,
  // functions, enables and depths near the stored ones, under random latency and stalls.
  // The count is RG1_RTL_ZUNIT_VECTORS (default 150 000); the full run of docs/rtl.md is
  //   RG1_RTL_ZUNIT_VECTORS=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.ZUnit*'
  std::mt19937_64 rng(2024);
  const char* e = std::getenv("RG1_RTL_ZUNIT_VECTORS");
  const uint64_t want = e && std::strtoull(e, nullptr, 10) ? std::strtoull(e, nullptr, 10) : 150000;
  uint64_t samples = 0;
  int run = 0;
  while (samples < want) {
    const uint32_t window = 16u << (rng() % 6);  // 16 .. 512 bytes
    const bool mixed = (rng() % 4) == 0;         // both formats over the same bytes
    const bool fixed_z24 = (rng() & 1) != 0;
    const uint32_t n = 200 + static_cast<uint32_t>(rng() % 1800);
    std::vector<ZSample> v(n);
    for (ZSample& x : v) {
      x.z24 = mixed ? (rng() & 1) != 0 : fixed_z24;
      const uint32_t align = x.z24 ? 4 : 2;
      x.addr = static_cast<uint32_t>(rng() % (window / align)) * align;
      const uint32_t max = x.z24 ? 0xFFFFFF : 0xFFFF;
      switch (rng() % 4) {
        case 0: x.plane = plane_from_bits((rng() >> (rng() % 64)) - (uint64_t{1} << 40)); break;
        case 1: x.plane = plane_of(static_cast<uint32_t>(rng() % 16)) + static_cast<int64_t>(rng() % (1u << 24)); break;
        case 2: x.plane = plane_of(max - static_cast<uint32_t>(rng() % 16)); break;
        default: x.plane = plane_of(static_cast<uint32_t>(rng() % (max + 1))); break;
      }
      x.func = kFuncs[rng() % 8];
      x.test = (rng() % 6) != 0;
      x.write = (rng() % 4) != 0;
    }
    VideoMemory init = random_memory(window, rng);
    if (rng() & 1) {  // small stored depths too, so EQUAL and friends see equal values
      for (uint32_t a = 0; a < window; ++a) init.raw(a)[0] = static_cast<uint8_t>(a % 16 == 0 ? rng() % 16 : 0);
    }
    ZRtlEnv env;
    env.read_latency = 1 + static_cast<uint32_t>(rng() % 12);
    const uint32_t stall_levels[] = {0, 0, 16, 64, 128, 200};
    env.in_stall = stall_levels[rng() % 6];
    env.rd_req_stall = stall_levels[rng() % 6];
    env.rd_rsp_stall = stall_levels[rng() % 6];
    env.wr_stall = stall_levels[rng() % 6];
    env.out_stall = stall_levels[rng() % 6];
    env.seed = rng();
    const std::string what = "random run " + std::to_string(run++);
    expect_same(v, init, env, what.c_str());
    if (HasFailure()) break;
    samples += n;
  }
  RecordProperty("random_samples", static_cast<int>(samples));
  std::printf("random samples: %llu in %d runs\n", static_cast<unsigned long long>(samples), run);
}

TEST(Rtl, ZUnitSpansAgreeWithShadeSpan) {
  // The real pixel pipeline as reference: shade_span() with the C++ core on one memory,
  // ZUnitRtl::process_span on another; the pass mask is read back from colour write.
  std::mt19937_64 rng(99);
  constexpr uint32_t W = 320, H = 16;
  uint64_t samples = 0;
  for (bool z24 : {false, true}) {
    const uint32_t zb = z24 ? 4 : 2;
    const uint32_t depth_base = 0, color_base = W * H * 4;
    VideoMemory mem_ref(color_base + W * H * 4);
    for (uint32_t a = 0; a < W * H * zb; ++a) *mem_ref.raw(a) = static_cast<uint8_t>(rng());
    VideoMemory mem_rtl = mem_ref;
    ZUnitRtl rtl(ZRtlEnv{1 + static_cast<uint32_t>(rng() % 4), 0, 32, 32, 32, 0, rng()});
    for (int k = 0; k < 600; ++k) {
      rg1::core::PixelState ps;
      ps.depth_test = (rng() % 6) != 0;
      ps.depth_write = (rng() % 4) != 0;
      ps.depth_func = kFuncs[rng() % 8];
      ps.z24 = z24;
      ps.depth_base = depth_base;
      ps.depth_pitch = W * zb;
      ps.color_base = color_base;
      ps.color_pitch = W * 4;
      rg1::core::Triangle t{};
      t.plane_count = rg1::core::kPlaneZ + 1;
      const uint32_t max = z24 ? 0xFFFFFF : 0xFFFF;
      t.plane[rg1::core::kPlaneZ].dx = static_cast<int64_t>(rng() % (int64_t{1} << 30)) - (int64_t{1} << 29);
      rg1::core::Span s;
      s.y = static_cast<int>(rng() % H);
      s.x0 = static_cast<int>(rng() % W);
      s.x1 = s.x0 + 1 + static_cast<int>(rng() % (W - static_cast<uint32_t>(s.x0)));
      s.start[rg1::core::kPlaneZ] = plane_of(static_cast<uint32_t>(rng() % (max + 1)));
      const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
      const uint32_t crow = color_base + static_cast<uint32_t>(s.y) * W * 4 + static_cast<uint32_t>(s.x0) * 4;
      std::memset(mem_ref.raw(crow), 0, n * 4);  // pack8888 sets alpha: written means non-zero

      rg1::core::Counters cnt;
      ASSERT_TRUE(rg1::core::shade_span(s, t, ps, mem_ref, cnt));
      ZSpan zs;
      zs.addr = depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * zb;
      zs.count = n;
      zs.z = s.start[rg1::core::kPlaneZ];
      zs.dz = t.plane[rg1::core::kPlaneZ].dx;
      zs.func = ps.depth_func;
      zs.test = ps.depth_test;
      zs.write = ps.depth_write;
      zs.z24 = z24;
      std::vector<uint8_t> pass(n);
      ZSpanResult r;
      ASSERT_TRUE(rtl.process_span(zs, mem_rtl, pass.data(), r));
      for (uint32_t i = 0; i < n; ++i) {
        uint32_t c;
        std::memcpy(&c, mem_ref.raw(crow + 4 * i), 4);
        ASSERT_EQ(pass[i], c != 0 ? 1 : 0) << "span " << k << " sample " << i;
      }
      EXPECT_EQ(r.z_failed, cnt.get(rg1::regs::Counter::Z_FAILED)) << "span " << k;
      EXPECT_EQ(r.z_writes, cnt.get(rg1::regs::Counter::Z_WRITES)) << "span " << k;
      samples += n;
      g_vectors += n;
    }
    ASSERT_EQ(std::memcmp(mem_ref.raw(depth_base), mem_rtl.raw(depth_base), W * H * zb), 0)
        << "depth buffers differ, z24 " << z24;
  }
  RecordProperty("span_samples", static_cast<int>(samples));
  std::printf("span samples: %llu\n", static_cast<unsigned long long>(samples));
}

TEST(Rtl, ZUnitRefusesWhatTheCoreRefuses) {
  ZUnitCore core;
  ZUnitRtl rtl;
  VideoMemory a(64), b(64);
  uint8_t pass[64];
  ZSpanResult r;
  const ZSpan bad[] = {
      {1, 4, 0, 0, DepthFunc::Less, true, true, false},   // Z16 at an odd address
      {2, 4, 0, 0, DepthFunc::Less, true, true, true},    // Z24 not on a word
      {60, 4, 0, 0, DepthFunc::Less, true, true, false},  // runs past the end
  };
  for (const ZSpan& s : bad) {
    EXPECT_FALSE(core.process_span(s, a, pass, r));
    EXPECT_FALSE(rtl.process_span(s, b, pass, r));
  }
  EXPECT_EQ(rtl.cycles(), 0u);
}

TEST(Rtl, ZUnitThroughputIsOneSamplePerClock) {
  // With a 1-cycle memory and no stalls a span of n samples takes n + 2 + L cycles: one per
  // clock plus the pipeline's fill (S1, DEC, result out) and the memory latency L.
  ZUnitRtl rtl;
  VideoMemory mem(1 << 16);
  constexpr uint32_t n = 8192;
  std::vector<ZSample> v(n);
  for (uint32_t i = 0; i < n; ++i) v[i] = {2 * i, plane_of(i), DepthFunc::Less, true, true, false};
  for (uint32_t i = 0; i < n; ++i) mem.write16(2 * i, 0xFFFF);
  std::vector<uint8_t> pass(n);
  const ZRtlStats st = rtl.run(v.data(), n, mem, pass.data());
  EXPECT_EQ(st.cycles, n + 3u);
  EXPECT_EQ(st.z_writes, n);
  const double cps = static_cast<double>(st.cycles) / n;
  RecordProperty("cycles_per_sample_x10000", static_cast<int>(cps * 10000));
  std::printf("cycles/sample (L=1, %u samples): %.5f\n", n, cps);

  // Latency L below MaxOutstanding (8) keeps the rate; one sample alone shows the latency.
  for (uint32_t latency : {1u, 2u, 4u, 7u}) {
    ZUnitRtl u(ZRtlEnv{latency, 0, 0, 0, 0, 0, 1});
    EXPECT_EQ(u.run(v.data(), n, mem, pass.data()).cycles, n + 2 + latency) << "L=" << latency;
    EXPECT_EQ(u.run(v.data(), 1, mem, pass.data()).cycles, 3 + latency) << "L=" << latency;
  }
  // Beyond it the queue limits the rate to 8 reads per L + 1 cycles.
  ZUnitRtl slow(ZRtlEnv{15, 0, 0, 0, 0, 0, 1});
  const double slow_cps = static_cast<double>(slow.run(v.data(), n, mem, pass.data()).cycles) / n;
  EXPECT_NEAR(slow_cps, 16.0 / 8.0, 0.01);
}

TEST(Rtl, ZUnitTraceWritesAnFstWithItsSignals) {
  const std::string path = ::testing::TempDir() + "rg1_zunit_trace.fst";
  std::remove(path.c_str());
  uint64_t clocks = 0;
  {
    ZUnitRtl rtl;
    rtl.trace_to(path);
    VideoMemory mem(64);
    std::vector<ZSample> v(16);
    for (uint32_t i = 0; i < 16; ++i) v[i] = {4 * i, plane_of(i), DepthFunc::Less, true, true, true};
    std::vector<uint8_t> pass(v.size());
    rtl.run(v.data(), v.size(), mem, pass.data());
    clocks = rtl.cycles();
  }
  // Always compiled in: every run can record, and the time is the unit's own clock count.
  rg1::rtl::test::expect_fst(path, clocks, {"clk_i", "in_valid_i", "mem_rd_req_valid_o", "mem_wr_data_o", "out_pass_o"});
}

// Printed last so the figure covers every test that ran in this process.
class VectorCount : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("RTL vs core: %llu samples compared\n", static_cast<unsigned long long>(g_vectors));
  }
};
[[maybe_unused]] const auto* const g_env = ::testing::AddGlobalTestEnvironment(new VectorCount);

}  // namespace

TEST(Rtl, TraceToAnUnwritablePathSaysWhich) {
  ZUnitRtl rtl;
  const std::string path = "/nonexistent-rg1-dir/z.fst";
  try {
    rtl.trace_to(path);
    FAIL() << "trace_to an unwritable path did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  // The unit still runs, untraced.
  VideoMemory mem(64);
  const ZSample s{0, plane_of(1), DepthFunc::Always, true, true, true};
  uint8_t pass = 0;
  EXPECT_GT(rtl.run(&s, 1, mem, &pass).cycles, 0u);
}

TEST(Rtl, AMemoryThatIsNeverReadyEndsTheRunWithAnError) {
  // Memory refusing every read request: no handshake after the first sample is taken, and the
  // environment's watchdog ends the run rather than spinning for ever.
  ZRtlEnv stuck;
  stuck.rd_req_stall = 256;
  ZUnitRtl rtl(stuck);
  VideoMemory mem(64);
  const ZSample s[] = {{0, int64_t{100} << 24, DepthFunc::Less, true, true, false},
                       {2, int64_t{200} << 24, DepthFunc::Less, true, true, false}};
  uint8_t pass[2] = {9, 9};
  try {
    rtl.run(s, 2, mem, pass);
    ADD_FAILURE() << "a memory that never takes a request must end the run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no handshake"), std::string::npos) << e.what();
  }
  // Under a memory that answers, the same samples pass, each with one read and one write.
  ZUnitRtl fresh;
  VideoMemory ok(64);
  for (uint32_t i = 0; i < 64; i += 2) *ok.raw(i) = 0xFF, *ok.raw(i + 1) = 0xFF;
  const ZRtlStats st = fresh.run(s, 2, ok, pass);
  EXPECT_EQ(pass[0], 1);
  EXPECT_EQ(pass[1], 1);
  EXPECT_EQ(st.mem_reads, 2u);
  EXPECT_EQ(st.mem_writes, 2u);
}
