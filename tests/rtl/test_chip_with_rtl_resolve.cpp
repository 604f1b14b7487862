// Rtl.ChipScenesIdenticalWithTheRtlResolve: scenes through the functional chip with the
// verilated AA resolve in place of ResolveUnitCore, in every AA mode (random with 1, 5 and 16
// samples), RGBA8888 and RGB565 with and without dither, alone and with every other RTL unit:
// the same image, the same video memory (every buffer and sample plane), the same counters and
// memory faults; and the RTL's clocks are those of its reads (Rtl.ResolveThroughput*).
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/rtl/color_rtl.h"
#include "rtl_model/rtl/fog_rtl.h"
#include "rtl_model/rtl/raster_rtl.h"
#include "rtl_model/rtl/resolve_rtl.h"
#include "rtl_model/rtl/setup_rtl.h"
#include "rtl_model/rtl/zunit_rtl.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "tests/common/chip_frames.h"

using namespace rg1;

using test::ChipFrame;
using test::render_with_units;

TEST(Rtl, ChipScenesIdenticalWithTheRtlResolve) {
  struct Case {
    const char* file;
    scene::AAMode aa;
    int jitter;  // random: this many offsets
    scene::ColorFormat format;
    bool dither;
  } const cases[] = {
      {"scenes/aa_edges.json", scene::AAMode::Rotated4, 0, scene::ColorFormat::RGBA8888, false},
      {"scenes/aa_edges.json", scene::AAMode::Grid2x2, 0, scene::ColorFormat::RGB565, true},
      {"scenes/aa_edges.json", scene::AAMode::Grid4x4, 0, scene::ColorFormat::RGB565, false},
      {"scenes/aa_edges.json", scene::AAMode::Quincunx, 0, scene::ColorFormat::RGBA8888, false},
      {"scenes/aa_edges.json", scene::AAMode::Quincunx, 0, scene::ColorFormat::RGB565, true},
      {"scenes/demo.json", scene::AAMode::Random, 5, scene::ColorFormat::RGBA8888, false},
      {"scenes/demo.json", scene::AAMode::Random, 1, scene::ColorFormat::RGB565, true},
      {"scenes/fog.json", scene::AAMode::Random, 16, scene::ColorFormat::RGB565, true},
  };
  uint64_t pixels = 0;
  for (const Case& c : cases) {
    scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/" + c.file);
    s.viewport = {std::min(s.viewport.width, 96), std::min(s.viewport.height, 72)};
    s.state.aa = c.aa;
    s.state.color_format = c.format;
    s.state.dither = c.dither;
    s.state.jitter.clear();
    for (int i = 0; i < c.jitter; ++i) s.state.jitter.push_back({(i * 5 + 3) % 16, (i * 11 + 7) % 16});
    const std::string what = std::string(c.file) + " aa " + std::to_string(static_cast<int>(c.aa)) + " format " +
                             std::to_string(static_cast<int>(c.format)) + " dither " + std::to_string(c.dither);
    rtl::ResolveUnitRtl resolve;
    rtl::SetupRtl setup;
    rtl::RasterRtl raster;
    rtl::ZUnitRtl z;
    rtl::FogUnitRtl fog;
    rtl::ColorUnitRtl color;
    core::PixelUnits only_resolve, all;
    only_resolve.resolve = &resolve;
    all = {&z, &color, &fog, &raster, &setup, &resolve};
    const ChipFrame a = render_with_units(s, {});
    const ChipFrame b = render_with_units(s, only_resolve);
    const uint64_t clocks = resolve.cycles();
    const ChipFrame d = render_with_units(s, all);
    for (const auto* f : {&b, &d}) {
      const std::string wh = what + (f == &b ? ", RTL resolve" : ", every RTL unit");
      EXPECT_EQ(a.image, f->image) << wh;
      EXPECT_TRUE(a.memory == f->memory) << wh;
      EXPECT_EQ(a.counters.v, f->counters.v) << wh;
      EXPECT_EQ(a.memory_faults, f->memory_faults) << wh;
    }
    // Every swap resolved through the RTL at one read a clock: per frame, its reads + 5.
    const uint64_t w = static_cast<uint64_t>(s.viewport.width), h = static_cast<uint64_t>(s.viewport.height);
    const uint64_t resolved = a.counters.get(regs::Counter::RESOLVED_PIXELS);
    const uint64_t frames = resolved / (w * h);
    EXPECT_GT(frames, 0u) << what;
    EXPECT_EQ(resolved, frames * w * h) << what;
    const uint64_t box = c.aa == scene::AAMode::Random ? static_cast<uint64_t>(c.jitter)
                         : c.aa == scene::AAMode::Grid4x4 ? 16 : 4;
    const uint64_t reads_per_frame = c.aa == scene::AAMode::Quincunx ? 3 * w * h + 2 * h : box * w * h;
    EXPECT_EQ(clocks, frames * (reads_per_frame + 5)) << what;
    EXPECT_EQ(resolve.cycles(), 2 * clocks) << what << ": the same work takes the same clocks";
    pixels += resolved;
  }
  std::printf("[ chip ] %llu pixels resolved through the RTL, twice\n", static_cast<unsigned long long>(pixels));
}
