// History.*: what the approx chip remembers of its flips and regions stays bounded over any
// number of frames unless a report asks for all of it (docs/robustness.md, "Memory over frames"),
// and what every reader needs (the FRAMES counter, the frame-time range, the per-frame figures of
// a report) is the same either way. Container sizes are checked, not timings.
//   RG1_HISTORY_FRAMES=20000 build/tests/rg1_sc_tests --gtest_filter='History.*'   more frames
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "platform/approx_board.h"
#include "rtl_model/sc/flip_log.h"
#include "rtl_model/sc/region_stats.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;
using sc::RegionKind;

namespace {

int frames_to_run(int ci_default) {
  const char* e = std::getenv("RG1_HISTORY_FRAMES");
  return e ? std::max(1, std::atoi(e)) : ci_default;
}

// Frame k: clear, draw a triangle, swap(interval) on a 16 x 16 target. After the run, the
// chip's containers and its FRAMES counter as the driver reads them.
struct LongRun {
  size_t flips_held = 0, snapshots_held = 0, regions_held = 0, most_regions_held = 0;
  sc::FlipSummary summary;
  uint32_t frames_counter = 0;
};

LongRun long_run(int frames, int interval, int buffers, bool keep_history) {
  platform::ApproxBoard board;
  board.chip().keep_history(keep_history);
  LongRun out;
  board.run([&](driver::Mmio& bus) {
    // Interval 1 paces frames at 60 Hz: 120 frames are 2 s of simulated time, which the default
    // watchdog of finish() (1 s) would take for a hang.
    driver::DeviceOptions opt;
    opt.watchdog_ps = 1'000'000'000'000'000ull;  // 1000 s
    driver::Device dev(bus, board.memory_bytes(), opt);
    driver::FramebufferConfig fb;
    fb.width = 16;
    fb.height = 16;
    fb.buffers = buffers;
    dev.configure(fb);
    const driver::MeshBuffer tri = dev.upload_mesh({-0.5f, -0.5f, 0, 0, 0, 1, 0.5f, -0.5f, 0, 0, 0, 1, 0, 0.5f, 0, 0, 0, 1}, {0, 1, 2});
    const float id4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    dev.set_matrices(id4, id4, id3);
    dev.set_tnl({false, true, true});
    for (int k = 0; k < frames; ++k) {
      dev.clear(true, true, 0xFF000000u | static_cast<uint32_t>(k), 0xFFFF);
      dev.draw(tri);
      dev.swap(interval);
      // Sampled while the run goes on, not only at its end: the ledger must not grow and then
      // shrink back.
      out.most_regions_held = std::max(out.most_regions_held, board.chip().regions().size());
    }
    dev.finish();
    out.frames_counter = dev.read_counter(regs::Counter::FRAMES);
  });
  out.flips_held = board.chip().flips().size();
  out.snapshots_held = board.chip().flip_snapshots().size();
  out.regions_held = board.chip().regions().size();
  out.summary = board.chip().flip_summary();
  return out;
}

}  // namespace

TEST(History, FlipLogKeepsTheLastFlipsAndTheWholeRunsSummary) {
  const int n = 50 * frames_to_run(1000);
  sc::FlipLog bounded, all;
  all.keep_all(true);
  uint64_t t = 0, shortest = UINT64_MAX, longest = 0;
  sc::TimingSnapshot snap;
  for (int k = 0; k < n; ++k) {
    // Frame times 1..997 ps in a scrambled order, so neither end of the range is the last flip.
    const uint64_t frame_ps = 1 + (static_cast<uint64_t>(k) * 7919u) % 997u;
    t += frame_ps;
    shortest = std::min(shortest, frame_ps);
    longest = std::max(longest, frame_ps);
    sc::FlipRecord f;
    f.frame = bounded.count();
    f.flip_ps = t;
    snap.cycles = t;
    bounded.add(f, &snap);
    all.add(f, &snap);
    ASSERT_LE(bounded.records().size(), sc::FlipLog::kRecent) << "after flip " << k;
    ASSERT_TRUE(bounded.snapshots().empty());
  }
  EXPECT_EQ(bounded.summary().count, static_cast<uint32_t>(n));
  EXPECT_EQ(bounded.summary().shortest_ps, shortest);
  EXPECT_EQ(bounded.summary().longest_ps, longest);
  // The ones kept are the last ones, in order.
  ASSERT_EQ(bounded.records().size(), sc::FlipLog::kRecent);
  for (size_t i = 0; i < sc::FlipLog::kRecent; ++i)
    EXPECT_EQ(bounded.records()[i].frame, static_cast<uint32_t>(n) - sc::FlipLog::kRecent + i);
  // keep_all: everything, with the same summary.
  EXPECT_EQ(all.records().size(), static_cast<size_t>(n));
  EXPECT_EQ(all.snapshots().size(), static_cast<size_t>(n));
  EXPECT_EQ(all.summary().shortest_ps, shortest);
  EXPECT_EQ(all.summary().longest_ps, longest);
}

TEST(History, RegionLedgerHoldsOnlyRegionsInFlight) {
  const int frames = 10 * frames_to_run(1000);
  sc::RegionLedger bounded, all;
  all.keep_all(true);
  // As with triple buffering: a frame's swap region stays open until the next frame's draws
  // have finished, so regions close out of order and a closed one can sit behind an open one.
  uint32_t open_swap_b = 0, open_swap_a = 0;
  bool swap_open = false;
  size_t most = 0;
  uint32_t total = 0;
  for (int f = 0; f < frames; ++f) {
    const uint32_t frame = static_cast<uint32_t>(f);
    for (RegionKind k : {RegionKind::Clear, RegionKind::Draw, RegionKind::Draw}) {
      const uint32_t b = bounded.open(k, frame, 10 * frame);
      const uint32_t a = all.open(k, frame, 10 * frame);
      ASSERT_EQ(a, b) << "ids are the regions' positions in the run";
      ASSERT_EQ(bounded.at(b).kind, k);
      ASSERT_EQ(bounded.at(b).frame, frame);
      bounded.at(b).mem_bytes[0] += 4;  // written while open, as the units do
      all.at(a).mem_bytes[0] += 4;
      ASSERT_EQ(bounded.close(b, 10 * frame + 5, 1).mem_bytes[0], 4u);
      all.close(a, 10 * frame + 5, 1);
      total += 1;
    }
    if (swap_open) {
      EXPECT_EQ(bounded.at(open_swap_b).kind, RegionKind::Swap);
      EXPECT_EQ(bounded.at(open_swap_b).frame, frame - 1);
      bounded.close(open_swap_b, 10 * frame + 6, 1);
      all.close(open_swap_a, 10 * frame + 6, 1);
    }
    open_swap_b = bounded.open(RegionKind::Swap, frame, 10 * frame + 7);
    open_swap_a = all.open(RegionKind::Swap, frame, 10 * frame + 7);
    swap_open = true;
    total += 1;
    most = std::max(most, bounded.held().size());
  }
  // The open swap, the three regions behind it, and the one being opened.
  EXPECT_LE(most, 5u);
  EXPECT_EQ(all.held().size(), total);
  // Numbering per kind is the run's, whatever was dropped.
  EXPECT_EQ(bounded.at(open_swap_b).index, static_cast<uint32_t>(frames));
  EXPECT_EQ(all.held().back().index, static_cast<uint32_t>(frames));
}

TEST(History, ApproxChipHoldsFlatOverFramesAtEverySwapMode) {
  const int frames = frames_to_run(120);
  struct Mode {
    int interval, buffers;
  };
  for (const Mode m : {Mode{0, 2}, Mode{1, 2}, Mode{1, 3}}) {
    SCOPED_TRACE("interval " + std::to_string(m.interval) + ", " + std::to_string(m.buffers) + " buffers");
    const LongRun r = long_run(frames, m.interval, m.buffers, false);
    EXPECT_EQ(r.frames_counter, static_cast<uint32_t>(frames));
    EXPECT_EQ(r.summary.count, static_cast<uint32_t>(frames));
    EXPECT_EQ(r.flips_held, std::min<size_t>(sc::FlipLog::kRecent, static_cast<size_t>(frames)));
    EXPECT_EQ(r.snapshots_held, 0u);
    // A frame is a clear, a draw, a resolve-less swap: a few regions in flight at most.
    EXPECT_LE(r.most_regions_held, 8u);
    EXPECT_LE(r.regions_held, 8u);
    EXPECT_GT(r.summary.shortest_ps, 0u);
    EXPECT_LE(r.summary.shortest_ps, r.summary.longest_ps);
  }
}

TEST(History, KeepHistoryKeepsEveryFlipSnapshotAndRegion) {
  const int frames = std::min(frames_to_run(120), 2000);
  const LongRun r = long_run(frames, 1, 3, true);
  EXPECT_EQ(r.frames_counter, static_cast<uint32_t>(frames));
  EXPECT_EQ(r.flips_held, static_cast<size_t>(frames));
  EXPECT_EQ(r.snapshots_held, static_cast<size_t>(frames));
  EXPECT_EQ(r.regions_held, 3u * static_cast<size_t>(frames));  // clear, draw, swap
}

// The readers of a render's timing: the frame-time range print_timing shows comes from the
// summary and must match the full list a report has; the report's per-frame parts need the
// history and get it.
TEST(History, RenderSummaryMatchesTheFullFlipList) {
  const scene::Scene s = test::quad_scene(0.2, 0.2, 40, 1);
  render::RenderOptions full, flat;
  full.keep_history = true;
  flat.keep_history = false;
  const render::TimingResult a = test::render_as(s, render::Fidelity::Approx, full).timing.value();
  const render::TimingResult b = test::render_as(s, render::Fidelity::Approx, flat).timing.value();
  ASSERT_EQ(a.flips.size(), 40u);
  ASSERT_EQ(a.flip_snapshots.size(), 40u);
  EXPECT_FALSE(a.regions.empty());
  uint64_t prev = 0, lo = UINT64_MAX, hi = 0;
  for (const sc::FlipRecord& f : a.flips) {
    lo = std::min(lo, f.flip_ps - prev);
    hi = std::max(hi, f.flip_ps - prev);
    prev = f.flip_ps;
  }
  EXPECT_EQ(a.flip_summary.count, 40u);
  EXPECT_EQ(a.flip_summary.shortest_ps, lo);
  EXPECT_EQ(a.flip_summary.longest_ps, hi);
  // The same run without history: same summary, same totals, the last flips, nothing per frame.
  EXPECT_EQ(b.flip_summary.count, a.flip_summary.count);
  EXPECT_EQ(b.flip_summary.shortest_ps, lo);
  EXPECT_EQ(b.flip_summary.longest_ps, hi);
  EXPECT_EQ(b.total_cycles, a.total_cycles);
  EXPECT_EQ(b.end.frames, 40u);
  ASSERT_EQ(b.flips.size(), sc::FlipLog::kRecent);
  EXPECT_EQ(b.flips.back().flip_ps, a.flips.back().flip_ps);
  EXPECT_TRUE(b.flip_snapshots.empty());
  EXPECT_TRUE(b.regions.empty());
}

namespace {
// Every counter of a run's end that the cycles depend on, compared field by field.
void expect_same_end(const sc::TimingSnapshot& a, const sc::TimingSnapshot& b, const std::string& what) {
  EXPECT_EQ(a.time_ps, b.time_ps) << what;
  EXPECT_EQ(a.cycles, b.cycles) << what;
  for (int u = 0; u < sc::kUnitCount; ++u) {
    EXPECT_EQ(a.unit[u].busy, b.unit[u].busy) << what << " " << sc::unit_name(u);
    EXPECT_EQ(a.unit[u].blocked, b.unit[u].blocked) << what << " " << sc::unit_name(u);
    EXPECT_EQ(a.unit[u].mem_wait, b.unit[u].mem_wait) << what << " " << sc::unit_name(u);
  }
  EXPECT_EQ(a.mem_busy_cycles, b.mem_busy_cycles) << what;
  EXPECT_EQ(a.row_misses, b.row_misses) << what;
  for (int c = 0; c < sc::kClientCount; ++c) {
    EXPECT_EQ(a.mem_bytes[c], b.mem_bytes[c]) << what << " " << sc::client_name(c);
    EXPECT_EQ(a.mem_row_misses[c], b.mem_row_misses[c]) << what << " " << sc::client_name(c);
  }
  EXPECT_EQ(a.fifo_stalls, b.fifo_stalls) << what;
  EXPECT_EQ(a.host_stall_cycles, b.host_stall_cycles) << what;
}
}  // namespace

// A run nobody reads the regions of leaves out the recorder's draw-order page model (only the
// regions' memory figures come from it when the controller replays requests in its own order):
// every counter is the same as in a run that keeps them, and with request_order off, where the
// controller times requests with those row misses, the model stays on.
TEST(History, RegionMemoryFiguresCostNothingUnlessRead) {
  for (uint32_t request_order : {1u, 0u}) {
    const std::string what = "request_order " + std::to_string(request_order);
    scene::Scene s = test::scene_file("scenes/lights.json");
    s.frames = 2;
    s.state.swap_interval = 0;
    render::RenderOptions keep, lean;
    keep.timing.memory.request_order = lean.timing.memory.request_order = request_order;
    keep.keep_history = true;
    lean.keep_history = false;
    const render::RenderResult a = test::render_as(s, render::Fidelity::Approx, keep);
    const render::RenderResult b = test::render_as(s, render::Fidelity::Approx, lean);
    ASSERT_TRUE(a.timing && b.timing);
    EXPECT_EQ(a.timing->total_cycles, b.timing->total_cycles) << what;
    expect_same_end(a.timing->end, b.timing->end, what);
    EXPECT_EQ(a.frames.back().rgba, b.frames.back().rgba) << what;
    // The kept regions do carry their figures: the draws open rows and take memory cycles.
    uint64_t misses = 0, busy = 0;
    for (const sc::RegionRecord& r : a.timing->regions) {
      if (r.kind != RegionKind::Draw) continue;
      for (int c = 0; c < sc::kClientCount; ++c) misses += r.mem_row_misses[c];
      busy += r.mem_busy_cycles;
    }
    EXPECT_GT(misses, 0u) << what;
    EXPECT_GT(busy, 0u) << what;
  }
}
