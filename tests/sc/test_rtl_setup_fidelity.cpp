// Rtl.Fidelity*Setup*: the rtl fidelity with the verilated triangle setup (--rtl setup) renders
// what functional does, charges setup the RTL's clocks (plus the clipper's cost model, which
// stays C++) and reports a setup row against the approx cost model.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "rtl_model/sc/timing_config.h"
#include "sim/render/rtl_units.h"
#include "sim/render/timing_report.h"
#include "tests/sc/approx_test_util.h"

namespace rg1::test {

namespace {

render::RenderResult render_rtl_setup(const scene::Scene& s) {
  render::RenderOptions o;
  o.swap_interval = 0;
  o.rtl_units = {"setup"};
  return render_as(s, render::Fidelity::Rtl, o);
}

}  // namespace

TEST(Rtl, FidelityWithTheRtlSetupRendersEverySceneIdentically) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") files.push_back("scenes/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 6u);
  for (const std::string& file : files) {
    scene::Scene s = scene_file(file);
    s.viewport = {std::min(s.viewport.width, 160), std::min(s.viewport.height, 120)};
    render::RenderOptions o;
    o.swap_interval = 0;
    const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
    const render::RenderResult r = render_rtl_setup(s);
    ASSERT_EQ(r.frames.size(), f.frames.size()) << file;
    for (size_t i = 0; i < f.frames.size(); ++i) EXPECT_TRUE(r.frames[i] == f.frames[i]) << file << ": frame " << i;
    for (uint32_t i = 0; i < static_cast<uint32_t>(regs::Counter::CYCLES); ++i) {
      const char* name = regs::counter_name(static_cast<regs::Counter>(i));
      EXPECT_EQ(r.counters.at(name), f.counters.at(name)) << file << ": " << name;
    }
    ASSERT_TRUE(r.timing && r.approx_reference) << file;
    EXPECT_EQ(r.rtl_units, (std::vector<std::string>{"setup"}));
    // Setup's busy cycles are the RTL's (FidelityChargesSetupItsRtlClocks... checks how); the
    // units after it keep their cost models.
    for (int u = sc::kRaster; u < sc::kUnitCount; ++u)
      EXPECT_EQ(r.timing->end.unit[u].busy, r.approx_reference->end.unit[u].busy) << file << " " << sc::unit_name(u);
  }
}

// Setup's busy cycles are the RTL's clock count plus the clipper's cost-model share (2 per
// assembled triangle, 24 more per clipped one), nothing else.
TEST(Rtl, FidelityChargesSetupItsRtlClocksAndTheClipperItsCostModel) {
  // demo: culled and off-screen pieces; spin: clipped triangles; aa_edges: four samples a pixel.
  for (const char* file : {"scenes/demo.json", "scenes/spin.json", "scenes/aa_edges.json"}) {
    scene::Scene s = scene_file(file);
    s.viewport = {160, 120};
    render::RenderOptions o;
    o.swap_interval = 0;
    const render::RtlUnitSet units = render::make_rtl_units({"setup"});
    o.timed_units = units.pointers();
    const render::RenderResult r = render_as(s, render::Fidelity::Approx, o);
    ASSERT_TRUE(r.timing) << file;
    const sc::CostParams cost;
    const uint64_t clip = cost.setup_per_triangle * r.counters.at("triangles_in") +
                          cost.setup_per_clipped * r.counters.at("tri_clipped");
    const uint64_t in = r.counters.at("tri_setup_in"), ok = r.counters.at("tri_rasterized");
    EXPECT_GT(ok, 0u) << file;
    EXPECT_EQ(units.units[0]->clocks(), 24 * ok + 3 * (in - ok)) << file;
    EXPECT_EQ(r.timing->end.unit[sc::kSetup].busy, units.units[0]->clocks() + clip) << file;
  }
}

TEST(Rtl, ReportHasASetupRow) {
  scene::Scene s = scene_file("scenes/demo.json");
  s.viewport = {160, 120};
  const render::RenderResult r = render_rtl_setup(s);
  const render::RtlComparison cmp = render::compare_rtl(r);
  ASSERT_EQ(cmp.units.size(), 1u);
  const render::RtlComparison::Row& row = cmp.units[0];
  EXPECT_EQ(row.unit, "setup");
  EXPECT_EQ(row.rtl, r.timing->end.unit[sc::kSetup].busy);
  EXPECT_EQ(row.approx, r.approx_reference->end.unit[sc::kSetup].busy);
  EXPECT_GT(row.rtl, 0u);
  const double pct = 100.0 * (static_cast<double>(row.approx) - static_cast<double>(row.rtl)) /
                     static_cast<double>(row.rtl);
  EXPECT_NEAR(row.error_pct, pct, 1e-9);
  std::ostringstream text;
  render::print_rtl_comparison(text, cmp);
  EXPECT_NE(text.str().find("setup"), std::string::npos) << text.str();
  const nlohmann::json j = render::to_json(cmp);
  EXPECT_EQ(j.at("units").at("setup").at("rtl_busy_cycles").get<uint64_t>(), row.rtl);
}

}  // namespace rg1::test
