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

std::vector<std::string> scene_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

void expect_same(const Frame& a, const Frame& b, const std::string& what) {
  EXPECT_EQ(a.image, b.image) << what;
  EXPECT_TRUE(a.memory == b.memory) << what;  // depth buffers and AA sample planes included
  EXPECT_EQ(a.counters.v, b.counters.v) << what;
  EXPECT_EQ(a.memory_faults, b.memory_faults) << what;
}

}  // namespace

TEST(Rtl, ChipScenesIdenticalWithTheRtlInterpolator) {
  const std::vector<std::string> files = scene_files();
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
    const Frame a = render_frame(s, {});
    const Frame b = render_frame(s, only_raster);
    const uint64_t clocks = raster.cycles();
    const Frame c = render_frame(s, all);
    expect_same(a, b, file + ", RTL interpolator");
    expect_same(a, c, file + ", RTL interpolator, Z unit and colour write");
    const uint64_t samples = a.counters.get(regs::Counter::SAMPLES_RASTERIZED);
    EXPECT_GT(samples, 0u) << file;
    // One sample a clock at best, plus set-up per walk.
    EXPECT_GT(clocks, samples) << file;
    EXPECT_EQ(raster.cycles(), 2 * clocks) << file << ": the same work takes the same clocks";
  }
}
