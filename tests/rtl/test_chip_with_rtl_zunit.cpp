// Rtl.Chip*: whole scenes through the functional chip with the verilated Z unit in place of the
// C++ core give the same image, depth buffer and counters.
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "sim/render/functional_bus.h"
#include "tests/common/chip_frames.h"

using namespace rg1;

namespace {

// The chip with `z` as its Z unit (nullptr: the C++ core).
test::ChipFrame render_frame(const scene::Scene& s, core::ZUnit* z) {
  core::PixelUnits units;
  units.zunit = z;
  return test::render_with_units(s, units);
}

}  // namespace

TEST(Rtl, ChipDemoIdenticalWithTheRtlZUnit) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.viewport = {160, 120};  // a quarter of the pixels keeps the verilated run short
  for (const bool z24 : {false, true}) {
    s.state.depth_format = z24 ? scene::DepthFormat::Z24 : scene::DepthFormat::Z16;
    rtl::ZUnitRtl rtl;
    const test::ChipFrame a = render_frame(s, nullptr), b = render_frame(s, &rtl);
    EXPECT_EQ(a.image, b.image) << "z24 " << z24;
    EXPECT_TRUE(a.memory == b.memory) << "z24 " << z24;  // depth buffers included
    EXPECT_EQ(a.counters.v, b.counters.v) << "z24 " << z24;
    EXPECT_GT(rtl.cycles(), 10000u);
  }
}
