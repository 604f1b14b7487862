#include "rtl_model/sc/vcd_trace.h"

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace rg1::sc {

namespace {
constexpr const char kSuffix[] = ".vcd";
constexpr size_t kSuffixLen = sizeof kSuffix - 1;
}  // namespace

VcdTrace::VcdTrace(sc_core::sc_module_name name, const std::string& path, uint64_t cycle_ps,
                   std::function<void(VcdProbe&)> probe)
    : sc_core::sc_module(name), cycle_ps_(cycle_ps), probe_(std::move(probe)) {
  if (path.size() <= kSuffixLen || path.compare(path.size() - kSuffixLen, kSuffixLen, kSuffix) != 0)
    throw std::invalid_argument("--vcd needs a file name ending in .vcd (SystemC appends it), not '" + path + "'");
  // SystemC opens the file only when the simulation starts and reports a failure from inside
  // it; find out here instead, with a message that names the file.
  if (std::FILE* f = std::fopen(path.c_str(), "w")) {
    std::fclose(f);
  } else {
    throw std::runtime_error("cannot write the VCD file '" + path + "'");
  }
  tf_ = sc_core::sc_create_vcd_trace_file(path.substr(0, path.size() - kSuffixLen).c_str());
  tf_->set_time_unit(1, sc_core::SC_PS);
  for (int u = 0; u < kUnitCount; ++u) sc_core::sc_trace(tf_, now_.state[u], std::string(unit_name(u)) + "_state");
  for (int f = 0; f < kFifoCount; ++f) sc_core::sc_trace(tf_, now_.fifo[f], std::string(fifo_name(f)) + "_fifo");
  sc_core::sc_trace(tf_, mem_busy_, "mem_busy");
  SC_THREAD(run);
}

VcdTrace::~VcdTrace() {
  if (tf_) sc_core::sc_close_vcd_trace_file(tf_);
}

void VcdTrace::run() {
  for (;;) {
    probe_(now_);
    mem_busy_ = now_.mem_busy_ps != last_busy_ps_;
    last_busy_ps_ = now_.mem_busy_ps;
    wait(sc_core::sc_time::from_value(cycle_ps_));
  }
}

}  // namespace rg1::sc
