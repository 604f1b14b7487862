// Timeline.*: traces/timeline.h, the counter samples kept for the HTML report's timeline.
#include <gtest/gtest.h>

#include <cmath>

#include "rtl_model/sc/work_batch.h"
#include "traces/timeline.h"

namespace rg1::traces {
namespace {

// A snapshot at sample i of a run where T&L is busy `busy_per` of every 10 cycles and the Z unit
// reads 8 bytes per 1000 ps; every counter cumulative, as the chip's are.
sc::TimingSnapshot at(uint64_t i, uint64_t busy_so_far) {
  sc::TimingSnapshot s;
  s.time_ps = s.elapsed_ps = i * 1000;
  s.cycles = i * 10;
  s.unit[sc::kTnl].busy = busy_so_far;
  s.unit[sc::kTnl].starved = i * 10 - busy_so_far;
  s.mem_bytes[sc::kZRead] = i * 8;
  return s;
}

TEST(Timeline, HistoryStaysBoundedAndEvenAndKeepsBothEnds) {
  for (const size_t limit : {size_t{2}, size_t{8}, size_t{400}}) {
    SampleHistory h(limit);
    const uint64_t n = 1000;
    for (uint64_t i = 0; i < n; ++i) h.on_sample(at(i, i * 5));
    h.finish(at(n, n * 5));
    const auto& k = h.samples();
    ASSERT_LE(k.size(), limit + 1) << limit;
    ASSERT_GE(k.size(), std::min<size_t>(limit / 2, 2)) << limit;
    EXPECT_EQ(k.front().time_ps, 0u);
    EXPECT_EQ(k.back().time_ps, n * 1000);
    // Evenly thinned: every gap but the last (to the run's end) is the same.
    for (size_t j = 2; j + 1 < k.size(); ++j)
      EXPECT_EQ(k[j].time_ps - k[j - 1].time_ps, k[1].time_ps - k[0].time_ps) << limit << " at " << j;
  }
}

TEST(Timeline, LaterReadingOfTheSameMomentReplacesTheSample) {
  SampleHistory h(8);
  h.on_sample(at(0, 0));
  h.on_sample(at(1, 5));
  h.on_sample(at(1, 7));  // a vblank sample at the time of a periodic one
  h.finish(at(1, 9));     // the run's end at that time too
  ASSERT_EQ(h.samples().size(), 2u);
  EXPECT_EQ(h.samples().back().unit[sc::kTnl].busy, 9u);
}

TEST(Timeline, RatesOfTheRegistryBetweenSamples) {
  std::vector<sc::TimingSnapshot> s;
  for (uint64_t i = 0; i <= 4; ++i) s.push_back(at(i, i * 5));  // T&L busy 50 %
  const Timeline t = timeline_of(s, {"tnl", "bandwidth"});
  ASSERT_EQ(t.end_ms.size(), 4u);
  EXPECT_DOUBLE_EQ(t.begin_ms, 0.0);
  EXPECT_DOUBLE_EQ(t.end_ms.back(), 4000 * 1e-9);
  ASSERT_EQ(t.tracks.size(), 2u);
  EXPECT_EQ(t.tracks[0].name, "tnl");
  ASSERT_EQ(t.tracks[0].series.size(), 4u);  // busy, starved, blocked, mem_wait
  EXPECT_EQ(t.tracks[0].series[0].key, "busy");
  EXPECT_EQ(t.tracks[0].series[0].unit, "%");
  for (const double v : t.tracks[0].series[0].value) EXPECT_DOUBLE_EQ(v, 50.0);
  for (const double v : t.tracks[0].series[1].value) EXPECT_DOUBLE_EQ(v, 50.0);
  EXPECT_EQ(t.tracks[1].name, "bandwidth MB/s");
  EXPECT_EQ(t.tracks[1].series[sc::kZRead].key, "z_read");
  for (const double v : t.tracks[1].series[sc::kZRead].value) EXPECT_DOUBLE_EQ(v, 8000.0);  // 8 B per ns
  for (const double v : t.tracks[1].series[sc::kZWrite].value) EXPECT_DOUBLE_EQ(v, 0.0);
}

// Thinning keeps the average exact: busy 100 % for the first 300 samples, 0 % after; the share
// over the thinned intervals, weighted by their length, is the whole run's 30 %.
TEST(Timeline, ThinnedIntervalsAverageExactly) {
  SampleHistory h(16);
  uint64_t busy = 0;
  const uint64_t n = 1000;
  for (uint64_t i = 0; i < n; ++i) {
    h.on_sample(at(i, busy));
    busy += i < 300 ? 10 : 0;
  }
  h.finish(at(n, busy));
  const Timeline t = timeline_of(h.samples(), {"tnl"});
  double weighted = 0, prev = t.begin_ms;
  for (size_t j = 0; j < t.end_ms.size(); ++j) {
    weighted += t.tracks[0].series[0].value[j] * (t.end_ms[j] - prev);
    prev = t.end_ms[j];
  }
  EXPECT_NEAR(weighted / (t.end_ms.back() - t.begin_ms), 30.0, 1e-9);
}

TEST(Timeline, JsonRoundsToWhatAChartShows) {
  std::vector<sc::TimingSnapshot> s = {at(0, 0), at(3, 10)};  // 10 of 30 cycles: 33.333... %
  const nlohmann::json j = to_json(timeline_of(s, {"tnl"}));
  EXPECT_EQ(j["tracks"][0]["series"][0]["value"][0].dump(), "33.33");
  EXPECT_EQ(j["end_ms"][0].dump(), "3e-06");
}

}  // namespace
}  // namespace rg1::traces
