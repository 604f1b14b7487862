// Rtl.Chip*Interpolator*: every scene in scenes/ through the functional chip with the verilated
// interpolator in place of SpanWalker, alone and with the Z unit and colour write RTL too, gives
// the same image, the same video memory (every buffer and sample plane) and the same counters.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/rtl/color_rtl.h"
#include "rtl_model/rtl/raster_rtl.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "tests/common/chip_frames.h"

using namespace rg1;

namespace {

void expect_same(const test::ChipFrame& a, const test::ChipFrame& b, const std::string& what) {
  EXPECT_EQ(a.image, b.image) << what;
  EXPECT_TRUE(a.memory == b.memory) << what;  // depth buffers and AA sample planes included
  EXPECT_EQ(a.counters.v, b.counters.v) << what;
  EXPECT_EQ(a.memory_faults, b.memory_faults) << what;
}

}  // namespace

TEST(Rtl, ChipScenesIdenticalWithTheRtlInterpolator) {
  const std::vector<std::string> files = test::scene_files();
  ASSERT_GE(files.size(), 6u);
  for (const std::string& file : files) {
    scene::Scene s = scene::load_scene(file);
    // At most a quarter of the demo's pixels keeps the verilated runs short.
    s.viewport = {std::min(s.viewport.width, 160), std::min(s.viewport.height, 120)};
    rtl::RasterRtl raster;
    rtl::ZUnitRtl z;
    rtl::ColorUnitRtl color;
    core::PixelUnits only_raster, all;
    only_raster.raster = &raster;
    all.raster = &raster;
    all.zunit = &z;
    all.color = &color;
    const test::ChipFrame a = test::render_with_units(s, {});
    const test::ChipFrame b = test::render_with_units(s, only_raster);
    const uint64_t clocks = raster.cycles();
    const test::ChipFrame c = test::render_with_units(s, all);
    expect_same(a, b, file + ", RTL interpolator");
    expect_same(a, c, file + ", RTL interpolator, Z unit and colour write");
    const uint64_t samples = a.counters.get(regs::Counter::SAMPLES_RASTERIZED);
    EXPECT_GT(samples, 0u) << file;
    // One sample a clock at best, plus set-up per walk.
    EXPECT_GT(clocks, samples) << file;
    EXPECT_EQ(raster.cycles(), 2 * clocks) << file << ": the same work takes the same clocks";
  }
}
