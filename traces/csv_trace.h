// The counter samples of an approx run as CSV, one row per sample (every N cycles and at every
// vertical blank), for pandas or a spreadsheet. The columns are the registry's cumulative and
// level counters (rtl_model/sc/timing_counters.h) in its order. Cumulative counters are since
// the counter reset, exactly as the registers hold them, so any interval is a difference of two
// rows; time increases strictly from row to row (a sample at the time of the one before replaces
// it) and the last row is the run's end, equal to the report's totals.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::traces {

class CsvTrace final : public sc::TimingObserver {
 public:
  explicit CsvTrace(const std::string& path);  // throws std::runtime_error if it cannot write
  void on_sample(const sc::TimingSnapshot& s) override;
  // Takes the last sample and flushes; throws std::runtime_error on a write error.
  void finish(const sc::TimingSnapshot& last);
  uint64_t rows() const { return rows_; }

  static std::string header();
  static std::string row(const sc::TimingSnapshot& s);

 private:
  std::string path_;
  std::ofstream f_;
  uint64_t rows_ = 0;
  bool have_pending_ = false;
  sc::TimingSnapshot pending_;  // held back until a later sample shows it is not replaced
};

}  // namespace rg1::traces
