// Rtl.Fidelity*: the rtl fidelity (approx with any set of verilated units) renders what
// functional does, and reports each RTL unit's cycles beside the approx cost model's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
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

// The units that ran as RTL are within the calibration's 5 % of their cost model (docs/timing.md,
// "Calibration against the RTL"; setup, Z and colour exactly); every other unit is the cost
// model in both runs.
void expect_rtl_timed(const render::RenderResult& r, const std::vector<sc::Unit>& rtl) {
  ASSERT_TRUE(r.timing);
  ASSERT_TRUE(r.approx_reference);
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const uint64_t got = r.timing->end.unit[u].busy, model = r.approx_reference->end.unit[u].busy;
    if (std::find(rtl.begin(), rtl.end(), u) != rtl.end()) {
      EXPECT_GT(got, 0u) << sc::unit_name(u);
      EXPECT_NEAR(static_cast<double>(got), static_cast<double>(model), 0.05 * static_cast<double>(model))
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
  EXPECT_EQ(r.rtl_units, (std::vector<std::string>{"raster", "zunit", "fog", "color", "setup", "resolve", "memory"}));
  expect_rtl_timed(r, {sc::kRaster, sc::kZunit, sc::kColor, sc::kSetup});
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

// Every frame and every work counter (those before CYCLES; the rest are time) the same.
void expect_same_work(const render::RenderResult& f, const render::RenderResult& r, const std::string& what) {
  ASSERT_EQ(r.frames.size(), f.frames.size()) << what;
  for (size_t i = 0; i < f.frames.size(); ++i)
    EXPECT_TRUE(r.frames[i] == f.frames[i]) << what << ": frame " << i << " differs";
  for (uint32_t i = 0; i < static_cast<uint32_t>(regs::Counter::CYCLES); ++i) {
    const char* name = regs::counter_name(static_cast<regs::Counter>(i));
    EXPECT_EQ(r.counters.at(name), f.counters.at(name)) << what << ": " << name;
  }
}

TEST(Rtl, FidelityWithTheRtlInterpolatorRendersEverySceneIdentically) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") files.push_back("scenes/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 6u);
  for (const std::string& file : files) {
    scene::Scene s = scene_file(file);
    // A quarter of the pixels or fewer keeps three verilated runs per scene short.
    s.viewport = {std::min(s.viewport.width, 160), std::min(s.viewport.height, 120)};
    render::RenderOptions o;
    o.swap_interval = 0;
    const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
    const render::RenderResult r = render_rtl(s, {"raster"});
    const render::RenderResult all = render_rtl(s, {});
    expect_same_work(f, r, file + " --rtl raster");
    expect_same_work(f, all, file + " --rtl all");
    ASSERT_TRUE(r.timing && all.timing) << file;
    // The interpolator's cycles are its RTL's, whichever other units run as RTL.
    EXPECT_GT(r.timing->end.unit[sc::kRaster].busy, 0u) << file;
    EXPECT_EQ(r.timing->end.unit[sc::kRaster].busy, all.timing->end.unit[sc::kRaster].busy) << file;
    // The cost model counts the RTL's clocks exactly (docs/timing.md, Interpolator).
    EXPECT_EQ(r.timing->end.unit[sc::kRaster].busy, r.approx_reference->end.unit[sc::kRaster].busy) << file;
  }
  // So a cost table that is off shows the rtl run's time is the RTL's, not the table's.
  scene::Scene s = scene_file(files.front());
  s.viewport = {std::min(s.viewport.width, 160), std::min(s.viewport.height, 120)};
  render::RenderOptions o;
  o.swap_interval = 0;
  o.rtl_units = {"raster"};
  const render::RenderResult r = render_as(s, render::Fidelity::Rtl, o);
  o.timing.cost.raster_per_triangle += 100;
  const render::RenderResult off = render_as(s, render::Fidelity::Rtl, o);
  ASSERT_TRUE(r.timing && off.timing && r.approx_reference && off.approx_reference);
  EXPECT_EQ(off.timing->end.unit[sc::kRaster].busy, r.timing->end.unit[sc::kRaster].busy);
  EXPECT_GT(off.approx_reference->end.unit[sc::kRaster].busy, r.approx_reference->end.unit[sc::kRaster].busy);
}

// The fog unit as RTL (--rtl fog), every fog function per pixel and per vertex: the image and
// the work are functional's, and the fog row compares its clocks with its cost model, which is
// the RTL's n + 16 per span (its 16-deep pipeline fills and drains; cost_fog_per_span).
TEST(Rtl, FidelityWithTheRtlFogUnitRendersFogIdentically) {
  const scene::FogMode modes[] = {scene::FogMode::Linear, scene::FogMode::Exp, scene::FogMode::Exp2};
  for (const scene::FogMode mode : modes) {
    for (const bool per_pixel : {true, false}) {
      scene::Scene s = scene_file("scenes/fog.json");
      s.viewport = {160, 120};
      s.fog.mode = mode;
      s.fog.per_pixel = per_pixel;
      s.fog.density = 0.08;
      const std::string what = "fog mode " + std::to_string(static_cast<int>(mode)) + (per_pixel ? " per pixel" : " per vertex");
      render::RenderOptions o;
      o.swap_interval = 0;
      const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
      const render::RenderResult r = render_rtl(s, {"fog"});
      expect_same_work(f, r, what);
      ASSERT_TRUE(r.timing && r.approx_reference) << what;
      const uint64_t samples = r.counters.at("samples_rasterized"), spans = r.counters.at("spans");
      const sc::CostParams cost;
      EXPECT_EQ(r.approx_reference->fog_busy_cycles, cost.fog_per_sample * samples + cost.fog_per_span * spans) << what;
      EXPECT_EQ(r.timing->fog_busy_cycles, samples + 16 * spans) << what;
      const render::RtlComparison cmp = render::compare_rtl(r);
      ASSERT_EQ(cmp.units.size(), 1u) << what;
      EXPECT_EQ(cmp.units[0].unit, "fog");
      EXPECT_EQ(cmp.units[0].rtl, r.timing->fog_busy_cycles);
      EXPECT_EQ(cmp.units[0].approx, r.approx_reference->fog_busy_cycles);
      EXPECT_EQ(cmp.units[0].error_pct, 0.0) << what;
      // The fog unit works beside Z: the Z stage takes the longer of the two per span in both, so
      // with the calibrated fog cost the Z unit's busy cycles are the same, and the RTL Z unit and
      // the RTL fog unit can run together.
      EXPECT_EQ(r.timing->end.unit[sc::kZunit].busy, r.approx_reference->end.unit[sc::kZunit].busy) << what;
      const render::RenderResult zf = render_rtl(s, {"zunit", "fog"});
      expect_same_work(f, zf, what + " with the Z unit");
      EXPECT_EQ(zf.timing->fog_busy_cycles, r.timing->fog_busy_cycles) << what;
    }
  }
  // A scene without fog never starts the unit.
  scene::Scene d = scene_file("scenes/demo.json");
  d.viewport = {160, 120};
  const render::RenderResult r = render_rtl(d, {"fog"});
  EXPECT_EQ(r.timing->fog_busy_cycles, 0u);
  EXPECT_EQ(r.approx_reference->fog_busy_cycles, 0u);
}

// The AA resolve as RTL (--rtl resolve), in every filter and format: the image and the work are
// functional's, and the resolve row's clocks equal its cost model's, which has the RTL's
// structure: a box reads exactly its samples, quincunx 3 a pixel and 2 more a row (it keeps the
// corner pair it shares with the next pixel), one a clock, plus 5 clocks a frame to drain.
TEST(Rtl, FidelityWithTheRtlResolveRendersEveryFilterIdentically) {
  struct Case {
    scene::AAMode aa;
    int jitter;
    scene::ColorFormat format;
  } const cases[] = {
      {scene::AAMode::Rotated4, 0, scene::ColorFormat::RGBA8888},
      {scene::AAMode::Grid4x4, 0, scene::ColorFormat::RGB565},
      {scene::AAMode::Random, 3, scene::ColorFormat::RGB565},
      {scene::AAMode::Quincunx, 0, scene::ColorFormat::RGB565},
  };
  for (const Case& c : cases) {
    scene::Scene s = scene_file("scenes/aa_edges.json");
    s.viewport = {160, 120};
    s.state.aa = c.aa;
    s.state.color_format = c.format;
    s.state.jitter.clear();
    for (int i = 0; i < c.jitter; ++i) s.state.jitter.push_back({(i * 5 + 3) % 16, (i * 7 + 1) % 16});
    const std::string what = "aa " + std::to_string(static_cast<int>(c.aa));
    render::RenderOptions o;
    o.swap_interval = 0;
    const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
    const render::RenderResult r = render_rtl(s, {"resolve"});
    expect_same_work(f, r, what);
    ASSERT_TRUE(r.timing && r.approx_reference) << what;
    const uint64_t pixels = r.counters.at("resolved_pixels"), frames = pixels / (160 * 120);
    ASSERT_GT(frames, 0u) << what;
    const uint64_t count = c.aa == scene::AAMode::Grid4x4 ? 16 : c.aa == scene::AAMode::Random ? 3 : c.aa == scene::AAMode::Quincunx ? 2 : 4;
    const uint64_t reads = c.aa == scene::AAMode::Quincunx ? 3 * pixels + 2 * 120 * frames : count * pixels;
    EXPECT_EQ(r.timing->resolve_busy_cycles, reads + 5 * frames) << what;
    EXPECT_EQ(r.approx_reference->resolve_busy_cycles, r.timing->resolve_busy_cycles) << what;
    // The resolve runs in colour write's stage: its clocks replace the model's there, and colour
    // write's spans are the cost model's in both runs.
    EXPECT_EQ(r.timing->end.unit[sc::kColor].busy - r.timing->resolve_busy_cycles,
              r.approx_reference->end.unit[sc::kColor].busy - r.approx_reference->resolve_busy_cycles)
        << what;
    const render::RtlComparison cmp = render::compare_rtl(r);
    ASSERT_EQ(cmp.units.size(), 1u) << what;
    EXPECT_EQ(cmp.units[0].unit, "resolve");
    EXPECT_EQ(cmp.units[0].rtl, r.timing->resolve_busy_cycles);
    EXPECT_EQ(cmp.units[0].approx, r.approx_reference->resolve_busy_cycles);
    const render::RenderResult all = render_rtl(s, {});
    expect_same_work(f, all, what + ", every RTL unit");
    EXPECT_EQ(all.timing->resolve_busy_cycles, r.timing->resolve_busy_cycles) << what;
  }
  // Without AA nothing is resolved and the unit never runs.
  scene::Scene d = scene_file("scenes/demo.json");
  d.viewport = {160, 120};
  const render::RenderResult r = render_rtl(d, {"resolve"});
  EXPECT_EQ(r.timing->resolve_busy_cycles, 0u);
  EXPECT_EQ(r.approx_reference->resolve_busy_cycles, 0u);
}

// Every clock the RTL interpolator runs is charged to the interpolator, triangles with no
// covered sample included, and nothing else is: its busy cycles are the RTL's clock count.
TEST(Rtl, FidelityChargesTheInterpolatorItsRtlClocks) {
  // aa_edges: four sample offsets per triangle; demo: one, with culled and off-screen pieces.
  for (const char* file : {"scenes/aa_edges.json", "scenes/demo.json"}) {
    scene::Scene s = scene_file(file);
    s.viewport = {160, 120};
    render::RenderOptions o;
    o.swap_interval = 0;
    const render::RtlUnitSet units = render::make_rtl_units({"raster"});
    o.timed_units = units.pointers();
    const render::RenderResult r = render_as(s, render::Fidelity::Approx, o);
    ASSERT_TRUE(r.timing) << file;
    EXPECT_GT(units.units[0]->clocks(), 0u) << file;
    EXPECT_EQ(r.timing->end.unit[sc::kRaster].busy, units.units[0]->clocks()) << file;
  }
  // A triangle that covers no sample centre still takes the RTL's set-up clocks.
  const std::string text = R"({
    "viewport": {"width": 64, "height": 48},
    "camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1], "orthographic": true,
               "ortho_height": 4, "near": 1, "far": 10},
    "objects": [{"mesh": {"builtin": "plane", "subdivisions": 1},
                 "transform": {"scale": [0.01, 1, 0.01]}, "material": {"diffuse": [1, 1, 1]}}],
    "state": {"lighting": false, "cull": "none"}, "frames": 1})";
  const scene::Scene tiny = scene::parse_scene(text, "tiny", "");
  render::RenderOptions o;
  o.swap_interval = 0;
  const render::RtlUnitSet units = render::make_rtl_units({"raster"});
  o.timed_units = units.pointers();
  const render::RenderResult r = render_as(tiny, render::Fidelity::Approx, o);
  ASSERT_GT(r.counters.at("tri_rasterized"), 0u);
  EXPECT_EQ(r.counters.at("samples_rasterized"), 0u);
  EXPECT_GT(units.units[0]->clocks(), 0u);
  EXPECT_EQ(r.timing->end.unit[sc::kRaster].busy, units.units[0]->clocks());
}

TEST(Rtl, ReportHasAnInterpolatorRow) {
  scene::Scene s = scene_file("scenes/demo.json");
  s.viewport = {160, 120};
  const render::RenderResult r = render_rtl(s, {});
  const render::RtlComparison cmp = render::compare_rtl(r);
  ASSERT_EQ(cmp.units.size(), 7u);  // raster, zunit, fog, color, setup, resolve, memory
  const render::RtlComparison::Row& raster = cmp.units[0];
  EXPECT_EQ(raster.unit, "raster");
  EXPECT_EQ(raster.rtl, r.timing->end.unit[sc::kRaster].busy);
  EXPECT_EQ(raster.approx, r.approx_reference->end.unit[sc::kRaster].busy);
  EXPECT_GT(raster.approx, 0u);
  // The cost model's error against the RTL.
  const double pct = 100.0 * (static_cast<double>(raster.approx) - static_cast<double>(raster.rtl)) /
                     static_cast<double>(raster.rtl);
  EXPECT_NEAR(raster.error_pct, pct, 1e-9);
  std::ostringstream text;
  render::print_rtl_comparison(text, cmp);
  EXPECT_NE(text.str().find("raster"), std::string::npos) << text.str();
  const nlohmann::json j = render::to_json(cmp);
  EXPECT_EQ(j.at("units").at("raster").at("rtl_busy_cycles").get<uint64_t>(), raster.rtl);
  EXPECT_EQ(j.at("rtl_units").at(0).get<std::string>(), "raster");
}

TEST(Rtl, UnitListIsParsedAgainstTheTable) {
  EXPECT_EQ(render::parse_rtl_units(""), (std::vector<std::string>{"raster", "zunit", "fog", "color", "setup", "resolve", "memory"}));
  EXPECT_EQ(render::parse_rtl_units("all"), (std::vector<std::string>{"raster", "zunit", "fog", "color", "setup", "resolve", "memory"}));
  EXPECT_EQ(render::parse_rtl_units("setup,raster"), (std::vector<std::string>{"raster", "setup"}));
  EXPECT_EQ(render::parse_rtl_units("fog,zunit"), (std::vector<std::string>{"zunit", "fog"}));
  EXPECT_EQ(render::parse_rtl_units("color, zunit"), (std::vector<std::string>{"zunit", "color"}));
  EXPECT_EQ(render::parse_rtl_units("color,raster"), (std::vector<std::string>{"raster", "color"}));
  EXPECT_EQ(render::parse_rtl_units("color,color"), (std::vector<std::string>{"color"}));
  EXPECT_EQ(render::parse_rtl_units("resolve,color"), (std::vector<std::string>{"color", "resolve"}));
  EXPECT_THROW(render::parse_rtl_units("zunit,blitter"), std::invalid_argument);
  EXPECT_THROW(render::parse_rtl_units("zunit,"), std::invalid_argument);
  try {
    render::parse_rtl_units("blitter");
    ADD_FAILURE() << "blitter is not an RTL unit";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("raster, zunit, fog, color, setup, resolve"), std::string::npos) << e.what();
  }
  EXPECT_THROW(render::make_rtl_units({"nope"}), std::invalid_argument);
  // One row per unit, each one building the unit it names.
  for (const render::RtlUnitInfo& u : render::rtl_unit_table()) {
    const std::unique_ptr<sc::TimedUnit> t = u.make();
    EXPECT_EQ(t->unit(), u.unit) << u.name;
    core::PixelUnits slots;
    t->install(slots);
    EXPECT_EQ(int{slots.zunit != nullptr} + int{slots.color != nullptr} + int{slots.raster != nullptr} +
                  int{slots.setup != nullptr} + int{slots.fog != nullptr} + int{slots.resolve != nullptr},
              1)
        << u.name;
    EXPECT_EQ(t->beside(), u.beside) << u.name;
    EXPECT_EQ(t->resolves(), u.resolve) << u.name;
    EXPECT_EQ(t->clocks(), 0u) << u.name;
  }
}

}  // namespace rg1::test
