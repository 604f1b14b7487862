// A whole run's counters over time, for a view of the run at a glance (the HTML report's
// timeline): the counter samples the trace writers get, kept thinned to a bounded count, and the
// registry's rate tracks (rtl_model/sc/timing_counters.h) computed between them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::traces {

// Keeps at most `limit` samples of a run, evenly thinned: when the store is full every second
// sample goes and from then on only every second one arriving is kept (then every fourth, ...),
// so memory stays bounded however long the run, and the kept samples still cover it from start
// to end. Counters are cumulative, so a rate between two kept samples is the exact average over
// the samples thinned away between them. A sample at the time of the one before replaces it,
// as in the CSV trace.
class SampleHistory final : public sc::TimingObserver {
 public:
  explicit SampleHistory(size_t limit);  // limit >= 2; finish() may add one more
  void on_sample(const sc::TimingSnapshot& s) override;
  // Takes the run's last snapshot, so the last interval ends where the report's totals do.
  void finish(const sc::TimingSnapshot& last);
  const std::vector<sc::TimingSnapshot>& samples() const { return kept_; }

 private:
  size_t limit_;
  size_t stride_ = 1;  // keep every stride_-th new sample
  size_t seen_ = 0;
  std::vector<sc::TimingSnapshot> kept_;
};

struct TimelineSeries {
  std::string key;            // "busy", "z_read": the registry counter's key in its track
  std::string unit;           // "%", "MB/s"
  std::vector<double> value;  // one per interval
};
struct TimelineTrack {
  std::string name;  // the registry's track: "tnl", "memory", "bandwidth MB/s"
  std::vector<TimelineSeries> series;
};
struct Timeline {
  std::vector<double> end_ms;  // each interval's end, simulated ms (the start of the first is the first sample)
  double begin_ms = 0;
  std::vector<TimelineTrack> tracks;
};

// The registry's rate tracks whose names start with one of `select` (traces/trace_files.h's
// rule; empty: all), between consecutive samples, in registry order.
Timeline timeline_of(const std::vector<sc::TimingSnapshot>& samples, const std::vector<std::string>& select = {});

// {"begin_ms", "end_ms": [...], "tracks": [{"name", "series": [{"key", "unit", "value": [...]}]}]},
// values rounded to what a chart shows (0.01 of their unit, time to 1 ns) to keep pages small.
nlohmann::json to_json(const Timeline& t);

}  // namespace rg1::traces
