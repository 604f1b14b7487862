// Timing: the cost models respond to the work they model, and the SDRAM page model counts
// what it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/dram_pages.h"
#include "rtl_model/sc/work_recorder.h"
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

// A batch's accesses followed by a RowTracer (the recorder) and replayed per unit (the
// controller) open the same rows and count the same misses per client as touching each access in
// issue order, as the controller replayed WorkBatch::ranges before: random geometries (rows and
// banks not powers of two too), random open rows, accesses of one to several rows, touches of
// other clients (scanout, host) between the units' replays, and batches the tracer discards.
TEST(Timing, RowTracesReplayAsTheirAccessesTouchedInOrder) {
  std::mt19937 rng(20261225);
  auto pick = [&](uint32_t lo, uint32_t hi) { return std::uniform_int_distribution<uint32_t>(lo, hi)(rng); };
  const uint32_t rows[] = {256, 1000, 2048, 3000, 16384};
  const sc::Client unit_clients[sc::kRowTraces][2] = {
      {sc::kVertex, sc::kVertex}, {sc::kZRead, sc::kZWrite}, {sc::kColorRead, sc::kColorWrite}};
  uint64_t checked = 0, missed = 0;
  for (int round = 0; round < 400; ++round) {
    sc::MemoryParams m;
    m.row_bytes = rows[pick(0, 4)];
    m.banks = pick(1, sc::RowTracer::kBanks);
    sc::DramPages ref(m), fast(m);
    sc::RowTracer tracer(m);
    ASSERT_TRUE(tracer.usable());
    // Addresses within a few rows' worth of each other, so rows repeat and banks collide.
    const uint32_t window = m.row_bytes * m.banks * pick(1, 3);
    const uint32_t base = pick(0, 1u << 24);
    auto access = [&](uint32_t max_rows) {
      const uint32_t addr = base + pick(0, window);
      return std::pair<uint32_t, uint32_t>(addr, pick(0, m.row_bytes * max_rows));
    };
    for (int i = 0; i < 20; ++i) {
      const auto [a, n] = access(2);
      ASSERT_EQ(ref.touch(a, n), fast.touch(a, n));
    }
    for (int batch = 0; batch < 30; ++batch) {
      sc::WorkBatch b;
      std::vector<sc::MemRange> issued;
      const int accesses = static_cast<int>(pick(0, 60));
      for (int i = 0; i < accesses; ++i) {
        const sc::Client c = unit_clients[pick(0, sc::kRowTraces - 1)][pick(0, 1)];
        const auto [a, n] = access(pick(0, 9) == 0 ? 6 : 1);
        tracer.access(c, a, n);
        issued.push_back({a, n, c});
      }
      if (pick(0, 15) == 0) {  // dropped, as a draw that never ended
        tracer.discard();
        continue;
      }
      tracer.finish(b);
      EXPECT_LE(b.bank_rows.size(), sc::kRowTraces * m.banks);
      // The units' shares in a random order, a scanout or host access between some of them.
      int order[sc::kRowTraces] = {0, 1, 2};
      std::shuffle(order, order + sc::kRowTraces, rng);
      for (int t : order) {
        uint64_t want[sc::kClientCount] = {}, got[sc::kClientCount] = {};
        for (const sc::MemRange& r : issued)
          if (sc::row_trace_of(r.client) == t) want[r.client] += ref.touch(r.addr, r.bytes);
        fast.replay(b, t, got);
        for (int c = 0; c < sc::kClientCount; ++c) {
          ASSERT_EQ(got[c], want[c]) << "round " << round << " batch " << batch << " unit " << t << " client " << c;
          missed += got[c];
        }
        ++checked;
        if (pick(0, 1)) {
          const auto [a, n] = access(2);
          ASSERT_EQ(ref.touch(a, n), fast.touch(a, n));
        }
      }
    }
    // Both models end with the same rows open: every bank's row probed in turn.
    for (uint32_t r = 0; r < 2 * m.banks; ++r) {
      const uint32_t a = base + r * m.row_bytes;
      ASSERT_EQ(ref.touch(a, 1), fast.touch(a, 1));
    }
  }
  EXPECT_GT(missed, checked);  // the vectors do miss, often
}

// span()'s default-board path gives the batches the general path gives: random spans (runs,
// rows, bases, pitches, Z and colour formats, depth functions, fog, failed and written samples)
// on random boards (pipes, bus widths, rows and banks; the general path's own boards too), with
// the draw-order pages kept or not.
TEST(Timing, SpanFastPathRecordsWhatTheGeneralPathRecords) {
  std::mt19937 rng(1225);
  auto pick = [&](uint32_t lo, uint32_t hi) { return std::uniform_int_distribution<uint32_t>(lo, hi)(rng); };
  const chip::CommandProcessor cp(1u << 20);
  uint64_t spans = 0;
  for (int round = 0; round < 600; ++round) {
    sc::TimingConfig cfg;
    const uint32_t pipes[] = {1, 2, 3, 4}, bus[] = {2, 4, 8, 16, 32, 12}, rows[] = {256, 2048, 3000, 16384};
    cfg.pixel_pipes = pipes[pick(0, 3)];
    cfg.memory.bus_bytes = bus[pick(0, 5)];
    cfg.memory.row_bytes = rows[pick(0, 3)];
    cfg.memory.banks = pick(1, 20);  // above 16: every access in WorkBatch::ranges
    cfg.memory.span_words = pick(0, 3) != 0;
    cfg.batch_triangles = pick(1, 8);
    cfg.cost.z_per_sample = pick(1, 3);
    cfg.cost.color_per_sample = pick(1, 3);
    cfg.cost.fog_per_sample = pick(1, 3);
    cfg.cost.raster_per_span = pick(0, 2);
    sc::WorkRecorder fast(cfg, cp), general(cfg, cp);
    general.use_any_span(true);
    const bool regions = pick(0, 1);
    fast.count_region_memory(regions);
    general.count_region_memory(regions);
    chip::DrawState ds;
    ds.pixel.z24 = pick(0, 1);
    ds.pixel.rgb565 = pick(0, 1);
    ds.pixel.depth_test = pick(0, 3) != 0;
    ds.pixel.depth_func = static_cast<core::DepthFunc>(pick(0, 7));
    fast.start_draw(1, 300);
    general.start_draw(1, 300);
    fast.draw_begin(ds);
    general.draw_begin(ds);
    core::PixelState ps = ds.pixel;
    ps.depth_base = pick(0, 1u << 20) & ~1u;
    ps.color_base = pick(0, 1u << 20) & ~3u;
    ps.depth_pitch = pick(1, 1024) * 2;
    ps.color_pitch = pick(1, 1024) * 4;
    for (int t = 0; t < 100; ++t) {
      for (uint32_t k = pick(0, 6); k > 0; --k) {
        core::Span sp;
        sp.y = static_cast<int>(pick(0, 479));
        sp.x0 = static_cast<int>(pick(0, 639));
        sp.x1 = sp.x0 + static_cast<int>(pick(0, 700));
        const uint32_t n = static_cast<uint32_t>(sp.x1 - sp.x0);
        ps.fog = pick(0, 3) == 0;
        chip::SpanWork w;
        w.z_failed = pick(0, n);
        w.z_writes = pick(0, 2) ? n - w.z_failed : 0;
        w.written = pick(0, 3) ? n - w.z_failed : 0;
        fast.span(sp, ps, w);
        general.span(sp, ps, w);
        ++spans;
      }
      chip::TriangleWork tw;
      tw.indices = 3;
      tw.shaded = pick(0, 3);
      tw.assembled = true;
      tw.pieces = tw.rasterized = 1;
      fast.triangle(tw);
      general.triangle(tw);
    }
    fast.draw_end();
    general.draw_end();
    ASSERT_EQ(fast.fog_busy(), general.fog_busy());
    const std::vector<sc::WorkBatch>&a = fast.batches(), &b = general.batches();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      for (int u = 0; u < sc::kUnitCount; ++u) ASSERT_EQ(a[i].cycles[u], b[i].cycles[u]) << "round " << round;
      for (int c = 0; c < sc::kClientCount; ++c) {
        ASSERT_EQ(a[i].mem[c].bytes, b[i].mem[c].bytes);
        ASSERT_EQ(a[i].mem[c].words, b[i].mem[c].words);
        ASSERT_EQ(a[i].mem[c].row_misses, b[i].mem[c].row_misses);
        ASSERT_EQ(a[i].row_changes[c], b[i].row_changes[c]);
      }
      ASSERT_EQ(a[i].bank_rows.size(), b[i].bank_rows.size());
      for (size_t k = 0; k < a[i].bank_rows.size(); ++k) {
        const sc::BankRows &x = a[i].bank_rows[k], &y = b[i].bank_rows[k];
        ASSERT_TRUE(x.first == y.first && x.last == y.last && x.unit == y.unit && x.bank == y.bank && x.client == y.client);
      }
      ASSERT_EQ(a[i].ranges.size(), b[i].ranges.size());
      for (size_t k = 0; k < a[i].ranges.size(); ++k)
        ASSERT_TRUE(a[i].ranges[k].addr == b[i].ranges[k].addr && a[i].ranges[k].bytes == b[i].ranges[k].bytes &&
                    a[i].ranges[k].client == b[i].ranges[k].client);
    }
  }
  EXPECT_GT(spans, 150000u);
}

// The per-span divisions with their shifts found once equal the ones that find them each time.
TEST(Timing, WidthDividerDividesAsDivWidth) {
  std::mt19937 rng(7);
  const uint32_t divisors[] = {1, 2, 3, 4, 5, 7, 8, 12, 16, 32, 64, 100};
  for (uint32_t d : divisors) {
    const sc::WidthDivider w(d);
    sc::MemoryParams m;
    m.bus_bytes = d;
    for (int i = 0; i < 20000; ++i) {
      const uint32_t a = static_cast<uint32_t>(rng()) >> (rng() % 32), len = static_cast<uint32_t>(rng() % 5000);
      ASSERT_EQ(w(a), sc::div_width(a, d));
      ASSERT_EQ(sc::pipe_cycles(w, i % 3, len), sc::pipe_cycles(i % 3, len, d));
      if (uint64_t{a} + len <= 0xFFFFFFFFu) {
        ASSERT_EQ(sc::bus_words(w, a, len), sc::bus_words(m, a, len));
      }
    }
  }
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
