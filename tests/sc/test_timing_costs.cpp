// Timing: the cost models respond to the work they model, and the SDRAM page model counts
// what it should.
#include <gtest/gtest.h>

#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/dram_pages.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;
using render::Fidelity;

namespace {
const sc::TimingSnapshot& end_of(const render::RenderResult& r) { return r.timing.value().end; }
}  // namespace

TEST(Timing, EachMoreSampleCostsTheInterpolatorOneCycle) {
  const render::RenderResult one = test::render_as(test::quad_scene(1, 1), Fidelity::Approx);
  const render::RenderResult two = test::render_as(test::quad_scene(2, 1), Fidelity::Approx);
  ASSERT_EQ(two.counters.at("samples_rasterized"), 2 * one.counters.at("samples_rasterized"));
  ASSERT_EQ(two.counters.at("tri_rasterized"), one.counters.at("tri_rasterized"));
  // One pipe: a walk's set-up per triangle, then a sample a clock (the edge walk to each row is
  // pipelined with the samples, as in rg1_raster), so the extra area costs exactly its samples.
  const sc::CostParams p;
  const uint64_t samples = one.counters.at("samples_rasterized"), tris = one.counters.at("tri_rasterized");
  EXPECT_EQ(end_of(one).unit[sc::kRaster].busy,
            p.raster_per_triangle * tris + p.raster_per_span * one.counters.at("spans") + samples);
  EXPECT_EQ(end_of(two).unit[sc::kRaster].busy - end_of(one).unit[sc::kRaster].busy,
            samples + p.raster_per_span * (two.counters.at("spans") - one.counters.at("spans")));
  // The Z unit's time also holds the frame's clear, which does not grow: its reads show the work.
  EXPECT_EQ(end_of(two).mem_bytes[sc::kZRead], 2 * end_of(one).mem_bytes[sc::kZRead]);
  // Setup sees the same triangles either way.
  EXPECT_EQ(end_of(two).unit[sc::kSetup].busy, end_of(one).unit[sc::kSetup].busy);
}

TEST(Timing, MorePipesTakeFewerInterpolatorCycles) {
  const scene::Scene s = test::quad_scene(3, 3);
  render::RenderOptions four;
  four.timing.pixel_pipes = 4;
  const render::RenderResult a = test::render_as(s, Fidelity::Approx);
  const render::RenderResult b = test::render_as(s, Fidelity::Approx, four);
  EXPECT_LT(end_of(b).unit[sc::kRaster].busy * 2, end_of(a).unit[sc::kRaster].busy);
  EXPECT_TRUE(a.frames.back().rgba == b.frames.back().rgba);
}

TEST(Timing, VertexCostGrowsWithLightsAndTheirKind) {
  const sc::CostParams p;
  core::TnlState s;
  s.lighting = false;
  const uint32_t unlit = sc::vertex_cycles(p, s);
  EXPECT_EQ(unlit, p.tnl_per_vertex);
  s.lighting = true;
  s.light_mask = 1;
  const uint32_t one = sc::vertex_cycles(p, s);
  EXPECT_EQ(one, unlit + p.tnl_per_directional);
  s.lights[1].kind = core::LightKind::Spot;
  s.light_mask = 3;
  EXPECT_EQ(sc::vertex_cycles(p, s), one + p.tnl_per_spot);
  // Specular costs per light whose specular colour, and the material's, is not black.
  s.specular = {1, 1, 1};
  s.lights[0].specular = {1, 1, 1};
  s.lights[1].specular = {0, 0, 0};
  EXPECT_EQ(sc::vertex_cycles(p, s), one + p.tnl_per_spot + p.tnl_per_specular);
  s.fog = core::FogKind::Exp;
  EXPECT_EQ(sc::vertex_cycles(p, s), one + p.tnl_per_spot + p.tnl_per_specular + p.tnl_per_fog);
}

TEST(Timing, SetupChargesPiecesSurvivorsAndClipping) {
  const sc::CostParams p;
  chip::TriangleWork t;
  EXPECT_EQ(sc::setup_cycles(p, t, 4), 0u);  // never assembled: setup never saw it
  t.assembled = true;
  t.pieces = 1;
  // A culled piece: the clip test and the EDGE stage, as rg1_setup takes 3 clocks for it.
  EXPECT_EQ(sc::setup_cycles(p, t, 4), p.setup_per_triangle + 3u);
  // One that gets planes: 24 clocks in the RTL, whatever the plane count (the planes divide at once).
  t.rasterized = 1;
  EXPECT_EQ(sc::setup_cycles(p, t, 4), p.setup_per_triangle + 24u);
  EXPECT_EQ(sc::setup_cycles(p, t, 7), p.setup_per_triangle + 24u);
  t.clipped = true;
  t.pieces = 3;
  t.rasterized = 2;
  EXPECT_EQ(sc::setup_cycles(p, t, 5), p.setup_per_triangle + p.setup_per_clipped + 3 * 3u + 2 * 21u);
  EXPECT_EQ(sc::clip_cycles(p, t), p.setup_per_triangle + p.setup_per_clipped);
  // A divider shared by the planes charges each plane.
  sc::CostParams serial = p;
  serial.setup_per_plane = 4;
  EXPECT_EQ(sc::setup_cycles(serial, t, 5) - sc::setup_cycles(p, t, 5), 2 * 5 * 4u);
}

TEST(Timing, PagesMissOnceAndBanksKeepTheirRows) {
  sc::MemoryParams m;
  sc::DramPages pages(m);
  EXPECT_EQ(pages.touch(0, 4096), 2u);      // rows 0 and 1, banks 0 and 1
  EXPECT_EQ(pages.touch(100, 64), 0u);      // row 0 still open
  EXPECT_EQ(pages.touch(4 * 2048, 16), 1u);  // row 4 evicts row 0 from bank 0
  EXPECT_EQ(pages.touch(0, 16), 1u);
  EXPECT_EQ(pages.touch(2048, 16), 0u);     // bank 1 kept row 1
  EXPECT_EQ(pages.touch(0, 0), 0u);
  EXPECT_EQ(sc::memory_cycles(m, {800, 2}), 100u + 2 * m.row_miss_cycles);
}

TEST(Timing, DepthFormatSetsZTraffic) {
  scene::Scene z16 = test::quad_scene(2, 2);
  scene::Scene z24 = z16;
  z24.state.depth_format = scene::DepthFormat::Z24;
  const render::RenderResult a = test::render_as(z16, Fidelity::Approx);
  const render::RenderResult b = test::render_as(z24, Fidelity::Approx);
  EXPECT_EQ(end_of(b).mem_bytes[sc::kZRead], 2 * end_of(a).mem_bytes[sc::kZRead]);
  // Twice the depth bytes to clear and test: a longer frame on a memory-bound chip.
  EXPECT_GT(b.timing->total_cycles, a.timing->total_cycles);
}

namespace {
// The C++ Z core, claiming three clocks per sample: a stand-in for a Z unit with its own time.
class SlowZ final : public core::ZUnit, public sc::TimedUnit {
 public:
  bool process_span(const core::ZSpan& s, core::VideoMemory& mem, uint8_t* pass, core::ZSpanResult& r) override {
    clocks_ += 3 * uint64_t{s.count};
    return core_.process_span(s, mem, pass, r);
  }
  sc::Unit unit() const override { return sc::kZunit; }
  void install(core::PixelUnits& slots) override { slots.zunit = this; }
  uint64_t clocks() const override { return clocks_; }

 private:
  core::ZUnitCore core_;
  uint64_t clocks_ = 0;
};
}  // namespace

TEST(Timing, AZUnitWithItsOwnClockTimesTheZUnit) {
  const scene::Scene s = test::quad_scene(2, 2);
  SlowZ z;
  render::RenderOptions opt;
  opt.timed_units = {&z};
  const render::RenderResult own = test::render_as(s, Fidelity::Approx);
  const render::RenderResult slow = test::render_as(s, Fidelity::Approx, opt);
  EXPECT_TRUE(own.frames.back().rgba == slow.frames.back().rgba);
  const uint64_t samples = own.counters.at("samples_rasterized");
  ASSERT_EQ(z.clocks(), 3 * samples);
  // The model charged a cycle a sample and its fill and drain per span; the stand-in three a sample.
  const sc::CostParams p;
  const uint64_t model = p.z_per_sample * samples + p.z_per_span * own.counters.at("spans");
  EXPECT_EQ(end_of(slow).unit[sc::kZunit].busy - end_of(own).unit[sc::kZunit].busy, 3 * samples - model);
}
