// Rtl.ChipScenesIdenticalWithTheRtlSetup: every scene in scenes/ through the functional chip
// with the verilated setup in place of setup_fixed(), alone and with every other RTL unit too,
// gives the same image, the same video memory (every buffer and sample plane), the same counters
// (culling ones included) and the same memory faults.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/rtl/color_rtl.h"
#include "rtl_model/rtl/raster_rtl.h"
#include "rtl_model/rtl/setup_rtl.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "tests/common/chip_frames.h"

using namespace rg1;

using test::ChipFrame;
using test::render_with_units;

TEST(Rtl, ChipScenesIdenticalWithTheRtlSetup) {
  const std::vector<std::string> files = test::scene_files();
  ASSERT_GE(files.size(), 6u);
  uint64_t pieces = 0;
  for (const std::string& file : files) {
    scene::Scene s = scene::load_scene(file);
    // At most a quarter of the demo's pixels keeps the verilated runs short.
    s.viewport = {std::min(s.viewport.width, 160), std::min(s.viewport.height, 120)};
    rtl::SetupRtl setup;
    rtl::RasterRtl raster;
    rtl::ZUnitRtl z;
    rtl::ColorUnitRtl color;
    core::PixelUnits only_setup, all;
    only_setup.setup = &setup;
    all.setup = &setup;
    all.raster = &raster;
    all.zunit = &z;
    all.color = &color;
    const ChipFrame a = render_with_units(s, {});
    const ChipFrame b = render_with_units(s, only_setup);
    const uint64_t clocks = setup.cycles();
    const ChipFrame c = render_with_units(s, all);
    for (const auto* f : {&b, &c}) {
      const std::string what = file + (f == &b ? ", RTL setup" : ", every RTL unit");
      EXPECT_EQ(a.image, f->image) << what;
      EXPECT_TRUE(a.memory == f->memory) << what;
      EXPECT_EQ(a.counters.v, f->counters.v) << what;
      EXPECT_EQ(a.memory_faults, f->memory_faults) << what;
    }
    // Every piece entering setup went through the RTL: 24 clocks set up, 3 stopped at EDGE.
    const uint64_t in = a.counters.get(regs::Counter::TRI_SETUP_IN);
    const uint64_t ok = a.counters.get(regs::Counter::TRI_RASTERIZED);
    EXPECT_GT(ok, 0u) << file;
    EXPECT_EQ(clocks, ok * (rtl::kSetupLatency + 1) + (in - ok) * (rtl::kSetupCullLatency + 1)) << file;
    EXPECT_EQ(setup.cycles(), 2 * clocks) << file << ": the same work takes the same clocks";
    pieces += in;
  }
  std::printf("[ chip ] %llu triangle pieces through the RTL setup, twice\n", static_cast<unsigned long long>(pieces));
}
