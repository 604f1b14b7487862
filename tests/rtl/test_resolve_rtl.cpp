// The AA resolve's RTL against the C++ core: the display buffer (every byte of memory), the
// RESOLVED_PIXELS count and the RTL's read and write counts must agree, for every mode, format
// and filter, under every stall pattern and read latency the environment can produce.
// Reference: core::ResolveUnitCore from the same initial memory; per scene: the functional chip
// (test_chip_with_rtl_resolve.cpp).
//
// The random vector count (resolved pixels) is RG1_RTL_RESOLVE_VECTORS (default 100 000); the
// full run of docs/rtl.md is
//   RG1_RTL_RESOLVE_VECTORS=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.Resolve*'
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "rtl_model/core/color.h"
#include "rtl_model/core/resolve_unit.h"
#include "rtl_model/rtl/resolve_rtl.h"
#include "tests/common/resolve_layout.h"
#include "tests/rtl/fst_check.h"

namespace {

using rg1::core::AaMode;
using rg1::core::ResolveJob;
using rg1::core::ResolveResult;
using rg1::core::ResolveUnitCore;
using rg1::core::VideoMemory;
using rg1::rtl::ResolveRtlEnv;
using rg1::rtl::ResolveRtlStats;
using rg1::rtl::ResolveUnitRtl;
using rg1::test::layout;
using rg1::test::planes_of;

uint64_t g_pixels = 0, g_samples = 0;  // compared over the whole binary

uint64_t random_vector_count() {
  const char* e = std::getenv("RG1_RTL_RESOLVE_VECTORS");
  if (!e || !*e) return 100000;
  const unsigned long long v = std::strtoull(e, nullptr, 10);
  return v ? v : 100000;
}

// Sample reads the unit makes: one per sample of a box; quincunx keeps the corner pair it
// shares with the next pixel, so 3 a pixel and 2 more at each row start.
uint64_t expected_reads(const ResolveJob& j) {
  const uint64_t px = uint64_t{j.width} * j.height;
  return j.mode == AaMode::Quincunx ? 3 * px + 2 * uint64_t{j.height} : px * j.count;
}

uint32_t memory_bytes(const ResolveJob& j) { return j.out_base + j.out_pitch * j.height + 64; }

// The byte address of sample plane s at pixel (x, y).
uint32_t sample_addr(const ResolveJob& j, uint32_t s, uint32_t x, uint32_t y) {
  return j.sample_base + s * j.plane_bytes + y * j.sample_pitch + x * rg1::core::color_bytes(j.rgb565);
}

// Writes a sample as the colour unit would store it: RGBA8888 (R, G, B, and an alpha that must
// not matter) or a raw RGB565 half word.
void put_sample(VideoMemory& mem, const ResolveJob& j, uint32_t s, uint32_t x, uint32_t y, uint32_t value) {
  const uint32_t a = sample_addr(j, s, x, y);
  if (j.rgb565) {
    const uint16_t v = static_cast<uint16_t>(value);
    std::memcpy(mem.raw(a), &v, 2);
  } else {
    std::memcpy(mem.raw(a), &value, 4);
  }
}

// Runs j through RTL and core from the same initial memory and requires identical results.
ResolveRtlStats expect_same(const ResolveJob& j, const VideoMemory& init, const ResolveRtlEnv& env,
                            const std::string& what) {
  VideoMemory mem_ref = init, mem_rtl = init;
  ResolveUnitCore core;
  ResolveResult rc;
  EXPECT_TRUE(core.resolve(j, mem_ref, rc)) << what << ": " << rg1::core::resolve_job_error(j, init);
  ResolveUnitRtl rtl(env);
  const ResolveRtlStats st = rtl.run(j, mem_rtl);
  const uint64_t px = uint64_t{j.width} * j.height;
  g_pixels += px;
  g_samples += st.mem_reads;
  EXPECT_EQ(st.pixels, rc.pixels) << what;
  EXPECT_EQ(st.mem_writes, px) << what;
  EXPECT_EQ(st.mem_reads, expected_reads(j)) << what;
  if (std::memcmp(mem_rtl.raw(0), mem_ref.raw(0), init.size()) != 0) {
    // Name the first differing byte and its pixel.
    for (uint32_t a = 0; a < init.size(); ++a) {
      if (*mem_rtl.raw(a) == *mem_ref.raw(a)) continue;
      const uint32_t cb = rg1::core::color_bytes(j.rgb565);
      const bool in_out = a >= j.out_base && j.out_pitch;
      ADD_FAILURE() << what << ": byte 0x" << std::hex << a << std::dec << " differs (rtl "
                    << int(*mem_rtl.raw(a)) << ", core " << int(*mem_ref.raw(a)) << ")"
                    << (in_out ? ", output pixel (" + std::to_string((a - j.out_base) % j.out_pitch / cb) + ", " +
                                     std::to_string((a - j.out_base) / j.out_pitch) + ")"
                               : std::string(", outside the output"))
                    << "; job " << j.width << "x" << j.height << " mode " << int(j.mode) << " count " << j.count
                    << " rgb565 " << j.rgb565 << " dither " << j.dither;
      break;
    }
  }
  return st;
}

const AaMode kBoxModes[] = {AaMode::None, AaMode::Grid2x2, AaMode::Grid4x4, AaMode::Rotated4, AaMode::Random};

// The pattern's sample count of each mode (samples.cpp); Random takes the count given.
uint32_t mode_count(AaMode m, uint32_t random_count) {
  switch (m) {
    case AaMode::None: return 1;
    case AaMode::Grid2x2: return 4;
    case AaMode::Grid4x4: return 16;
    case AaMode::Rotated4: return 4;
    case AaMode::Random: return random_count;
    case AaMode::Quincunx: return 2;
  }
  return 1;
}

TEST(Rtl, ResolveEveryBoxSumForEveryCount) {
  // For every box size n, one row of 255·n + 1 pixels whose red sums run through every value
  // 0..255·n (green backwards, blue shuffled), each sum spread over the samples as evenly as it
  // goes: every quotient, every remainder, and so every rounding tie (remainder n/2), through
  // the reciprocal divider. RGBA8888, so the samples are the sums' own parts.
  for (uint32_t n = 1; n <= 16; ++n) {
    const uint32_t w = 255 * n + 1;
    const ResolveJob j = layout(w, 1, AaMode::Random, n, false, false);
    VideoMemory mem(memory_bytes(j));
    for (uint32_t x = 0; x < w; ++x) {
      const uint32_t sums[3] = {x, w - 1 - x, (x * 2654435761u) % w};
      for (uint32_t s = 0; s < n; ++s) {
        uint32_t v = 0xA5000000u;  // alpha, ignored
        for (int k = 0; k < 3; ++k) v |= (sums[k] / n + (s < sums[k] % n ? 1u : 0u)) << (8 * k);
        put_sample(mem, j, s, x, 0, v);
      }
    }
    expect_same(j, mem, {}, "box of " + std::to_string(n));
  }
}

TEST(Rtl, ResolveEveryRgb565ValueExpandsAndPacks) {
  // One sample a pixel (a box of 1, what mode None would resolve): every RGB565 word, at every
  // dither position (a 256x256 frame puts each word at one (x & 3, y & 3), and the word order
  // is rotated per pass so each sees all 16), with and without dither; then every RGBA8888
  // channel value, through the expansion, the 565 quantiser and the 8888 packer.
  for (const bool dither : {false, true}) {
    for (uint32_t pass = 0; pass < (dither ? 16u : 1u); ++pass) {
      const ResolveJob j = layout(256, 256, AaMode::None, 1, true, dither);
      VideoMemory mem(memory_bytes(j));
      for (uint32_t y = 0; y < 256; ++y)
        for (uint32_t x = 0; x < 256; ++x) put_sample(mem, j, 0, x, y, (y * 256 + x + pass * 257) & 0xFFFFu);
      expect_same(j, mem, {}, "rgb565 every word, dither " + std::to_string(dither) + " pass " + std::to_string(pass));
    }
  }
  const ResolveJob j = layout(256, 4, AaMode::None, 1, false, false);
  VideoMemory mem(memory_bytes(j));
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 256; ++x) put_sample(mem, j, 0, x, y, x | (255 - x) << 8 | ((x + 64 * y) & 255) << 16 | y << 24);
  expect_same(j, mem, {}, "rgba8888 every channel value");
}

TEST(Rtl, ResolveQuincunxWeightsTiesAndEdges) {
  // Quincunx on frames from 1x1 up, odd and even sizes (the corner clamp at the right column
  // and bottom row, the shared corner pair along a row, the left pair again at each row start),
  // with all-zero, all-max, ties and random contents, both formats.
  std::mt19937_64 rng(77);
  const uint32_t sizes[][2] = {{1, 1}, {1, 7}, {7, 1}, {2, 2}, {3, 3}, {17, 5}, {64, 3}, {5, 40}};
  for (const auto& sz : sizes) {
    for (int f = 0; f < 3; ++f) {
      const bool rgb565 = f != 0, dither = f == 2;
      const ResolveJob j = layout(sz[0], sz[1], AaMode::Quincunx, 2, rgb565, dither);
      for (int content = 0; content < 4; ++content) {
        VideoMemory mem(memory_bytes(j));
        for (uint32_t s = 0; s < 2; ++s)
          for (uint32_t y = 0; y < j.height; ++y)
            for (uint32_t x = 0; x < j.width; ++x) {
              uint32_t v = 0;
              switch (content) {
                case 0: v = 0; break;
                case 1: v = 0xFFFFFFFFu; break;
                // Centre 1, corners 0 or 1: sums 4 + k with k corners set, ties at k = 0 and 4...
                case 2: v = rgb565 ? (s == 0 ? 0x0841u : ((x + y) & 1 ? 0x0841u : 0)) : (s == 0 ? 0x010101u : ((x + y) & 1) * 0x010101u); break;
                default: v = static_cast<uint32_t>(rng()); break;
              }
              put_sample(mem, j, s, x, y, v);
            }
        expect_same(j, mem, ResolveRtlEnv{1 + static_cast<uint32_t>(content), 0, 0, 0, 1},
                     "quincunx " + std::to_string(sz[0]) + "x" + std::to_string(sz[1]) + " format " + std::to_string(f) +
                         " content " + std::to_string(content));
      }
    }
  }
}

TEST(Rtl, ResolveEveryModeAndFormatAtTheCorners) {
  // Every mode (mode None resolves as a box of 1; Random with 1, 3, 7 and 16 samples) in every
  // format, with all-zero, all-max, a checker and random samples, a padded output pitch, under
  // no stalls and heavy ones.
  std::mt19937_64 rng(11);
  std::vector<std::pair<AaMode, uint32_t>> modes;
  for (const AaMode m : kBoxModes) {
    if (m == AaMode::Random) {
      for (const uint32_t c : {1u, 3u, 7u, 16u}) modes.push_back({m, c});
    } else {
      modes.push_back({m, mode_count(m, 1)});
    }
  }
  modes.push_back({AaMode::Quincunx, 2});
  for (const auto& [mode, count] : modes) {
    for (int f = 0; f < 3; ++f) {
      const bool rgb565 = f != 0, dither = f == 2;
      const ResolveJob j = layout(23, 9, mode, count, rgb565, dither, 5);
      for (int content = 0; content < 4; ++content) {
        VideoMemory mem(memory_bytes(j));
        for (uint32_t a = 0; a < mem.size(); ++a) *mem.raw(a) = static_cast<uint8_t>(rng());  // output: old frame
        for (uint32_t s = 0; s < planes_of(j); ++s)
          for (uint32_t y = 0; y < j.height; ++y)
            for (uint32_t x = 0; x < j.width; ++x) {
              const uint32_t v = content == 0 ? 0 : content == 1 ? 0xFFFFFFFFu
                                 : content == 2 ? (((x + y + s) & 1) ? 0xFFFFFFFFu : 0u)
                                                : static_cast<uint32_t>(rng());
              put_sample(mem, j, s, x, y, v);
            }
        for (const ResolveRtlEnv env : {ResolveRtlEnv{1, 0, 0, 0, 1}, ResolveRtlEnv{5, 128, 128, 128, rng()}})
          expect_same(j, mem, env,
                      "mode " + std::to_string(int(mode)) + " count " + std::to_string(count) + " format " +
                          std::to_string(f) + " content " + std::to_string(content) + " stalls " +
                          std::to_string(env.wr_stall));
      }
    }
  }
}

TEST(Rtl, ResolveStallsChangeTimeOnly) {
  std::mt19937_64 rng(19);
  for (const AaMode mode : {AaMode::Grid2x2, AaMode::Quincunx}) {
    const ResolveJob j = layout(40, 12, mode, 4, true, true);
    VideoMemory init(memory_bytes(j));
    for (uint32_t a = 0; a < init.size(); ++a) *init.raw(a) = static_cast<uint8_t>(rng());
    const ResolveRtlStats base = expect_same(j, init, {}, "no stalls");
    const struct {
      const char* name;
      ResolveRtlEnv env;
    } cases[] = {
        {"read requests refused", {1, 160, 0, 0, 3}},
        {"responses held back", {1, 0, 160, 0, 4}},
        {"writes refused", {1, 0, 0, 160, 5}},
        {"all three", {1, 96, 96, 96, 6}},
        {"latency 12, more than the reads in flight", {12, 0, 0, 0, 7}},
        {"memory almost never ready", {3, 250, 0, 250, 8}},
    };
    for (const auto& c : cases) {
      const ResolveRtlStats st = expect_same(j, init, c.env, c.name);
      EXPECT_GT(st.cycles, base.cycles) << c.name;
    }
  }
}

TEST(Rtl, ResolveRandomFramesAgreeWithTheCore) {
  // Random frame sizes (slivers 1xN and Nx1 among them), modes and counts, formats, dither,
  // padded output rows, random sample and old-frame bytes (ends favoured), random read latency
  // and stalls, until RG1_RTL_RESOLVE_VECTORS pixels have been compared.
  std::mt19937_64 rng(2026);
  const uint64_t want = random_vector_count();
  uint64_t pixels = 0;
  int run = 0;
  while (pixels < want) {
    uint32_t w = 1 + static_cast<uint32_t>(rng() % 96), h = 1 + static_cast<uint32_t>(rng() % 48);
    if (rng() % 8 == 0) w = 1;
    if (rng() % 8 == 0) h = 1;
    if (rng() % 16 == 0) {  // up to the widest frame, a row or two
      w = 1 + static_cast<uint32_t>(rng() % 4095);
      h = 1 + static_cast<uint32_t>(rng() % 2);
    }
    const AaMode mode = static_cast<AaMode>(rng() % 6);
    const uint32_t count = mode_count(mode, 1 + static_cast<uint32_t>(rng() % 16));
    const bool rgb565 = (rng() & 1) != 0, dither = (rng() % 3) != 0;
    const ResolveJob j = layout(w, h, mode, count, rgb565, dither, static_cast<uint32_t>(rng() % 3) * 7);
    VideoMemory init(memory_bytes(j));
    const int content = static_cast<int>(rng() % 4);  // random, mostly extreme, mostly mid, flat
    const uint8_t flat = static_cast<uint8_t>(rng());
    for (uint32_t a = 0; a < init.size(); ++a) {
      const uint64_t r = rng();
      uint8_t b = static_cast<uint8_t>(r);
      if (content == 1) b = (r >> 8) % 4 ? ((r >> 16) & 1 ? 0xFF : 0x00) : b;
      if (content == 2) b = static_cast<uint8_t>(0x78 + (r >> 8) % 16);
      if (content == 3) b = flat;
      *init.raw(a) = b;
    }
    ResolveRtlEnv env;
    const uint32_t stall_levels[] = {0, 0, 16, 64, 128, 200};
    env.read_latency = 1 + static_cast<uint32_t>(rng() % 12);
    env.rd_req_stall = stall_levels[rng() % 6];
    env.rd_rsp_stall = stall_levels[rng() % 6];
    env.wr_stall = stall_levels[rng() % 6];
    env.seed = rng();
    expect_same(j, init, env, "random frame " + std::to_string(run++));
    if (HasFailure()) break;
    pixels += uint64_t{w} * h;
  }
  RecordProperty("random_pixels", static_cast<int>(pixels));
  std::printf("random resolve pixels: %llu in %d frames\n", static_cast<unsigned long long>(pixels), run);
}

TEST(Rtl, ResolveThroughputIsOneReadPerClock) {
  // With a 1-cycle memory and no stalls: one read per clock, and the last pixel's write 4
  // clocks after its last read (response, D1, D2, W), then its handshake: reads + 5.
  for (const AaMode mode : {AaMode::None, AaMode::Grid2x2, AaMode::Grid4x4, AaMode::Quincunx}) {
    for (const bool rgb565 : {false, true}) {
      const ResolveJob j = layout(64, 16, mode, mode_count(mode, 1), rgb565, false);
      VideoMemory mem(memory_bytes(j));
      ResolveUnitRtl rtl;
      const ResolveRtlStats st = rtl.run(j, mem);
      EXPECT_EQ(st.cycles, expected_reads(j) + 5) << "mode " << int(mode) << " rgb565 " << rgb565;
    }
  }
  // Latency L < MaxOutstanding (8) keeps the rate: reads + 4 + L.
  for (const uint32_t l : {2u, 4u, 7u}) {
    const ResolveJob j = layout(32, 8, AaMode::Grid2x2, 4, false, false);
    VideoMemory mem(memory_bytes(j));
    ResolveUnitRtl rtl(ResolveRtlEnv{l, 0, 0, 0, 1});
    EXPECT_EQ(rtl.run(j, mem).cycles, expected_reads(j) + 4 + l) << "latency " << l;
  }
  // One pixel alone, and an empty frame (accepted, nothing read or written).
  {
    const ResolveJob j = layout(1, 1, AaMode::Grid2x2, 4, false, false);
    VideoMemory mem(memory_bytes(j));
    ResolveUnitRtl rtl;
    EXPECT_EQ(rtl.run(j, mem).cycles, 4u + 5u);
    ResolveJob empty = j;
    empty.width = 0;
    const ResolveRtlStats st = rtl.run(empty, mem);
    EXPECT_EQ(st.mem_reads + st.mem_writes + st.pixels, 0u);
    EXPECT_LE(st.cycles, 2u);
  }
}

TEST(Rtl, ResolveRefusesWhatTheCoreRefuses) {
  const ResolveJob good = layout(8, 4, AaMode::Grid2x2, 4, false, false);
  struct Bad {
    const char* what;
    ResolveJob j;
  };
  std::vector<Bad> bad;
  auto add = [&](const char* what, auto change) {
    ResolveJob j = good;
    change(j);
    bad.push_back({what, j});
  };
  add("samples past the end", [](ResolveJob& j) { j.sample_base += 1 << 20; });
  add("output past the end", [](ResolveJob& j) { j.out_pitch = 1 << 20; });
  add("output over the sample planes", [](ResolveJob& j) { j.out_base = j.sample_base + j.plane_bytes; });
  add("samples over the output", [](ResolveJob& j) { j.sample_base = j.out_base - 4; });
  add("misaligned sample base", [](ResolveJob& j) { j.sample_base += 2; });
  add("misaligned output pitch", [](ResolveJob& j) { j.out_pitch += 1; });
  add("box of 0", [](ResolveJob& j) { j.count = 0; });
  add("box of 17", [](ResolveJob& j) { j.count = 17; });
  for (const Bad& b : bad) {
    VideoMemory m1(memory_bytes(good)), m2(memory_bytes(good));
    for (uint32_t a = 0; a < m1.size(); ++a) *m1.raw(a) = *m2.raw(a) = static_cast<uint8_t>(a * 7);
    const VideoMemory before = m1;
    ResolveUnitCore core;
    ResolveUnitRtl rtl;
    ResolveResult r1, r2;
    EXPECT_NE(rg1::core::resolve_job_error(b.j, m1), nullptr) << b.what;
    EXPECT_FALSE(core.resolve(b.j, m1, r1)) << b.what;
    EXPECT_FALSE(rtl.resolve(b.j, m2, r2)) << b.what;
    EXPECT_EQ(rtl.cycles(), 0u) << b.what;
    EXPECT_EQ(std::memcmp(m1.raw(0), before.raw(0), m1.size()), 0) << b.what;
    EXPECT_EQ(std::memcmp(m2.raw(0), before.raw(0), m2.size()), 0) << b.what;
  }
  // The good job itself runs on both.
  VideoMemory m(memory_bytes(good));
  ResolveUnitRtl rtl;
  ResolveResult r;
  EXPECT_TRUE(rtl.resolve(good, m, r));
  EXPECT_EQ(r.pixels, 32u);
  EXPECT_EQ(r.mem_reads, 128u);
}

TEST(Rtl, ResolveTraceWritesAnFstWithItsSignals) {
  const std::string path = ::testing::TempDir() + "rg1_resolve_trace.fst";
  std::remove(path.c_str());
  uint64_t clocks = 0;
  {
    ResolveUnitRtl rtl;
    rtl.trace_to(path);
    const ResolveJob j = layout(4, 2, AaMode::Quincunx, 2, true, true);
    VideoMemory mem(memory_bytes(j));
    rtl.run(j, mem);
    clocks = rtl.cycles();
  }
  rg1::rtl::test::expect_fst(path, clocks, {"clk_i", "job_valid_i", "mem_rd_req_addr_o", "mem_wr_valid_o", "mem_wr_data_o"});
}

// Printed last so the figure covers every test that ran in this process.
class VectorCount : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("resolve RTL vs core: %llu pixels (%llu sample reads) compared\n",
                static_cast<unsigned long long>(g_pixels), static_cast<unsigned long long>(g_samples));
  }
};
[[maybe_unused]] const auto* const g_env = ::testing::AddGlobalTestEnvironment(new VectorCount);

}  // namespace
