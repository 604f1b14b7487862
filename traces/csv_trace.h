// The counter samples of an approx run as CSV, one row per sample (every N cycles and at every
// vertical blank), for pandas or a spreadsheet. Counters are cumulative since the counter reset,
// exactly as the registers hold them, so any interval is a difference of two rows.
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
  uint64_t last_ps_ = UINT64_MAX;
};

}  // namespace rg1::traces
