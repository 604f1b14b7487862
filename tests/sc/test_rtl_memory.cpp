// Rtl.Memory*: the rtl fidelity with the SDRAM controller timing memory (--rtl memory, the
// verilated rg1_memctl, or memory-model, its C++ reference): images and work counters are
// functional's, every request's bursts go through the controller, and its busy cycles and row
// misses are the controller's, reported beside the cost model's charge for the same requests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "rg1/regs.h"
#include "rtl_model/mem/sdram_controller.h"
#include "rtl_model/sc/memory_controller.h"
#include "rtl_model/sc/timing_counters.h"
#include "sim/render/rtl_units.h"
#include "sim/render/timing_report.h"
#include "tests/sc/approx_test_util.h"

namespace rg1::test {

namespace {

render::RenderResult render_rtl(const scene::Scene& s, const std::vector<std::string>& units) {
  render::RenderOptions o;
  o.swap_interval = 0;
  o.rtl_units = units;
  return render_as(s, render::Fidelity::Rtl, o);
}

// The counters of the work done (not the timing ones the approx chip adds).
std::map<std::string, uint64_t> work_counters(const render::RenderResult& r) {
  std::map<std::string, uint64_t> w;
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) {
    uint32_t v = 0;
    if (sc::timing_counter(sc::TimingSnapshot{}, i, v)) continue;
    const std::string name = regs::counter_name(static_cast<regs::Counter>(i));
    w[name] = r.counters.at(name);
  }
  return w;
}

// RG1_RTL_MEMORY_FULL=1 renders every scene at its own size (the CI default is a quarter of
// the pixels, to keep the verilated run short).
bool full_size() {
  const char* e = std::getenv("RG1_RTL_MEMORY_FULL");
  return e && std::string(e) == "1";
}

}  // namespace

TEST(Rtl, MemoryTimesEverySceneAndRendersIdentically) {
  size_t scenes = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes")) {
    if (f.path().extension() != ".json") continue;
    scene::Scene s = scene::load_scene(f.path().string());
    if (!full_size()) s.viewport = {s.viewport.width / 2, s.viewport.height / 2};
    const std::string name = f.path().filename().string();
    render::RenderOptions o;
    o.swap_interval = 0;
    const render::RenderResult fn = render_as(s, render::Fidelity::Functional, o);
    const render::RenderResult r = render_rtl(s, {"memory"});
    ASSERT_EQ(fn.frames.size(), r.frames.size()) << name;
    for (size_t i = 0; i < fn.frames.size(); ++i) EXPECT_EQ(fn.frames[i], r.frames[i]) << name << " frame " << i;
    EXPECT_EQ(work_counters(fn), work_counters(r)) << name;
    ASSERT_TRUE(r.timing && r.approx_reference) << name;
    const sc::TimingSnapshot& e = r.timing->end;
    // Every rendering client's bytes are the approx run's: the same traffic, timed otherwise
    // (scanout's depends on how long the run is).
    for (int c = 0; c < sc::kClientCount; ++c) {
      if (c != sc::kScanout) {
        EXPECT_EQ(e.mem_bytes[c], r.approx_reference->end.mem_bytes[c]) << name << " " << c;
      }
    }
    EXPECT_GT(e.mem_busy_cycles, 0u) << name;
    EXPECT_GT(e.row_misses, 0u) << name;
    EXPECT_GT(e.mem_busy_estimate_cycles, 0u) << name;
    // The counters the host reads are the controller's: read after the run's end, so later
    // scanout lines and the reads themselves have added a little.
    EXPECT_GE(r.counters.at("mem_busy_cycles"), e.mem_busy_cycles) << name;
    EXPECT_LE(r.counters.at("mem_busy_cycles"), e.mem_busy_cycles + 1000) << name;
    EXPECT_GE(r.counters.at("mem_row_misses"), e.row_misses) << name;
    EXPECT_LE(r.counters.at("mem_row_misses"), e.row_misses + 10) << name;
    // The controller serves one request at a time, so its busy time is words plus 6 per miss:
    // the default memory model (words per burst, rows in request order) charges exactly that.
    EXPECT_EQ(e.mem_busy_cycles, e.mem_busy_estimate_cycles) << name;
    EXPECT_EQ(e.row_misses, e.row_misses_estimate) << name;
    ++scenes;
  }
  EXPECT_GE(scenes, 6u);
}

// The memory model's two structural switches make its charge the controller's, request for
// request: with every access costed in the bus words it covers (span_words) and the rows opened
// in the order requests reach the controller (request_order), the estimate on the same requests
// in the same run equals the controller's busy cycles and row misses exactly. Without them it is
// off by the word rounding and by the functional order of the page model.
TEST(Rtl, MemoryModelInRequestOrderChargesTheControllersCycles) {
  size_t scenes = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes")) {
    if (f.path().extension() != ".json") continue;
    scene::Scene s = scene::load_scene(f.path().string());
    if (!full_size()) s.viewport = {s.viewport.width / 2, s.viewport.height / 2};
    const std::string name = f.path().filename().string();
    for (const uint32_t on : {0u, 1u}) {
      render::RenderOptions o;
      o.swap_interval = 0;
      o.rtl_units = {"memory-model"};
      o.timing.memory.span_words = on;
      o.timing.memory.request_order = on;
      const render::RenderResult r = render_as(s, render::Fidelity::Rtl, o);
      ASSERT_TRUE(r.timing) << name;
      const sc::TimingSnapshot& e = r.timing->end;
      if (on) {
        EXPECT_EQ(e.mem_busy_estimate_cycles, e.mem_busy_cycles) << name;
        EXPECT_EQ(e.row_misses_estimate, e.row_misses) << name;
      } else {
        EXPECT_NE(e.mem_busy_estimate_cycles, e.mem_busy_cycles) << name;
      }
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 6u);
}

TEST(Rtl, MemoryRtlAndItsReferenceGiveTheSameCycles) {
  scene::Scene s = scene_file("scenes/demo.json");
  s.viewport = {320, 240};
  const render::RenderResult v = render_rtl(s, {"memory"});
  const render::RenderResult c = render_rtl(s, {"memory-model"});
  ASSERT_TRUE(v.timing && c.timing);
  EXPECT_EQ(v.frames.back(), c.frames.back());
  // The verilated controller and the C++ reference agree cycle for cycle on the same bursts.
  EXPECT_EQ(v.timing->end.mem_busy_cycles, c.timing->end.mem_busy_cycles);
  EXPECT_EQ(v.timing->end.row_misses, c.timing->end.row_misses);
  EXPECT_EQ(v.timing->total_cycles, c.timing->total_cycles);
  for (int u = 0; u < sc::kUnitCount; ++u) EXPECT_EQ(v.timing->end.unit[u].busy, c.timing->end.unit[u].busy) << u;
  // The cost model's charge for those requests is the approx run's model, beside them: equal
  // under the default memory model (Rtl.MemoryModelInRequestOrderChargesTheControllersCycles).
  EXPECT_EQ(v.timing->end.mem_busy_cycles, v.timing->end.mem_busy_estimate_cycles);

  // The report's table has the memory row: controller busy cycles against the estimate.
  const render::RtlComparison cmp = render::compare_rtl(v);
  ASSERT_EQ(cmp.units.size(), 1u);
  EXPECT_EQ(cmp.units[0].unit, "memory");
  EXPECT_EQ(cmp.units[0].rtl, v.timing->end.mem_busy_cycles);
  EXPECT_EQ(cmp.units[0].approx, v.timing->end.mem_busy_estimate_cycles);
  const double err = 100.0 * (static_cast<double>(cmp.units[0].approx) - static_cast<double>(cmp.units[0].rtl)) /
                     static_cast<double>(cmp.units[0].rtl);
  EXPECT_DOUBLE_EQ(cmp.units[0].error_pct, err);
  std::ostringstream text;
  render::print_rtl_comparison(text, cmp);
  EXPECT_NE(text.str().find("memory"), std::string::npos);
  EXPECT_EQ(render::to_json(render::compare_rtl(c)).at("units").at("memory-model").at("rtl_busy_cycles").get<uint64_t>(),
            cmp.units[0].rtl);

  // Deterministic: the same cycles again.
  EXPECT_EQ(render_rtl(s, {"memory"}).timing->total_cycles, v.timing->total_cycles);
}

TEST(Rtl, MemoryRowsAreParsedBesideTheUnits) {
  const std::vector<std::string> all = render::parse_rtl_units("all");
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.back(), "memory");  // "all" means the verilated controller, after the units
  EXPECT_EQ(render::parse_rtl_units("memory-model, zunit"), (std::vector<std::string>{"zunit", "memory-model"}));
  EXPECT_THROW(render::parse_rtl_units("memory,memory-model"), std::invalid_argument);
  EXPECT_THROW(render::make_rtl_units({"memory", "memory-model"}), std::invalid_argument);
  const render::RtlUnitSet set = render::make_rtl_units({"memory"});
  ASSERT_TRUE(set.memory);
  EXPECT_TRUE(set.units.empty());
  EXPECT_EQ(set.memory->cycles(), 0u);
  EXPECT_EQ(set.memory->config(), sc::MemoryController::controller_config(sc::MemoryParams{}));
  EXPECT_NE(render::rtl_unit_names().find("memory-model"), std::string::npos);
}

TEST(Rtl, MemoryModelForOtherParametersIsRefused) {
  sc::MemoryParams m;
  m.row_bytes = 1024;
  sc::MemoryController mc(m, 10000);
  mem::SdramController ref;  // built for the default 2048-byte rows
  EXPECT_THROW(mc.use_model(&ref), std::invalid_argument);
  EXPECT_FALSE(mc.timed_by_model());
}

}  // namespace rg1::test
