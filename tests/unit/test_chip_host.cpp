// HostIf: the register decode of the functional chip: bus errors, rules, counters.
#include <gtest/gtest.h>

#include "rtl_model/chip/functional_chip.h"

using namespace rg1;
using namespace rg1::regs;
using chip::BusStatus;

TEST(HostIf, IdAndResetValues) {
  chip::FunctionalChip c;
  uint32_t v = 0;
  ASSERT_EQ(c.read32(ID, v), BusStatus::Ok);
  EXPECT_EQ(id::MAGIC.get(v), 0x5247u);
  ASSERT_EQ(c.read32(STATUS, v), BusStatus::Ok);
  EXPECT_EQ(status::FIFO_FREE.get(v), 512u);
  EXPECT_EQ(c.processor().reg(RENDER_CTRL), RENDER_CTRL_RESET);
}

TEST(HostIf, UnmappedAndWrongAccessAreCountedBusErrors) {
  chip::FunctionalChip c;
  uint32_t v = 0;
  EXPECT_EQ(c.write32(0x0FF0, 1), BusStatus::Error);      // unmapped
  EXPECT_EQ(c.write32(STATUS, 1), BusStatus::Error);      // read-only
  EXPECT_EQ(c.read32(MODELVIEW, v), BusStatus::Error);    // write-only
  EXPECT_EQ(v, 0xFFFFFFFFu);
  EXPECT_EQ(c.write32(FB_SIZE + 1, 1), BusStatus::Error);  // unaligned
  EXPECT_EQ(c.read32(0x7FFFFFF0, v), BusStatus::Error);   // outside every window
  ASSERT_EQ(c.read32(BUS_ERROR_COUNT, v), BusStatus::Ok);
  EXPECT_EQ(v, 5u);
  ASSERT_EQ(c.read32(BUS_ERROR_ADDR, v), BusStatus::Ok);
  EXPECT_EQ(v, 0x7FFFFFF0u);
  ASSERT_EQ(c.read32(INT_STATUS, v), BusStatus::Ok);
  EXPECT_TRUE(int_status::BUS_ERROR.get(v));
  EXPECT_EQ(c.write32(INT_STATUS, int_status::BUS_ERROR.mask()), BusStatus::Ok);  // write 1 to clear
  ASSERT_EQ(c.read32(INT_STATUS, v), BusStatus::Ok);
  EXPECT_FALSE(int_status::BUS_ERROR.get(v));
}

TEST(HostIf, UndefinedEnumAndBrokenRulesAreDroppedAndCounted) {
  chip::FunctionalChip c;
  uint32_t v = 0;
  EXPECT_EQ(c.write32(RENDER_CTRL, render_ctrl::CULL.put(3)), BusStatus::BadValue);  // CULL has 0..2
  EXPECT_EQ(c.processor().reg(RENDER_CTRL), RENDER_CTRL_RESET);
  EXPECT_EQ(c.write32(COLOR_BASE, 100), BusStatus::BadValue);  // align:64
  EXPECT_EQ(c.processor().reg(COLOR_BASE), 0u);
  EXPECT_EQ(c.write32(FB_SIZE, 0), BusStatus::BadValue);       // nonzero width
  EXPECT_EQ(c.write32(FB_SIZE, fb_size::WIDTH.put(4000) | fb_size::HEIGHT.put(10)), BusStatus::BadValue);  // max 2048
  ASSERT_EQ(c.read32(BAD_VALUE_COUNT, v), BusStatus::Ok);
  EXPECT_EQ(v, 4u);
  EXPECT_EQ(c.write32(FB_SIZE, fb_size::WIDTH.put(320) | fb_size::HEIGHT.put(200)), BusStatus::Ok);
  EXPECT_EQ(fb_size::WIDTH.get(c.processor().reg(FB_SIZE)), 320u);
}

TEST(HostIf, ReservedBitsAreDropped) {
  chip::FunctionalChip c;
  EXPECT_EQ(c.write32(FOG_CTRL, 0xFFFFFFF0u | 1u), BusStatus::Ok);
  EXPECT_EQ(c.processor().reg(FOG_CTRL), 1u);
}

TEST(HostIf, CountersReadAndReset) {
  chip::FunctionalChip c;
  c.processor().counters().add(Counter::SPANS, 7);
  uint32_t v = 0;
  ASSERT_EQ(c.read32(counter(Counter::SPANS), v), BusStatus::Ok);
  EXPECT_EQ(v, 7u);
  ASSERT_EQ(c.write32(COUNTER_RESET, 1), BusStatus::Ok);
  ASSERT_EQ(c.read32(counter(Counter::SPANS), v), BusStatus::Ok);
  EXPECT_EQ(v, 0u);
  EXPECT_EQ(c.write32(counter(Counter::SPANS), 1), BusStatus::Error);
}

TEST(HostIf, MemoryApertureWritesInOrderAndReadsBack) {
  chip::FunctionalChip c({1u << 20});
  ASSERT_EQ(c.write32(MEMORY_BASE + 64, 0xDEADBEEFu), BusStatus::Ok);
  uint32_t v = 0;
  ASSERT_EQ(c.read32(MEMORY_BASE + 64, v), BusStatus::Ok);
  EXPECT_EQ(v, 0xDEADBEEFu);
  EXPECT_EQ(c.read32(MEMORY_BASE + (1u << 20), v), BusStatus::Error);  // past the board's memory
}

TEST(HostIf, EveryTableEntryDecodesToItself) {
  chip::FunctionalChip c;
  for (uint32_t i = 0; i < kRegTableSize; ++i) {
    const RegInfo* r = c.host().decode(kRegTable[i].addr);
    ASSERT_NE(r, nullptr) << kRegTable[i].name;
    EXPECT_EQ(r, &kRegTable[i]);
  }
}
