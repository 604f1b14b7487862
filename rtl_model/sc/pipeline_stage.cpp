#include "rtl_model/sc/pipeline_stage.h"

#include <utility>

namespace rg1::sc {

using sc_core::sc_time;

PipelineStage::PipelineStage(sc_core::sc_module_name name, Unit unit, uint64_t cycle_ps, BatchFifo& in, BatchFifo* out,
                             MemoryController& mem, std::vector<Client> clients, BatchSink* sink,
                             RegionLedger& regions)
    : sc_core::sc_module(name), unit_(unit), cycle_ps_(cycle_ps), in_(in), out_(out), mem_(mem),
      clients_(std::move(clients)), sink_(sink), regions_(regions) {
  SC_THREAD(run);
}

void PipelineStage::run() {
  for (;;) {
    stats_.enter(kStarved);
    WorkBatch b = in_.get();
    stats_.enter(kBusy);
    const uint64_t start = now_ps();
    const uint64_t compute_end = start + b.cycles[unit_] * cycle_ps_;
    const uint64_t mem_end = mem_.request_batch(clients_, b);
    if (mem_end > compute_end) {
      // The unit's own work is done at compute_end; memory is not. Nothing else happens at
      // compute_end, so unless a wave trace samples the state there, the thread sleeps through it.
      if (compute_end > start && wake_at_compute_end_) {
        wait(sc_time::from_value(compute_end - start));
        stats_.enter(kMemWait);
        wait(sc_time::from_value(mem_end - compute_end));
      } else {
        stats_.enter_at(kMemWait, compute_end);
        wait(sc_time::from_value(mem_end - start));
      }
      regions_.at(b.region).unit[unit_].mem_wait += (mem_end - compute_end) / cycle_ps_;
    } else if (compute_end > start) {
      wait(sc_time::from_value(compute_end - start));
    }
    if (out_) {
      if (out_->full()) {
        stats_.enter(kBlocked);
        const uint64_t held = now_ps();
        const uint32_t region = b.region;
        out_->put(std::move(b));
        regions_.at(region).unit[unit_].blocked += (now_ps() - held) / cycle_ps_;
      } else {
        out_->put(std::move(b));
      }
    } else if (sink_) {
      sink_->batch_done(b);
    }
  }
}

}  // namespace rg1::sc
