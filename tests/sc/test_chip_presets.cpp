// ChipPreset.*: presets and tunables change the frame time the way their parameters say,
// compared as ratios against the default board on the same scene.
#include <string>

#include <gtest/gtest.h>

#include "sim/render/chip_file.h"
#include "sim/render/timing_report.h"
#include "sim/render/tunables.h"
#include "tests/sc/approx_test_util.h"

namespace rg1::test {

namespace {

render::RenderOptions preset(const std::string& name, const std::vector<std::string>& sets = {}) {
  render::RenderOptions o;
  render::load_chip(name, o);
  for (const std::string& kv : sets) render::set_tunable(o, kv);
  o.swap_interval = 0;
  return o;
}

render::TimingResult timed(const scene::Scene& s, const render::RenderOptions& o) {
  return *render_as(s, render::Fidelity::Approx, o).timing;
}

// A flat quad over the whole 320x240 screen with 4x4 supersampling: 16 samples of Z and colour
// traffic per pixel, few triangles, so the SDRAM and not a pipeline unit sets the time.
scene::Scene memory_bound_scene() {
  scene::Scene s = quad_scene(6, 5);
  s.viewport.width = 320;
  s.viewport.height = 240;
  s.state.aa = scene::AAMode::Grid4x4;
  return s;
}

}  // namespace

TEST(ChipPreset, WiderMemoryBusSpeedsAMemoryBoundSceneMorePipesDoNot) {
  // The demo keeps the SDRAM over 90 % busy on the default board.
  const scene::Scene s = scene_file("scenes/demo.json");
  const render::TimingResult base = timed(s, preset("rg1-100", {"memory_mib=16"}));
  ASSERT_EQ(render::bottleneck(base), "memory");
  const render::TimingResult wide = timed(s, preset("rg1-100", {"memory_mib=16", "memory_bus_bits=128"}));
  const render::TimingResult pipes = timed(s, preset("rg1-100", {"memory_mib=16", "pipes=4"}));
  const double wide_ratio = wide.chip_seconds / base.chip_seconds, pipes_ratio = pipes.chip_seconds / base.chip_seconds;
  // Twice the bytes per cycle: the transfer part halves; row openings and the units' own time
  // stay (measured 0.756).
  EXPECT_LT(wide_ratio, 0.8) << wide.chip_seconds << " vs " << base.chip_seconds;
  EXPECT_GT(wide_ratio, 0.5) << wide.chip_seconds << " vs " << base.chip_seconds;
  // Four pipes shade four times as fast and wait on the same memory (measured 0.980).
  EXPECT_GT(pipes_ratio, 0.95) << pipes.chip_seconds << " vs " << base.chip_seconds;
  EXPECT_LE(pipes_ratio, 1.0);
}

TEST(ChipPreset, HalfTheClockIsTwiceTheFrameTimeAndTheHighEndIsFaster) {
  const scene::Scene s = quad_scene(2, 2);
  const render::TimingResult fast = timed(s, preset("rg1-100"));
  const render::TimingResult slow = timed(s, preset("rg1-50"));
  // Every unit and the SDRAM run at the core clock, so the work takes twice as long; on top,
  // scanout reads a fixed number of bytes per second (the pixel clock does not change), which
  // is twice the share of a memory half as fast. The host bus (33 MHz) pulls the other way.
  const double ratio = slow.chip_seconds / fast.chip_seconds;
  EXPECT_GT(ratio, 1.95) << slow.chip_seconds << " vs " << fast.chip_seconds;
  EXPECT_LT(ratio, 2.5) << slow.chip_seconds << " vs " << fast.chip_seconds;
  const render::TimingResult high = timed(memory_bound_scene(), preset("rg1-125-4p"));
  const render::TimingResult def = timed(memory_bound_scene(), preset("rg1-100", {"memory_mib=16"}));
  // 1.25x the clock and twice the bus on a memory-bound scene: about 2.5x faster.
  EXPECT_LT(high.chip_seconds / def.chip_seconds, 0.6);
}

TEST(ChipPreset, MemoryClockOfItsOwnSlowsOnlyTheMemory) {
  const scene::Scene s = memory_bound_scene();
  const render::TimingResult same = timed(s, preset("rg1-100", {"memory_mib=16"}));
  const render::TimingResult half = timed(s, preset("rg1-100", {"memory_mib=16", "memory_clock_mhz=50"}));
  EXPECT_GT(half.chip_seconds / same.chip_seconds, 1.5);
  const render::TimingResult explicit_same = timed(s, preset("rg1-100", {"memory_mib=16", "memory_clock_mhz=100"}));
  EXPECT_EQ(explicit_same.total_cycles, same.total_cycles);  // 0 means the core clock
}

TEST(ChipPreset, VertexCacheSizeChangesWorkNotTheImage) {
  const scene::Scene s = scene_file("scenes/lights.json");
  render::RenderOptions small = preset("rg1-100", {"vertex_cache_entries=1"});
  const render::RenderResult a = render_as(s, render::Fidelity::Approx, preset("rg1-100"));
  const render::RenderResult b = render_as(s, render::Fidelity::Approx, small);
  EXPECT_EQ(a.frames.back().rgba, b.frames.back().rgba);
  EXPECT_GT(a.counters.at("vertex_cache_hits"), b.counters.at("vertex_cache_hits"));
  EXPECT_LT(a.counters.at("vertices_shaded"), b.counters.at("vertices_shaded"));
  EXPECT_LT(a.timing->end.unit[sc::kTnl].busy, b.timing->end.unit[sc::kTnl].busy);
}

}  // namespace rg1::test
