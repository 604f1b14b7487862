// HostIf.RandomRegisterStreams: the chip takes any stream of bus accesses, garbage included
// (random registers and values, draws from random memory, huge and tiny render targets,
// unmapped and unaligned addresses), without crashing or hanging; everything it refuses is
// counted. Run under the sanitizers in CI, this is the "bad register use is a bus error and a
// counter, never undefined behaviour" rule.
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"

using namespace rg1;
using namespace rg1::regs;

namespace {
// NaN, +Inf, -Inf, the smallest denormal, 1, 2^23.
constexpr uint32_t kSpecial[6] = {0x7FC00000u, 0x7F800000u, 0xFF800000u, 0x00000001u, 0x3F800000u, 0x4B000000u};
}  // namespace

TEST(HostIf, RandomRegisterStreams) {
  for (uint32_t seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    chip::FunctionalChip c({1u << 20});
    uint32_t refused = 0, dropped = 0;
    auto pick = [&](uint32_t n) { return static_cast<uint32_t>(rng() % n); };
    for (int i = 0; i < 4000; ++i) {
      uint32_t addr, data = static_cast<uint32_t>(rng());
      switch (pick(10)) {
        case 0: case 1: case 2: case 3:  // any register of the map
          addr = kRegTable[pick(kRegTableSize)].addr;
          break;
        case 4:  // a command, with a small count so the test stays short
          addr = (pick(4) == 0) ? CMD_DRAW : (pick(2) ? CMD_CLEAR : CMD_SWAP);
          if (addr == CMD_DRAW) data = pick(600);
          break;
        case 5:  // render target sizes from 1x1 to beyond memory
          addr = FB_SIZE;
          data = fb_size::WIDTH.put(1 + pick(2048)) | fb_size::HEIGHT.put(1 + pick(2048));
          break;
        case 6:  // video memory through the aperture, in range or not
          addr = MEMORY_BASE + (pick(2) ? pick(1u << 20) & ~3u : pick(MEMORY_SIZE) & ~3u);
          break;
        case 7:  // float registers with special values
          addr = MODELVIEW + 4 * pick(16);
          data = kSpecial[pick(6)];
          break;
        default:  // anywhere at all, aligned or not
          addr = static_cast<uint32_t>(rng());
          break;
      }
      if (pick(5) == 0) {
        uint32_t v = 0;
        if (c.read32(addr, v) == chip::BusStatus::Error) ++refused;
      } else {
        const chip::BusStatus st = c.write32(addr, data);
        refused += st == chip::BusStatus::Error;
        dropped += st == chip::BusStatus::BadValue;
      }
    }
    uint32_t errors = 0, bad = 0;
    ASSERT_EQ(c.read32(BUS_ERROR_COUNT, errors), chip::BusStatus::Ok);
    ASSERT_EQ(c.read32(BAD_VALUE_COUNT, bad), chip::BusStatus::Ok);
    EXPECT_EQ(errors, refused) << "seed " << seed;  // every refused access is counted, once
    EXPECT_GT(errors, 0u);
    EXPECT_GT(bad, 0u);
    EXPECT_EQ(bad, dropped) << "seed " << seed;  // every dropped write was reported as such
    int w = 0, h = 0;
    const auto img = c.capture_front(w, h);  // whatever the registers say, scanout can be read
    EXPECT_EQ(img.size(), static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  }
}
