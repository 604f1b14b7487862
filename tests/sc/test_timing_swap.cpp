// Timing: scanout and swap. Interval n flips on the n-th vblank after the frame's work, which
// paces frames at 60 Hz; interval 0 flips at once and tears.
#include <gtest/gtest.h>

#include "driver/device.h"
#include "rg1/regs.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;
using namespace rg1::regs;
using render::Fidelity;

namespace {
// 800 x 525 pixels at 25.2 MHz: 1/60 s, in picoseconds.
constexpr double kFramePs = 1e12 * 800.0 * 525.0 / 25.2e6;
constexpr double kFirstVblankPs = kFramePs * 480.0 / 525.0;

std::vector<double> gaps(const render::TimingResult& t) {
  std::vector<double> g;
  for (size_t i = 1; i < t.flips.size(); ++i) g.push_back(static_cast<double>(t.flips[i].flip_ps - t.flips[i - 1].flip_ps));
  return g;
}
}  // namespace

TEST(Timing, SwapInterval1PacesFramesAt60Hz) {
  const render::RenderResult r = test::render_as(test::quad_scene(1, 1, 5, 1), Fidelity::Approx);
  const render::TimingResult& t = r.timing.value();
  ASSERT_EQ(t.flips.size(), 5u);
  EXPECT_NEAR(static_cast<double>(t.flips[0].flip_ps), kFirstVblankPs, 2.0);
  for (double g : gaps(t)) EXPECT_NEAR(g, kFramePs, 2.0);
  for (const sc::FlipRecord& f : t.flips) {
    EXPECT_EQ(f.tear_line, -1);
    EXPECT_LT(f.ready_ps, f.flip_ps);
  }
  EXPECT_EQ(t.end.vsync_waits, 5u);
  EXPECT_GT(t.end.vsync_wait_cycles, 4 * 1000000u);  // mostly waiting: the quad draws in well under 2 ms
  EXPECT_EQ(r.counters.at("vsync_waits"), 5u);
  EXPECT_EQ(r.counters.at("frames"), 5u);
}

TEST(Timing, SwapInterval2FlipsEveryOtherVblank) {
  const render::RenderResult r = test::render_as(test::quad_scene(1, 1, 3, 2), Fidelity::Approx);
  const render::TimingResult& t = r.timing.value();
  ASSERT_EQ(t.flips.size(), 3u);
  EXPECT_NEAR(static_cast<double>(t.flips[0].flip_ps), kFirstVblankPs + kFramePs, 2.0);
  for (double g : gaps(t)) EXPECT_NEAR(g, 2 * kFramePs, 2.0);
}

TEST(Timing, SwapInterval0FlipsAtOnceAndRecordsTheTearLine) {
  const render::RenderResult r = test::render_as(test::quad_scene(1, 1, 5, 0), Fidelity::Approx);
  const render::TimingResult& t = r.timing.value();
  ASSERT_EQ(t.flips.size(), 5u);
  for (double g : gaps(t)) EXPECT_LT(g, kFramePs / 2);
  for (const sc::FlipRecord& f : t.flips) {
    EXPECT_EQ(f.flip_ps, f.ready_ps);
    // All five flip before the first vblank, in the visible lines: each tears at its line.
    ASSERT_LT(static_cast<double>(f.flip_ps), kFirstVblankPs);
    EXPECT_EQ(f.tear_line, static_cast<int>(static_cast<double>(f.flip_ps) / (kFramePs / 525.0)));
  }
  EXPECT_EQ(t.end.vsync_waits, 0u);
  EXPECT_EQ(t.end.tearing_flips, 5u);
}

TEST(Timing, SwapsPendingCountsAtTheHostWriteAndVsyncsAreCounted) {
  test::BareChip b;
  uint32_t pending_at_write = 0, pending_later = 0, vsyncs = 0, int_status_bits = 0, wait_cycles = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 3; ++i) dev.swap(1);
    pending_at_write = status::SWAPS_PENDING.get(bus.read32(STATUS));
    bus.sync();
    sc_core::wait(sc_core::sc_time(20, sc_core::SC_MS));  // past the first vblank only
    pending_later = status::SWAPS_PENDING.get(bus.read32(STATUS));
    vsyncs = bus.read32(VSYNC_COUNT);
    int_status_bits = bus.read32(INT_STATUS);
    wait_cycles = bus.read32(counter(Counter::VSYNC_WAIT_CYCLES));
  });
  EXPECT_EQ(pending_at_write, 3u);
  EXPECT_EQ(pending_later, 2u);
  EXPECT_EQ(vsyncs, 1u);
  EXPECT_TRUE(int_status::VSYNC.get(int_status_bits));
  EXPECT_GT(wait_cycles, 1000000u);  // the first swap waited ~15 ms for its vblank
}
