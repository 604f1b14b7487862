// One pipeline unit (T&L, setup, interpolator, Z unit, colour write) as a thread: take a batch,
// spend the batch's cycles for this unit and wait for this unit's memory traffic, pass it on.
// One wait per batch, never per pixel (docs/timing.md).
#pragma once

#include <vector>

#include <systemc>

#include "rtl_model/sc/bounded_fifo.h"
#include "rtl_model/sc/memory_controller.h"
#include "rtl_model/sc/region_stats.h"
#include "rtl_model/sc/unit_stats.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

using BatchFifo = BoundedFifo<WorkBatch>;

// Told when a batch leaves the last unit.
class BatchSink {
 public:
  virtual ~BatchSink() = default;
  virtual void batch_done(const WorkBatch& b) = 0;
};

class PipelineStage : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(PipelineStage);
  PipelineStage(sc_core::sc_module_name name, Unit unit, uint64_t cycle_ps, BatchFifo& in, BatchFifo* out,
                MemoryController& mem, std::vector<Client> clients, BatchSink* sink, RegionLedger& regions);

  const UnitStats& stats() const { return stats_; }
  UnitStats& stats() { return stats_; }
  bool has_work() const { return stats_.state() != kStarved || !in_.empty(); }
  // Whether the thread wakes when its compute ends and memory has not: only a wave trace, which
  // samples every unit's state each cycle in an order of its own, can tell (UnitStats::enter_at).
  void wake_at_compute_end(bool on) { wake_at_compute_end_ = on; }

 private:
  void run();

  Unit unit_;
  uint64_t cycle_ps_;
  BatchFifo& in_;
  BatchFifo* out_;
  MemoryController& mem_;
  std::vector<Client> clients_;
  BatchSink* sink_;
  RegionLedger& regions_;
  UnitStats stats_;
  bool wake_at_compute_end_ = false;
};

}  // namespace rg1::sc
