// Timing: the host bus. Every access costs bus time, reads wait for the chip, and a write into
// a full command FIFO stalls the host and is counted.
#include <gtest/gtest.h>

#include "driver/device.h"
#include "rg1/regs.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;
using namespace rg1::regs;

namespace {
constexpr uint32_t kClearAll = cmd_clear::COLOR.mask() | cmd_clear::DEPTH.mask();
uint64_t bus_ps(const sc::BusParams& p, uint32_t clocks) { return test::picoseconds(clocks / p.clock_hz); }
}  // namespace

TEST(Timing, WritesIntoAFullFifoStallTheHostAndAreCounted) {
  test::BareChip b;
  uint32_t stalls = 0, stall_cycles = 0, free_after = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    // Each 640x480 clear keeps memory busy for milliseconds; the host writes one every 60 ns
    // and, without the driver's flow control, runs into the full FIFO.
    for (int i = 0; i < 700; ++i) bus.write32(CMD_CLEAR, kClearAll);
    free_after = status::FIFO_FREE.get(bus.read32(STATUS));
    stalls = bus.read32(FIFO_STALLS);
    stall_cycles = bus.read32(counter(Counter::HOST_STALL_CYCLES));
  });
  EXPECT_GT(stalls, 100u);
  EXPECT_LT(stalls, 700u - 512u);
  EXPECT_GT(stall_cycles, 100000u);
  EXPECT_LT(free_after, 8u);
}

TEST(Timing, TheDriversFlowControlPollsInsteadOfStalling) {
  test::BareChip b;
  uint32_t stalls = 1;
  driver::DriverStats stats;
  uint64_t host_ps = 0, writes = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 700; ++i) dev.clear(true, true, 0xFF000000u, 0xFFFF);
    stalls = bus.read32(FIFO_STALLS);
    stats = dev.stats();
    host_ps = bus.bus_ps();
    writes = bus.writes();
  });
  EXPECT_EQ(stalls, 0u);
  EXPECT_GT(stats.fifo_polls, 100u);
  // The polls are what the host spent its time on: far more than its writes cost.
  const sc::BusParams p;
  EXPECT_GT(host_ps, 10 * writes * bus_ps(p, p.write_clocks));
}

TEST(Timing, StatusReadsCostARoundTripAndWritesArePosted) {
  test::BareChip b;
  uint64_t reads_ps = 0, writes_ps = 0, kernel_ps = 0;
  b.run([&](sc::HostBus& bus) {
    const uint64_t t0 = bus.now_ps();
    for (int i = 0; i < 1000; ++i) bus.read32(STATUS);
    const uint64_t t1 = bus.now_ps();
    for (uint32_t i = 0; i < 1000; ++i) bus.write32(CLEAR_COLOR, i);
    writes_ps = bus.now_ps() - t1;
    reads_ps = t1 - t0;
    kernel_ps = sc_core::sc_time_stamp().value();
  });
  const sc::BusParams p;
  EXPECT_NEAR(static_cast<double>(reads_ps), 1000.0 * static_cast<double>(bus_ps(p, p.read_clocks)), 1000.0);
  EXPECT_NEAR(static_cast<double>(writes_ps), 1000.0 * static_cast<double>(bus_ps(p, p.write_clocks)), 1000.0);
  // Reads synchronise the host with the chip, so kernel time advanced with them; the posted
  // writes ran ahead by at most a quantum.
  EXPECT_GE(kernel_ps, reads_ps);
  EXPECT_LE(reads_ps + writes_ps - kernel_ps, test::picoseconds(p.quantum_ns * 1e-9) + bus_ps(p, p.read_clocks));
}

TEST(Timing, StatusShowsTheRealFifoLevelAndBusyBits) {
  test::BareChip b;
  uint32_t busy_status = 0, idle_status = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 40; ++i) bus.write32(CMD_CLEAR, kClearAll);
    busy_status = bus.read32(STATUS);
    bus.write32(INT_ENABLE, int_status::FENCE.mask());
    bus.write32(CMD_FENCE, 7);
    bus.wait_until(b.chip().irq_event(), [&] { return b.chip().processor().fence_done() == 7; });
    idle_status = bus.read32(STATUS);
  });
  EXPECT_LT(status::FIFO_FREE.get(busy_status), 512u - 20u);
  EXPECT_TRUE(status::BUSY.get(busy_status));
  EXPECT_TRUE(status::RASTER_BUSY.get(busy_status));
  EXPECT_EQ(status::FIFO_FREE.get(idle_status), 512u);
  EXPECT_FALSE(status::BUSY.get(idle_status));
}

TEST(Timing, BadAccessesAreBusErrorsNotCrashes) {
  test::BareChip b;
  uint32_t errors = 0, value = 0;
  b.run([&](sc::HostBus& bus) {
    bus.write32(0x0FF0, 1);            // unmapped
    value = bus.read32(MODELVIEW);     // write-only
    bus.write32(STATUS, 1);            // read-only
    errors = bus.read32(BUS_ERROR_COUNT);
  });
  EXPECT_EQ(errors, 3u);
  EXPECT_EQ(value, 0xFFFFFFFFu);
}

TEST(Timing, CounterResetZeroesTheTimingCounters) {
  test::BareChip b;
  uint32_t before = 0, after = 0, busy_after = 1;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 4; ++i) bus.write32(CMD_CLEAR, kClearAll);
    bus.sync();
    sc_core::wait(sc_core::sc_time(20, sc_core::SC_MS));
    before = bus.read32(counter(Counter::CYCLES));
    dev.reset_counters();
    after = bus.read32(counter(Counter::CYCLES));
    busy_after = bus.read32(counter(Counter::ZUNIT_BUSY_CYCLES));
  });
  EXPECT_GT(before, 2000000u);
  EXPECT_LT(after, 1000u);
  EXPECT_EQ(busy_after, 0u);
}
