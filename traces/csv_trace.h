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
#include <vector>

#include "rtl_model/sc/timing_counters.h"

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::traces {

class CsvTrace final : public sc::TimingObserver {
 public:
  // Throws std::runtime_error if it cannot write. A path ending in ".gz" is written
  // gzip-compressed; `select` keeps the columns whose names start with one of its items (and
  // always time_ps and cycles).
  explicit CsvTrace(const std::string& path, const std::vector<std::string>& select = {});
  void on_sample(const sc::TimingSnapshot& s) override;
  // Takes the last sample and flushes; throws std::runtime_error on a write error.
  void finish(const sc::TimingSnapshot& last);
  uint64_t rows() const { return rows_; }

  std::string header() const;
  std::string row(const sc::TimingSnapshot& s) const;
  // Every column, as the trace writes without a selection.
  static std::string full_header();
  static std::string full_row(const sc::TimingSnapshot& s);

 private:
  std::vector<const sc::CounterInfo*> cols_;
  std::string path_;
  std::ofstream f_;
  uint64_t rows_ = 0;
  bool have_pending_ = false;
  sc::TimingSnapshot pending_;  // held back until a later sample shows it is not replaced
};

}  // namespace rg1::traces
