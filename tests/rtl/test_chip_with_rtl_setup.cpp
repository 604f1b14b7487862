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

using namespace rg1;

namespace {

struct Frame {
  std::vector<uint8_t> image, memory;
  core::Counters counters;
  uint32_t memory_faults = 0;
};

Frame render_frame(const scene::Scene& s, const core::PixelUnits& units) {
  chip::FunctionalChip chip({8u << 20});
  chip.processor().set_units(units);
  render::FunctionalBus bus(chip);
  driver::Device dev(bus, 8u << 20);
  render::ScenePlayer player(s, dev);
  player.upload();
  for (int f = 0; f < s.frames; ++f) player.frame(f);
  Frame out;
  int w = 0, h = 0;
  out.image = chip.capture_front(w, h);
  const auto& mem = chip.processor().memory();
  out.memory.assign(mem.raw(0), mem.raw(0) + mem.size());
  out.counters = chip.processor().counters();
  out.memory_faults = chip.processor().memory_faults();
  return out;
}

}  // namespace

TEST(Rtl, ChipScenesIdenticalWithTheRtlSetup) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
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
    const Frame a = render_frame(s, {});
    const Frame b = render_frame(s, only_setup);
    const uint64_t clocks = setup.cycles();
    const Frame c = render_frame(s, all);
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
