// Approx: the timed chip draws exactly what the functional one draws, and its timing is
// reproducible and visible only where time exists.
#include <gtest/gtest.h>

#include "rg1/regs.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;
using render::Fidelity;

namespace {

void expect_same_frames(const scene::Scene& s, render::RenderOptions opt = {}) {
  const render::RenderResult f = test::render_as(s, Fidelity::Functional, opt);
  const render::RenderResult a = test::render_as(s, Fidelity::Approx, opt);
  ASSERT_EQ(f.frames.size(), static_cast<size_t>(s.frames));
  ASSERT_EQ(a.frames.size(), f.frames.size());
  for (size_t i = 0; i < f.frames.size(); ++i) {
    EXPECT_EQ(a.frames[i].width, f.frames[i].width);
    EXPECT_EQ(a.frames[i].height, f.frames[i].height);
    EXPECT_TRUE(a.frames[i].rgba == f.frames[i].rgba) << s.path << " frame " << i << " differs";
  }
  // The work counters of the cores are the same; only approx has time.
  for (uint32_t i = 0; i < static_cast<uint32_t>(regs::Counter::CYCLES); ++i) {
    const char* name = regs::counter_name(static_cast<regs::Counter>(i));
    EXPECT_EQ(a.counters.at(name), f.counters.at(name)) << name;
  }
  ASSERT_TRUE(a.timing.has_value());
  EXPECT_GT(a.timing->total_cycles, 0u);
}

}  // namespace

TEST(Approx, DemoIsBitIdenticalToFunctional) {
  expect_same_frames(test::scene_file("scenes/demo.json"));
}

TEST(Approx, TestScenesAreBitIdenticalToFunctional) {
  // Anti-aliasing with a resolve, RGB565, seven frames, swap interval 2; and NaN/Inf input.
  expect_same_frames(test::scene_file("tests/scenes/good/all_keys.json"));
  expect_same_frames(test::scene_file("tests/scenes/good/nonfinite.json"));
}

TEST(Approx, BuiltInVariantsAreBitIdenticalToFunctional) {
  scene::Scene s = test::scene_file("scenes/demo.json");
  s.path = "demo, 2x2 AA, RGB565, fog, spinning";
  s.state.aa = scene::AAMode::Grid2x2;
  s.state.color_format = scene::ColorFormat::RGB565;
  s.fog.mode = scene::FogMode::Linear;
  s.fog.start = 3;
  s.fog.end = 9;
  s.objects[2].transform.spin_deg_per_frame = {0, 20, 0};
  s.frames = 3;
  s.state.swap_interval = 0;
  render::RenderOptions big;
  big.memory_bytes = 8u << 20;  // four samples of colour and depth
  expect_same_frames(s, big);

  scene::Scene q = test::scene_file("scenes/demo.json");
  q.path = "demo, quincunx, Z24, flat, no culling, per-pixel exp fog, two pipes";
  q.fog.mode = scene::FogMode::Exp;
  q.fog.per_pixel = true;
  q.fog.density = 0.15;
  q.state.aa = scene::AAMode::Quincunx;
  q.state.depth_format = scene::DepthFormat::Z24;
  q.state.shading = scene::Shading::Flat;
  q.state.cull = scene::CullMode::None;
  render::RenderOptions opt;
  opt.memory_bytes = 8u << 20;
  opt.timing.pixel_pipes = 2;
  expect_same_frames(q, opt);
}

TEST(Approx, TimingCountersCountOnlyInApprox) {
  const scene::Scene s = test::scene_file("scenes/demo.json");
  const render::RenderResult f = test::render_as(s, Fidelity::Functional);
  const render::RenderResult a = test::render_as(s, Fidelity::Approx);
  bool timing = false;
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) {
    const auto c = static_cast<regs::Counter>(i);
    timing = timing || c == regs::Counter::CYCLES;
    // SWAPS sits after the timing counters but counts commands, in every fidelity.
    if (timing && c != regs::Counter::SWAPS) {
      EXPECT_EQ(f.counters.at(regs::counter_name(c)), 0u) << regs::counter_name(c);
    }
  }
  EXPECT_FALSE(f.timing.has_value());
  // Read over the bus after the final fence, so at least the run's cycles.
  EXPECT_GE(a.counters.at("cycles"), a.timing->total_cycles);
  for (const char* busy : {"cp_busy_cycles", "tnl_busy_cycles", "setup_busy_cycles", "raster_busy_cycles",
                           "zunit_busy_cycles", "color_busy_cycles", "mem_busy_cycles", "mem_bytes_z_read",
                           "mem_bytes_z_write", "mem_bytes_color_write", "mem_bytes_vertex", "mem_bytes_scanout",
                           "mem_bytes_host", "fifo_cmd_max", "fifo_tnl_max", "mem_row_misses"})
    EXPECT_GT(a.counters.at(busy), 0u) << busy;
  // The demo has no AA: no resolve reads.
  EXPECT_EQ(a.counters.at("mem_bytes_color_read"), 0u);
  EXPECT_EQ(a.counters.at("swaps"), f.counters.at("swaps"));
  // Each unit's time is all accounted for: busy + starved + blocked + memory wait = the run.
  const sc::TimingSnapshot& e = a.timing->end;
  // (Each share is rounded down to whole cycles on its own.)
  for (int u = 0; u < sc::kUnitCount; ++u)
    EXPECT_NEAR(static_cast<double>(e.unit[u].busy + e.unit[u].starved + e.unit[u].blocked + e.unit[u].mem_wait),
                static_cast<double>(e.cycles), 4.0)
        << sc::unit_name(u);
}

TEST(Approx, SameCyclesEveryRun) {
  const scene::Scene s = test::scene_file("tests/scenes/good/all_keys.json");
  const render::RenderResult a = test::render_as(s, Fidelity::Approx);
  const render::RenderResult b = test::render_as(s, Fidelity::Approx);
  ASSERT_TRUE(a.timing && b.timing);
  EXPECT_EQ(a.timing->total_cycles, b.timing->total_cycles);
  EXPECT_EQ(a.counters, b.counters);
  ASSERT_EQ(a.timing->flips.size(), b.timing->flips.size());
  for (size_t i = 0; i < a.timing->flips.size(); ++i) EXPECT_EQ(a.timing->flips[i].flip_ps, b.timing->flips[i].flip_ps);
}
