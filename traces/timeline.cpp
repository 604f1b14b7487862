#include "traces/timeline.h"

#include <cmath>
#include <stdexcept>

#include "rtl_model/sc/timing_counters.h"
#include "traces/trace_files.h"

namespace rg1::traces {

SampleHistory::SampleHistory(size_t limit) : limit_(limit) {
  if (limit < 2) throw std::invalid_argument("a sample history needs room for at least 2 samples");
  kept_.reserve(limit);
}

void SampleHistory::on_sample(const sc::TimingSnapshot& s) {
  if (!kept_.empty() && s.time_ps <= kept_.back().time_ps) {
    if (s.time_ps == kept_.back().time_ps) kept_.back() = s;  // the later reading of the same moment
    return;
  }
  if (seen_++ % stride_ != 0) return;
  if (kept_.size() == limit_) {
    // Full: keep samples 0, 2, 4, ... and from now on every second of those arriving.
    size_t w = 0;
    for (size_t r = 0; r < kept_.size(); r += 2) kept_[w++] = kept_[r];
    kept_.resize(w);
    stride_ *= 2;
    seen_ = 1;
  }
  kept_.push_back(s);
}

void SampleHistory::finish(const sc::TimingSnapshot& last) {
  // Kept whatever the stride, so the timeline ends where the report's totals do (one over the
  // limit at most).
  if (!kept_.empty() && last.time_ps == kept_.back().time_ps)
    kept_.back() = last;
  else if (kept_.empty() || last.time_ps > kept_.back().time_ps)
    kept_.push_back(last);
}

Timeline timeline_of(const std::vector<sc::TimingSnapshot>& samples, const std::vector<std::string>& select) {
  Timeline t;
  if (!samples.empty()) t.begin_ms = static_cast<double>(samples.front().time_ps) * 1e-9;
  for (size_t i = 1; i < samples.size(); ++i) t.end_ms.push_back(static_cast<double>(samples[i].time_ps) * 1e-9);
  for (const sc::CounterInfo& c : sc::counter_registry()) {
    if (c.kind != sc::CounterKind::Rate || c.track.empty() || !selected(select, c.track)) continue;
    if (t.tracks.empty() || t.tracks.back().name != c.track) t.tracks.push_back({c.track, {}});
    TimelineSeries s{c.key, c.unit, {}};
    s.value.reserve(t.end_ms.size());
    for (size_t i = 1; i < samples.size(); ++i) s.value.push_back(c.rate(samples[i - 1], samples[i]));
    t.tracks.back().series.push_back(std::move(s));
  }
  return t;
}

namespace {
// To 1/per of the unit; dividing the rounded integer gives the double nearest the decimal, which
// prints short ("45.3", not "45.300000000000004").
double round_to(double v, double per) { return std::round(v * per) / per; }
}  // namespace

nlohmann::json to_json(const Timeline& t) {
  nlohmann::json end = nlohmann::json::array(), tracks = nlohmann::json::array();
  for (const double ms : t.end_ms) end.push_back(round_to(ms, 1e6));
  for (const TimelineTrack& tr : t.tracks) {
    nlohmann::json series = nlohmann::json::array();
    for (const TimelineSeries& s : tr.series) {
      nlohmann::json v = nlohmann::json::array();
      for (const double x : s.value) v.push_back(round_to(x, 100));
      series.push_back({{"key", s.key}, {"unit", s.unit}, {"value", std::move(v)}});
    }
    tracks.push_back({{"name", tr.name}, {"series", std::move(series)}});
  }
  return {{"begin_ms", round_to(t.begin_ms, 1e6)}, {"end_ms", std::move(end)}, {"tracks", std::move(tracks)}};
}

}  // namespace rg1::traces
