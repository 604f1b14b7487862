// The command processor's thread: pops the command FIFO, executes each entry on the functional
// command processor (so memory holds the exact result at once) and turns the work into batches
// for the pipeline, charging its own decode time. SWAP and FENCE wait for the pipeline to drain;
// SWAP then waits for its vblank and flips, holding later commands until it has.
#pragma once

#include <cstdint>

#include <systemc>

#include "rtl_model/sc/chip_state.h"
#include "rtl_model/sc/unit_stats.h"
#include "rtl_model/sc/work_recorder.h"

namespace rg1::sc {

class CommandUnit : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(CommandUnit);
  CommandUnit(sc_core::sc_module_name name, ChipState& st);

  const UnitStats& stats() const { return stats_; }
  UnitStats& stats() { return stats_; }
  WorkRecorder& recorder() { return recorder_; }
  const WorkRecorder& recorder() const { return recorder_; }

 private:
  void run();
  void execute(const chip::Command& c);
  void swap(const chip::Command& c);
  void buffer_count(const chip::Command& c);
  void fence(const chip::Command& c);
  void issue(WorkBatch b, uint32_t region);
  // The command processor's own state times, to credit a region with what it spent on it.
  struct Mark {
    uint64_t ps[kStateCount];
  };
  Mark mark() const;
  void credit(uint32_t region, const Mark& from);
  void add_work(uint32_t region, const core::Counters& before);
  void drain();
  void flush();  // waits out the decode cycles charged so far
  void flipper();  // triple buffering: completes a pending flip at its vblank
  void complete_flip(FlipRecord f, uint32_t region);

  ChipState& st_;
  WorkRecorder recorder_;
  UnitStats stats_;
  uint64_t pending_cycles_ = 0;
  uint32_t draws_ = 0;
  FlipRecord pending_;
  uint32_t pending_target_vsync_ = 0;
  uint32_t pending_region_ = 0;
  sc_core::sc_event flip_requested_, flip_done_;
};

}  // namespace rg1::sc
