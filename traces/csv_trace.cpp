#include "traces/csv_trace.h"

#include <stdexcept>

#include "rtl_model/sc/work_batch.h"

namespace rg1::traces {

CsvTrace::CsvTrace(const std::string& path) : path_(path), f_(path) {
  if (!f_) throw std::runtime_error("cannot write the CSV trace " + path);
  f_ << header() << "\n";
}

std::string CsvTrace::header() {
  std::string h = "time_ps,cycles";
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const std::string n = sc::unit_name(u);
    h += "," + n + "_busy," + n + "_starved," + n + "_blocked";
  }
  for (int q = 0; q < sc::kFifoCount; ++q) h += std::string(",fifo_") + sc::fifo_name(q) + "_level";
  h += ",mem_busy,row_misses";
  for (int c = 0; c < sc::kClientCount; ++c) h += std::string(",bytes_") + sc::client_name(c);
  h += ",vsyncs,frames,vsync_waits,vsync_wait_cycles,fifo_stalls,host_stall_cycles";
  return h;
}

std::string CsvTrace::row(const sc::TimingSnapshot& s) {
  std::string r = std::to_string(s.time_ps) + "," + std::to_string(s.cycles);
  for (const sc::UnitTimes& u : s.unit)
    r += "," + std::to_string(u.busy) + "," + std::to_string(u.starved) + "," + std::to_string(u.blocked);
  for (const sc::FifoLevels& q : s.fifo) r += "," + std::to_string(q.level);
  r += "," + std::to_string(s.mem_busy_cycles) + "," + std::to_string(s.row_misses);
  for (uint64_t b : s.mem_bytes) r += "," + std::to_string(b);
  r += "," + std::to_string(s.vsyncs) + "," + std::to_string(s.frames) + "," + std::to_string(s.vsync_waits) + "," +
       std::to_string(s.vsync_wait_cycles) + "," + std::to_string(s.fifo_stalls) + "," + std::to_string(s.host_stall_cycles);
  return r;
}

void CsvTrace::on_sample(const sc::TimingSnapshot& s) {
  if (s.time_ps == last_ps_) return;  // a vblank sample that fell on a periodic one
  last_ps_ = s.time_ps;
  f_ << row(s) << "\n";
  ++rows_;
}

void CsvTrace::finish(const sc::TimingSnapshot& last) {
  on_sample(last);
  f_.flush();
  if (!f_) throw std::runtime_error("error writing the CSV trace " + path_);
}

}  // namespace rg1::traces
