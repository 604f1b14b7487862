// A VCD waveform of the approx chip for GTKWave (docs/timing.md "VCD"), written through
// sc_trace: every unit's state, every FIFO's level and whether the memory was busy, sampled once
// per core cycle. Built only when asked for (ApproxChip::record_vcd), so a run without it pays
// nothing; with it, one wake-up per simulated cycle.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <systemc>

#include "rtl_model/sc/timing_snapshot.h"
#include "rtl_model/sc/unit_stats.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

// What the chip is doing now: the values the VCD shows.
struct VcdProbe {
  unsigned state[kUnitCount] = {};  // UnitState: 0 starved, 1 busy, 2 blocked
  unsigned fifo[kFifoCount] = {};   // entries, FIFO order of timing_snapshot.h
  uint64_t mem_busy_ps = 0;         // MemoryController::busy_ps(): grows while memory works
};

class VcdTrace : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(VcdTrace);
  // `path` must end in ".vcd" (SystemC appends it). Throws std::invalid_argument for another
  // name and std::runtime_error, naming the path, when it cannot be written.
  VcdTrace(sc_core::sc_module_name name, const std::string& path, uint64_t cycle_ps,
           std::function<void(VcdProbe&)> probe);
  ~VcdTrace() override;
  VcdTrace(const VcdTrace&) = delete;
  VcdTrace& operator=(const VcdTrace&) = delete;

 private:
  void run();

  uint64_t cycle_ps_;
  std::function<void(VcdProbe&)> probe_;
  sc_core::sc_trace_file* tf_ = nullptr;
  VcdProbe now_;
  uint64_t last_busy_ps_ = 0;
  bool mem_busy_ = false;  // the memory worked during the cycle that ends at this sample
};

}  // namespace rg1::sc
