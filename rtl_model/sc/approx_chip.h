// The approx fidelity's chip: the functional command processor wrapped in SystemC units with
// cost models, bounded FIFOs between them, an SDRAM model and scanout (docs/timing.md). The
// host reaches it through `socket` (TLM-2.0 b_transport with time annotation).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/mem/memctl_if.h"
#include "rtl_model/sc/chip_state.h"
#include "rtl_model/sc/command_unit.h"
#include "rtl_model/sc/host_target.h"
#include "rtl_model/sc/pipeline_stage.h"
#include "rtl_model/sc/sampler.h"
#include "rtl_model/sc/scanout.h"
#include "rtl_model/sc/timed_unit.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/timing_snapshot.h"
#include "rtl_model/sc/vcd_trace.h"

namespace rg1::sc {

class ApproxChip : public sc_core::sc_module, private chip::ImmediateSource, private BatchSink {
 public:
  ApproxChip(sc_core::sc_module_name name, const TimingConfig& cfg, const chip::ChipConfig& chip_cfg = {});

  tlm::tlm_target_socket<>& socket() { return target_.socket; }
  // Observers attach before sc_start.
  void add_observer(TimingObserver* o) { st_.observers.push_back(o); }
  // Ends observation (the run's last snapshot is taken): no sample after this moment.
  void detach_observers() { st_.observers.clear(); }
  // Unit implementations that keep their own time (the verilated RTL) in place of the C++ cores;
  // each one's clock count times its unit's spans instead of the cost model (docs/timing.md).
  // Not owned; before sc_start.
  void use_units(const std::vector<TimedUnit*>& units);
  // A pin-level SDRAM controller (the verilated rg1_memctl or mem::SdramController) that times
  // all memory traffic, played as bursts, in place of the cost model's arithmetic
  // (docs/timing.md, "Memory"). Not owned; nullptr: the arithmetic. Before sc_start.
  void use_memory(mem::MemCtlModel* model);
  // Records unit states, FIFO levels and memory busy into a VCD at `path` (vcd_trace.h). Before
  // sc_start. Throws for a name not ending in .vcd or a file that cannot be written.
  void record_vcd(const std::string& path);

  TimingSnapshot snapshot() const;
  // Cycles the fog unit (beside the Z unit, no stage of its own) was busy so far.
  uint64_t fog_busy_cycles() const { return cp_.recorder().fog_busy(); }
  uint64_t resolve_busy_cycles() const { return cp_.recorder().resolve_busy(); }
  // History for reports that list every frame and region (rg1 render --report, --stats): with
  // it the chip keeps every flip record, every counter at each flip and every region; without
  // it (the default) only the flip count, the frame-time range, the last FlipLog::kRecent flips
  // and the regions still in flight, so memory stays flat over frames. Before sc_start.
  void keep_history(bool on) {
    st_.flips.keep_all(on);
    st_.regions.keep_all(on);
  }
  // Oldest first: every flip with keep_history, else the last FlipLog::kRecent.
  const std::deque<FlipRecord>& flips() const { return st_.flips.records(); }
  const FlipSummary& flip_summary() const { return st_.flips.summary(); }
  // Every counter at each flip, in flip order (per-frame figures are their differences); empty
  // without keep_history.
  const std::deque<TimingSnapshot>& flip_snapshots() const { return st_.flips.snapshots(); }
  // Per draw, clear, resolve and swap, in the order the command processor took them: all with
  // keep_history, else from the oldest still in flight on.
  const std::deque<RegionRecord>& regions() const { return st_.regions.held(); }
  const chip::CommandProcessor& processor() const { return st_.cp; }
  // Every page of video memory mapped now (VideoMemory::map_pages), before a timed run.
  void map_video_memory() { st_.cp.memory().map_pages(); }
  const chip::HostInterface& host() const { return st_.host; }
  const TimingConfig& config() const { return st_.cfg; }
  uint64_t cycle_ps() const { return st_.cycle_ps; }
  // Whether a host read of `addr` returns a function of the chip's state and changes nothing,
  // so reads between two events of the kernel all return one value: true for the registers,
  // not for video memory (its reads wait for the pipeline and take memory time) nor for the
  // counters (the timing ones count time itself).
  static bool read_is_state(uint32_t addr);

  // The interrupt line: irq() is its level, irq_event() fires when a cause is raised.
  bool irq() const { return st_.host.irq(); }
  const sc_core::sc_event& irq_event() const { return st_.irq_changed; }
  // Sleeps the calling thread until the command FIFO next gives up an entry or `other` fires.
  // STATUS.FIFO_FREE rises only then, since the host is the FIFO's only writer.
  void wait_fifo_pop(const sc_core::sc_event& other) { st_.cmd.wait_read_or(other); }
  // Nothing queued, decoding or drawing, and no swap waiting: the end of a run's work.
  bool quiet() const { return st_.quiet(); }
  const sc_core::sc_event& quiet_event() const { return st_.quieted; }

 private:
  uint32_t status() override;
  uint32_t vsync_count() override { return st_.vsyncs; }
  uint32_t fence_done() override { return st_.cp.fence_done(); }
  uint32_t counter(uint32_t index) override;
  void reset_counters() override;
  bool read_memory(uint32_t offset, uint32_t& value) override { return st_.cp.memory().read32(offset, value); }
  void batch_done(const WorkBatch& b) override;
  void start_of_simulation() override;

  ChipState st_;
  HostTarget target_;
  CommandUnit cp_;
  std::array<std::unique_ptr<PipelineStage>, kStageCount> stages_;
  Scanout scanout_;
  Sampler sampler_;
  std::unique_ptr<VcdTrace> vcd_;  // only with record_vcd: an untraced run has none
};

}  // namespace rg1::sc
