// A Chrome/Perfetto JSON trace of an approx run, written as the run goes: a counter track per
// unit (busy / starved / blocked, percent of each sampling interval), one per FIFO (average
// occupancy), memory utilisation and bandwidth per client, and spans per frame, per draw and
// per SWAP's wait for its flip. Opens in ui.perfetto.dev and chrome://tracing.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::traces {

class ChromeTrace final : public sc::TimingObserver {
 public:
  // Throws std::runtime_error when the file cannot be written.
  ChromeTrace(const std::string& path, const std::string& process_name);
  ~ChromeTrace() override;
  ChromeTrace(const ChromeTrace&) = delete;
  ChromeTrace& operator=(const ChromeTrace&) = delete;

  void on_sample(const sc::TimingSnapshot& s) override;
  void on_draw(uint32_t draw, uint64_t begin_ps, uint64_t end_ps) override;
  void on_flip(const sc::FlipRecord& f) override;

  // Takes the last sample and closes the JSON; throws std::runtime_error on a write error.
  void finish(const sc::TimingSnapshot& last);
  uint64_t events() const { return events_; }

 private:
  void begin_event();
  void counter(const char* name, uint64_t ts_ps, const char* const* keys, const double* values, int n);
  void span(const std::string& name, const char* cat, int tid, uint64_t begin_ps, uint64_t end_ps);
  void thread_name(int tid, const char* name);

  std::string path_;
  std::ofstream f_;
  uint64_t events_ = 0;
  bool have_prev_ = false, finished_ = false;
  sc::TimingSnapshot prev_;
  uint64_t last_flip_ps_ = 0;
  std::string line_;  // reused for every counter event
};

}  // namespace rg1::traces
