// A Chrome/Perfetto JSON trace of an approx run, written as the run goes: one counter track per
// registry track (rtl_model/sc/timing_counters.h: per unit busy / starved / blocked / memory
// wait, per FIFO the interval's average and maximum and the run's high-water mark, memory busy,
// bandwidth per client), and slices per frame, draw, clear, resolve, swap and vsync wait. Slices
// of one kind that overlap in time (a draw still in colour write while the next is in T&L) go
// on separate lanes ("draws", "draws 2", ...), so every thread's slices nest. Opens in
// ui.perfetto.dev and chrome://tracing.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtl_model/sc/timing_counters.h"
#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::traces {

class ChromeTrace final : public sc::TimingObserver {
 public:
  // Throws std::runtime_error when the file cannot be written. A path ending in ".gz" is
  // written gzip-compressed; `select` keeps the counter tracks whose names start with one of
  // its items (traces/trace_files.h; empty: all). Slices are always written.
  ChromeTrace(const std::string& path, const std::string& process_name, const std::vector<std::string>& select = {});
  ~ChromeTrace() override;
  ChromeTrace(const ChromeTrace&) = delete;
  ChromeTrace& operator=(const ChromeTrace&) = delete;

  void on_sample(const sc::TimingSnapshot& s) override;
  void on_region(const sc::RegionRecord& r) override;
  void on_flip(const sc::FlipRecord& f) override;

  // Takes the last sample and closes the JSON; throws std::runtime_error on a write error.
  void finish(const sc::TimingSnapshot& last);
  uint64_t events() const { return events_; }

 private:
  struct Track {
    std::string name;
    std::vector<const sc::CounterInfo*> series;
    std::vector<const char*> keys;
  };
  // Slices of one family (draws, clears, ...) on as many lanes as their overlap needs.
  struct Family {
    std::string name;
    int first_tid;
    std::vector<uint64_t> lane_end_ps;
  };
  void begin_event();
  void counter(const Track& t, uint64_t ts_ps, const sc::TimingSnapshot& a, const sc::TimingSnapshot& b);
  void span(const std::string& name, const char* cat, Family& fam, uint64_t begin_ps, uint64_t end_ps,
            const nlohmann::json& args = {});
  void thread_name(int tid, const std::string& name);

  std::string path_;
  std::ofstream f_;
  uint64_t events_ = 0;
  bool have_prev_ = false, finished_ = false;
  sc::TimingSnapshot prev_;
  uint64_t last_flip_ps_ = 0;
  std::vector<Track> tracks_;
  Family frames_{"frames", 1, {}}, draws_{"draws", 100, {}}, clears_{"clears and resolves", 200, {}},
      swaps_{"swaps", 300, {}}, waits_{"vsync waits", 400, {}};
  std::string line_;  // reused for every counter event
};

}  // namespace rg1::traces
