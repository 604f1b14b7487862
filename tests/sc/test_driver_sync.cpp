// DriverSync.* on the approx chip and the rtl fidelity (approx with the verilated Z unit): the
// readback after a swap returns the flipped image, the waits sleep on the interrupt line, and
// a wait that can never end (a swap with scanout off, a fence behind it, FIFO credit that never
// returns) becomes an error after the watchdog's simulated time. Bus errors and dropped bad
// values reach the caller.
#include <gtest/gtest.h>

#include "driver/device.h"
#include "platform/approx_board.h"
#include "platform/functional_board.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "tests/common/driver_programs.h"

using namespace rg1;
using namespace rg1::regs;

namespace {

std::vector<std::vector<uint8_t>> functional_frames(int frames, int interval, int buffers) {
  platform::FunctionalBoard board;
  std::vector<std::vector<uint8_t>> out;
  board.run([&](driver::Mmio& bus) { out = test::draw_swap_read(bus, board.memory_bytes(), frames, interval, buffers); });
  return out;
}

void expect_readback(platform::ApproxBoard& board, int buffers) {
  std::vector<std::vector<uint8_t>> frames;
  board.run([&](driver::Mmio& bus) { frames = test::draw_swap_read(bus, board.memory_bytes(), 3, 1, buffers); });
  ASSERT_EQ(frames.size(), 3u);
  for (int k = 0; k < 3; ++k) test::expect_frame(frames[static_cast<size_t>(k)], k);
  EXPECT_EQ(frames, functional_frames(3, 1, buffers)) << "the fidelities read back different images";
  EXPECT_EQ(board.chip().flips().size(), 3u);
}

driver::DeviceOptions quick_watchdog() {
  driver::DeviceOptions o;
  o.watchdog_ps = 5'000'000'000ull;  // 5 ms: the chip would have answered long before
  return o;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const driver::DriverError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DriverSync, ReadbackAfterSwapShowsTheFlippedImageApprox) {
  for (int buffers : {2, 3}) {
    platform::ApproxBoard board;
    expect_readback(board, buffers);
  }
}

TEST(DriverSync, ReadbackAfterSwapShowsTheFlippedImageRtl) {
  rtl::ZUnitRtl zunit;
  platform::ApproxBoardConfig cfg;
  cfg.zunit = &zunit;
  cfg.zunit_clocks = [&zunit] { return zunit.cycles(); };
  platform::ApproxBoard board(cfg);
  EXPECT_STREQ(board.fidelity(), "rtl");
  expect_readback(board, 2);
}

TEST(DriverSync, WaitsSleepOnTheInterruptLineApprox) {
  platform::ApproxBoard board;
  uint64_t vsync_ps = 0, t_fence = 0, t_flip = 0;
  uint32_t vsyncs = 0, status_after = 1, int_after_ack = 1;
  driver::RegisterStats st;
  board.run([&](driver::Mmio& bus) {
    driver::Device dev(bus, board.memory_bytes());
    dev.configure({});
    const uint32_t v0 = bus.read32(VSYNC_COUNT);
    const uint64_t t0 = bus.now_ps();
    dev.wait_vsync();
    vsync_ps = bus.now_ps() - t0;
    dev.wait_vsync();
    vsyncs = bus.read32(VSYNC_COUNT) - v0;
    dev.clear(true, true, 0xFF000000u, 0xFFFF);
    dev.wait_fence(dev.fence());
    t_fence = bus.now_ps();
    dev.swap(1);
    dev.finish();
    t_flip = bus.now_ps();
    status_after = dev.read_status() & (status::BUSY.mask() | status::SWAPS_PENDING.mask());
    dev.acknowledge_interrupts(int_status::VSYNC.mask() | int_status::FENCE.mask() | int_status::FLIP.mask() |
                               int_status::BUS_ERROR.mask() | int_status::BAD_VALUE.mask());
    int_after_ack = dev.interrupt_status();
    st = dev.registers().stats();
  });
  EXPECT_EQ(vsyncs, 2u);
  EXPECT_LE(vsync_ps, 16'700'000'000ull);  // at most one 60 Hz frame
  EXPECT_GT(t_flip, t_fence);
  EXPECT_EQ(status_after, 0u);
  EXPECT_EQ(int_after_ack, 0u);
  // Interrupt-driven: a handful of sleeps, not tens of thousands of STATUS polls.
  EXPECT_LT(st.waits, 20u);
  EXPECT_LT(st.reads, 100u);
  ASSERT_EQ(board.chip().flips().size(), 1u);
}

TEST(DriverSync, WatchdogReportsWaitsThatCannotEndApprox) {
  // With scanout off no vblank ever comes, so a SWAP with an interval never flips.
  sc::TimingConfig dark;
  dark.scanout.enabled = false;
  {
    platform::ApproxBoardConfig cfg;
    cfg.timing = dark;
    platform::ApproxBoard board(cfg);
    std::string swap_err, fence_err, vsync_err;
    board.run([&](driver::Mmio& bus) {
      driver::Device dev(bus, board.memory_bytes(), quick_watchdog());
      dev.configure({});
      dev.swap(1);
      swap_err = error_of([&] { dev.wait_swap(); });
      const uint32_t f = dev.fence();  // behind the SWAP that never flips
      fence_err = error_of([&] { dev.wait_fence(f); });
      vsync_err = error_of([&] { dev.wait_vsync(); });
    });
    EXPECT_NE(swap_err.find("wait_swap()"), std::string::npos) << swap_err;
    EXPECT_NE(swap_err.find("watchdog"), std::string::npos) << swap_err;
    EXPECT_NE(fence_err.find("wait_fence(1)"), std::string::npos) << fence_err;
    EXPECT_NE(vsync_err.find("wait_vsync()"), std::string::npos) << vsync_err;
    EXPECT_GE(board.end_ps(), 3 * 5'000'000'000ull);  // three waits of 5 ms each
  }
  {
    platform::ApproxBoardConfig cfg;
    cfg.timing = dark;
    platform::ApproxBoard board(cfg);
    std::string err;
    uint32_t stalls = 1;
    board.run([&](driver::Mmio& bus) {
      driver::DeviceOptions o = quick_watchdog();
      o.watchdog_ps = 1'000'000'000ull;  // 1 ms of STATUS polls
      driver::Device dev(bus, board.memory_bytes(), o);
      dev.configure({});
      dev.swap(1);  // the command processor stops here, so FIFO credit never returns
      err = error_of([&] {
        for (int i = 0; i < 600; ++i) dev.fence();
      });
      stalls = bus.read32(FIFO_STALLS);
    });
    EXPECT_NE(err.find("command FIFO space"), std::string::npos) << err;
    EXPECT_EQ(stalls, 0u);  // the driver never wrote into the full FIFO
  }
}

TEST(DriverSync, BusErrorsAndBadValuesReachTheCallerApprox) {
  platform::ApproxBoard board;
  driver::BusResult unmapped = driver::BusResult::kOk, bad = driver::BusResult::kOk, past = driver::BusResult::kOk;
  uint32_t past_value = 0, bad_count = 0;
  std::string thrown;
  board.run([&](driver::Mmio& bus) {
    uint32_t v = 0;
    unmapped = bus.read(MODELVIEW, v);
    bad = bus.write(RENDER_CTRL, render_ctrl::CULL.put(3));
    past = bus.read(MEMORY_BASE + board.memory_bytes(), past_value);
    bad_count = bus.read32(BAD_VALUE_COUNT);
    thrown = error_of([&] { bus.write32(COLOR_BASE, 100); });
  });
  EXPECT_EQ(unmapped, driver::BusResult::kBusError);
  EXPECT_EQ(bad, driver::BusResult::kBadValue);
  EXPECT_EQ(past, driver::BusResult::kBusError);  // as in functional
  EXPECT_EQ(past_value, 0xFFFFFFFFu);
  EXPECT_EQ(bad_count, 1u);
  EXPECT_NE(thrown.find("bad value"), std::string::npos) << thrown;
  EXPECT_NE(thrown.find("COLOR_BASE[0]"), std::string::npos) << thrown;
}
