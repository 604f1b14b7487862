// DriverSync.* on the functional chip: readback after swap, fences, vsync, swap completion,
// finish, the interrupt causes and their acknowledge, and waits that can never end reported
// at once (a chip without time cannot complete them later). tests/sc/test_driver_sync.cpp holds
// the same on approx and rtl.
#include <gtest/gtest.h>

#include "driver/device.h"
#include "platform/functional_board.h"
#include "tests/common/driver_programs.h"

using namespace rg1;
using namespace rg1::regs;

TEST(DriverSync, ReadbackAfterSwapShowsTheFlippedImageFunctional) {
  for (int buffers : {2, 3}) {
    platform::FunctionalBoard board;
    std::vector<std::vector<uint8_t>> frames;
    board.run([&](driver::Mmio& bus) { frames = test::draw_swap_read(bus, board.memory_bytes(), 4, 1, buffers); });
    ASSERT_EQ(frames.size(), 4u);
    for (int k = 0; k < 4; ++k) test::expect_frame(frames[static_cast<size_t>(k)], k);
    int w = 0, h = 0;
    EXPECT_EQ(frames.back(), board.chip().capture_front(w, h));
  }
}

TEST(DriverSync, FencesVsyncAndFinishFunctional) {
  platform::FunctionalBoard board;
  driver::Device dev(board.bus(), board.memory_bytes());
  dev.configure({});
  const uint32_t f1 = dev.fence(), f2 = dev.fence();
  EXPECT_EQ(f2, f1 + 1);
  EXPECT_TRUE(dev.fence_reached(f2));
  EXPECT_TRUE(int_status::FENCE.get(dev.interrupt_status()));
  dev.acknowledge_interrupts(int_status::FENCE.mask());
  EXPECT_FALSE(int_status::FENCE.get(dev.interrupt_status()));
  dev.wait_fence(f2);
  // Never issued: refused, naming the last fence there is.
  try {
    dev.wait_fence(f2 + 5);
    FAIL();
  } catch (const driver::DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("never issued (the last is 2)"), std::string::npos) << e.what();
  }
  const uint32_t v0 = board.bus().read32(VSYNC_COUNT);
  dev.wait_vsync();  // the functional chip's next vblank comes when the host waits for it
  EXPECT_EQ(board.bus().read32(VSYNC_COUNT), v0 + 1);
  dev.swap(2);
  EXPECT_EQ(board.bus().read32(VSYNC_COUNT), v0 + 3);
  EXPECT_TRUE(int_status::FLIP.get(dev.interrupt_status()));
  dev.wait_swap();
  dev.finish();
  EXPECT_EQ(dev.read_status() & (status::BUSY.mask() | status::SWAPS_PENDING.mask()), 0u);
}

TEST(DriverSync, AWaitThatCannotEndIsAnErrorFunctional) {
  platform::FunctionalBoard board;
  driver::Registers regs(board.bus());
  // Nothing the functional chip does unasked can make this true: an error at once, no hang.
  try {
    regs.wait_until(int_status::FENCE.mask(), "waiting for nothing", [] { return false; });
    FAIL();
  } catch (const driver::DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("waiting for nothing: can never complete"), std::string::npos) << e.what();
  }
}

TEST(DriverSync, BusErrorsAndBadValuesReachTheCallerFunctional) {
  platform::FunctionalBoard board;
  driver::Mmio& bus = board.bus();
  try {
    bus.read32(MODELVIEW);
    FAIL();
  } catch (const driver::BusFault& e) {
    EXPECT_EQ(e.result, driver::BusResult::kBusError);
    EXPECT_NE(std::string(e.what()).find("MODELVIEW[0]"), std::string::npos) << e.what();
  }
  try {
    bus.write32(RENDER_CTRL, render_ctrl::CULL.put(3));
    FAIL();
  } catch (const driver::BusFault& e) {
    EXPECT_EQ(e.result, driver::BusResult::kBadValue);
    EXPECT_NE(std::string(e.what()).find("RENDER_CTRL"), std::string::npos) << e.what();
  }
  // Past the board's memory: a bus error, as in approx (tests/sc/test_driver_sync.cpp).
  uint32_t v = 0;
  EXPECT_EQ(bus.read(MEMORY_BASE + board.memory_bytes(), v), driver::BusResult::kBusError);
  EXPECT_EQ(v, 0xFFFFFFFFu);
  EXPECT_THROW(bus.read32(MEMORY_BASE + board.memory_bytes()), driver::BusFault);
}
