// ZUnit.Clear: CMD_CLEAR writes the clear registers' values to every sample of every plane.
#include <cstring>

#include <gtest/gtest.h>

#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"

using namespace rg1;
using namespace rg1::regs;

TEST(ZUnit, Clear) {
  for (const bool aa : {false, true}) {
    chip::FunctionalChip c({8u << 20});
    const uint32_t w = 40, h = 30, planes = aa ? 4 : 1;
    ASSERT_EQ(c.write32(FB_SIZE, fb_size::WIDTH.put(w) | fb_size::HEIGHT.put(h)), chip::BusStatus::Ok);
    c.write32(FB_FORMAT, fb_format::AA.put(aa ? static_cast<uint32_t>(fb_format::Aa::GRID2X2) : 0));
    c.write32(COLOR_BASE, 0);
    c.write32(COLOR_BASE + 4, 64 * 1024);
    c.write32(COLOR_STRIDE, w * 4);
    c.write32(DEPTH_BASE, 128 * 1024);
    c.write32(SAMPLE_BASE, 256 * 1024);
    c.write32(CLEAR_DEPTH, 0x1234);
    c.write32(CLEAR_COLOR, 0x00102030);
    c.write32(CMD_CLEAR, cmd_clear::COLOR.put(1) | cmd_clear::DEPTH.put(1));
    const auto& mem = c.processor().memory();
    for (uint32_t i = 0; i < w * h * planes; ++i) {
      uint16_t z;
      std::memcpy(&z, mem.raw(128 * 1024 + 2 * i), 2);
      ASSERT_EQ(z, 0x1234) << i;
      uint32_t col;
      std::memcpy(&col, mem.raw((aa ? 256 * 1024 : 64 * 1024) + 4 * i), 4);
      ASSERT_EQ(col, 0xFF102030u) << i;
    }
    uint32_t n = 0;
    c.read32(counter(Counter::Z_CLEARED), n);
    EXPECT_EQ(n, w * h * planes);
  }
}
