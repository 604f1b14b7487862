// Demo: the demo scene through driver and chip against the golden model's spec mode, with the
// bound of docs/arithmetic.md, and the same bound failing when one core is off by 1 LSB.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "sim/render/functional_bus.h"

using namespace rg1;

namespace {

scene::Scene demo() { return scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json"); }

}  // namespace

TEST(Demo, MatchesGolden) {
  const scene::Scene s = demo();
  const render::RenderResult r = render::render_scene(s, {});
  const golden::Result g = golden::render(s, golden::Options{});
  const render::Accuracy a = render::judge(r.frames.back(), g, false);
  EXPECT_TRUE(a.within_bound) << a.verdict;
  EXPECT_LE(a.cmp.max_abs_error, 255);
  EXPECT_GT(g.counts.pixels_drawn, 100000);  // the demo fills a good part of the frame
  // The work counts of both sides agree where they count the same thing.
  EXPECT_EQ(r.counters.at("triangles_in"), static_cast<uint64_t>(g.counts.triangles_in));
  EXPECT_EQ(r.counters.at("tri_culled_back"), static_cast<uint64_t>(g.counts.back));
}

TEST(Demo, DepthWithinOneLsbOfGolden) {
  const scene::Scene s = demo();
  chip::FunctionalChip chip;
  render::FunctionalBus bus(chip);
  driver::Device dev(bus, 4u << 20);
  render::ScenePlayer player(s, dev);
  player.upload();
  player.frame(0);
  const golden::Result g = golden::render(s, golden::Options{});
  ASSERT_EQ(g.depth.size(), static_cast<size_t>(s.viewport.width * s.viewport.height));
  const uint32_t base = chip.processor().reg(regs::DEPTH_BASE);
  int compared = 0, over = 0;
  for (int i = 0; i < s.viewport.width * s.viewport.height; ++i) {
    if (std::isnan(g.depth[i])) continue;
    uint16_t z;
    std::memcpy(&z, chip.processor().memory().raw(base + 2 * static_cast<uint32_t>(i)), 2);
    const double want = g.depth[i] * 65535.0;
    if (z == 0xFFFF && want < 65534) continue;  // coverage differs here (counted by MatchesGolden)
    ++compared;
    if (std::fabs(z - want) > 1.0) ++over;
  }
  EXPECT_GT(compared, 100000);
  EXPECT_LE(over, compared / 1000) << over << " of " << compared << " depths differ by more than 1 LSB";
}

TEST(Demo, PerturbedCoreFails) {
  const scene::Scene s = demo();
  render::RenderOptions o;
  o.fault_color_bias_lsb = 1;  // the colour write core off by one LSB
  const render::RenderResult r = render::render_scene(s, o);
  const golden::Result g = golden::render(s, golden::Options{});
  const render::Accuracy a = render::judge(r.frames.back(), g, false);
  EXPECT_FALSE(a.within_bound) << a.verdict;
}

TEST(Demo, Deterministic) {
  const scene::Scene s = demo();
  const render::RenderResult a = render::render_scene(s, {}), b = render::render_scene(s, {});
  EXPECT_EQ(a.frames.back(), b.frames.back());
  EXPECT_EQ(a.counters, b.counters);
}

TEST(Demo, UnchangedStateIsNotRewritten) {
  scene::Scene s = demo();
  s.frames = 3;
  const render::RenderResult r = render::render_scene(s, {});
  // Frames 2 and 3 repeat frame 1's state: the driver skips those writes.
  EXPECT_GT(r.driver.writes_skipped, 100u);
}
