#include "traces/csv_trace.h"

#include <stdexcept>

#include "rtl_model/sc/timing_counters.h"
#include "traces/trace_files.h"

namespace rg1::traces {

namespace {
bool is_column(const sc::CounterInfo& c) { return c.kind != sc::CounterKind::Rate; }
}  // namespace

CsvTrace::CsvTrace(const std::string& path, const std::vector<std::string>& select) : path_(path), f_(plain_path(path)) {
  if (!f_) throw std::runtime_error("cannot write the CSV trace " + path);
  for (const sc::CounterInfo& c : sc::counter_registry())
    if (is_column(c) && (c.name == "time_ps" || c.name == "cycles" || selected(select, c.name))) cols_.push_back(&c);
  f_ << header() << "\n";
}

std::string CsvTrace::header() const {
  std::string h;
  for (const sc::CounterInfo* c : cols_) h += (h.empty() ? "" : ",") + c->name;
  return h;
}

std::string CsvTrace::row(const sc::TimingSnapshot& s) const {
  std::string r;
  for (const sc::CounterInfo* c : cols_) {
    if (!r.empty()) r.push_back(',');
    r += std::to_string(c->value(s));
  }
  return r;
}

std::string CsvTrace::full_header() {
  std::string h;
  for (const sc::CounterInfo& c : sc::counter_registry())
    if (is_column(c)) h += (h.empty() ? "" : ",") + c.name;
  return h;
}

std::string CsvTrace::full_row(const sc::TimingSnapshot& s) {
  std::string r;
  for (const sc::CounterInfo& c : sc::counter_registry()) {
    if (!is_column(c)) continue;
    if (!r.empty()) r.push_back(',');
    r += std::to_string(c.value(s));
  }
  return r;
}

void CsvTrace::on_sample(const sc::TimingSnapshot& s) {
  if (have_pending_ && s.time_ps > pending_.time_ps) {
    f_ << row(pending_) << "\n";
    ++rows_;
  }
  // A sample at the time of the pending one (a vblank on a periodic sample, the run's end) is
  // the later reading of the same moment and replaces it; an earlier one cannot come.
  if (!have_pending_ || s.time_ps >= pending_.time_ps) pending_ = s;
  have_pending_ = true;
}

void CsvTrace::finish(const sc::TimingSnapshot& last) {
  on_sample(last);
  if (have_pending_) {
    f_ << row(pending_) << "\n";
    ++rows_;
    have_pending_ = false;
  }
  f_.close();
  if (!f_) throw std::runtime_error("error writing the CSV trace " + path_);
  finish_file(path_);
}

}  // namespace rg1::traces
