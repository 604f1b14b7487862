// Rtl.Fidelity*: the rtl fidelity (approx with any set of verilated units) renders what
// functional does, and reports each RTL unit's cycles beside the approx cost model's.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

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

// The units that ran as RTL differ from the cost model by their fill and drain per span, so
// the busy cycles are close and not equal; every other unit is the cost model in both runs.
void expect_rtl_timed(const render::RenderResult& r, const std::vector<sc::Unit>& rtl) {
  ASSERT_TRUE(r.timing);
  ASSERT_TRUE(r.approx_reference);
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const uint64_t got = r.timing->end.unit[u].busy, model = r.approx_reference->end.unit[u].busy;
    if (std::find(rtl.begin(), rtl.end(), u) != rtl.end()) {
      EXPECT_GT(got, 0u) << sc::unit_name(u);
      EXPECT_NE(got, model) << sc::unit_name(u);
      EXPECT_NEAR(static_cast<double>(got), static_cast<double>(model), 0.3 * static_cast<double>(model))
          << sc::unit_name(u);
    } else if (u >= sc::kRaster) {
      // The span units' busy cycles are the cost model's in both runs (their timing around the
      // RTL units may shift, their work does not).
      EXPECT_EQ(got, model) << sc::unit_name(u);
    }
  }
}

}  // namespace

TEST(Rtl, FidelityRendersTheDemoIdentically) {
  scene::Scene s = scene_file("scenes/demo.json");
  s.viewport = {320, 240};
  render::RenderOptions o;
  o.swap_interval = 0;
  const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
  const render::RenderResult r = render_as(s, render::Fidelity::Rtl, o);  // every RTL unit
  EXPECT_EQ(f.frames.back(), r.frames.back());
  EXPECT_EQ(r.rtl_units, (std::vector<std::string>{"zunit", "color", "memory"}));
  expect_rtl_timed(r, {sc::kZunit, sc::kColor});
  // Deterministic: the same cycles again.
  const render::RenderResult again = render_as(s, render::Fidelity::Rtl, o);
  EXPECT_EQ(again.timing->total_cycles, r.timing->total_cycles);
}

TEST(Rtl, FidelityWithEachUnitAloneRendersIdentically) {
  scene::Scene s = scene_file("scenes/fog.json");
  s.viewport = {240, 180};
  s.state.color_format = scene::ColorFormat::RGB565;
  render::RenderOptions o;
  o.swap_interval = 0;
  const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
  const render::RenderResult z = render_rtl(s, {"zunit"});
  const render::RenderResult c = render_rtl(s, {"color"});
  const render::RenderResult zc = render_rtl(s, {"zunit", "color"});
  EXPECT_EQ(f.frames.back(), z.frames.back());
  EXPECT_EQ(f.frames.back(), c.frames.back());
  EXPECT_EQ(f.frames.back(), zc.frames.back());
  expect_rtl_timed(z, {sc::kZunit});
  expect_rtl_timed(c, {sc::kColor});
  expect_rtl_timed(zc, {sc::kZunit, sc::kColor});
  // Each unit's RTL cycles are its own: the same whichever other units run as RTL.
  EXPECT_EQ(z.timing->end.unit[sc::kZunit].busy, zc.timing->end.unit[sc::kZunit].busy);
  EXPECT_EQ(c.timing->end.unit[sc::kColor].busy, zc.timing->end.unit[sc::kColor].busy);

  // The comparison table has one row per RTL unit and the frame's total.
  const render::RtlComparison cmp = render::compare_rtl(zc);
  ASSERT_EQ(cmp.units.size(), 2u);
  EXPECT_EQ(cmp.units[1].unit, "color");
  EXPECT_EQ(cmp.units[1].rtl, zc.timing->end.unit[sc::kColor].busy);
  EXPECT_EQ(cmp.units[1].approx, zc.approx_reference->end.unit[sc::kColor].busy);
  EXPECT_EQ(cmp.total.rtl, zc.timing->total_cycles);
  EXPECT_GT(cmp.rtl_wall_seconds, 0.0);
  EXPECT_GT(cmp.approx_cycles_per_second, 0.0);
  std::ostringstream text;
  render::print_rtl_comparison(text, cmp);
  EXPECT_NE(text.str().find("color"), std::string::npos);
  EXPECT_NE(text.str().find("frame"), std::string::npos);
  const nlohmann::json j = render::to_json(cmp);
  EXPECT_EQ(j.at("units").at("zunit").at("rtl_busy_cycles").get<uint64_t>(), zc.timing->end.unit[sc::kZunit].busy);
}

TEST(Rtl, UnitListIsParsedAgainstTheTable) {
  EXPECT_EQ(render::parse_rtl_units(""), (std::vector<std::string>{"zunit", "color", "memory"}));
  EXPECT_EQ(render::parse_rtl_units("all"), (std::vector<std::string>{"zunit", "color", "memory"}));
  EXPECT_EQ(render::parse_rtl_units("color, zunit"), (std::vector<std::string>{"zunit", "color"}));
  EXPECT_EQ(render::parse_rtl_units("color,color"), (std::vector<std::string>{"color"}));
  EXPECT_THROW(render::parse_rtl_units("zunit,fog"), std::invalid_argument);
  EXPECT_THROW(render::parse_rtl_units("zunit,"), std::invalid_argument);
  try {
    render::parse_rtl_units("raster");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zunit, color"), std::string::npos) << e.what();
  }
  EXPECT_THROW(render::make_rtl_units({"nope"}), std::invalid_argument);
  // One row per unit, each one building the unit it names.
  for (const render::RtlUnitInfo& u : render::rtl_unit_table()) {
    const std::unique_ptr<sc::TimedUnit> t = u.make();
    EXPECT_EQ(t->unit(), u.unit) << u.name;
    core::PixelUnits slots;
    t->install(slots);
    EXPECT_TRUE(slots.zunit != nullptr || slots.color != nullptr) << u.name;
    EXPECT_EQ(t->clocks(), 0u) << u.name;
  }
}

}  // namespace rg1::test
