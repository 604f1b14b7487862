// What the approx chip's modules share: the functional command processor (the exact result),
// the register decode, the FIFOs between units, the memory controller and the few flags that
// cross unit boundaries (work in flight, pending swaps, the displayed buffer, vsyncs).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <systemc>

#include "rtl_model/chip/command_processor.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/chip/host_if.h"
#include "rtl_model/sc/bounded_fifo.h"
#include "rtl_model/sc/flip_log.h"
#include "rtl_model/sc/memory_controller.h"
#include "rtl_model/sc/pipeline_stage.h"
#include "rtl_model/sc/region_stats.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::sc {

uint64_t cycle_ps_of(const TimingConfig& cfg);
// The SDRAM's clock period: its own clock, or the core's when memory_clock_hz is 0.
uint64_t memory_cycle_ps_of(const TimingConfig& cfg);

struct ChipState {
  ChipState(const TimingConfig& c, const chip::ChipConfig& chip_cfg, chip::ImmediateSource& src);

  uint64_t cycles(uint64_t ps) const { return ps / cycle_ps; }
  sc_core::sc_time time_of_cycles(uint64_t n) const { return sc_core::sc_time::from_value(n * cycle_ps); }
  void raise(uint32_t int_bits) {
    host.raise(int_bits);
    irq_changed.notify();
  }
  // Nothing queued, decoding or in the pipeline: what a memory-aperture read waits for.
  bool quiet() const { return cmd.empty() && cp_idle && in_flight == 0 && !flip_pending; }

  TimingConfig cfg;
  uint64_t cycle_ps;
  chip::CommandProcessor cp;
  chip::HostInterface host;
  BoundedFifo<chip::Command> cmd;
  std::array<std::unique_ptr<BatchFifo>, kStageCount> into;  // into[s] feeds stage kFirstStage + s
  MemoryController mem;

  bool cp_idle = true;
  uint32_t in_flight = 0;       // batches handed to T&L and not yet out of colour write
  sc_core::sc_event drained;    // in_flight reached 0
  sc_core::sc_event cp_idled;   // the command processor found the FIFO empty
  sc_core::sc_event quieted;    // quiet() became true
  sc_core::sc_event irq_changed;
  sc_core::sc_event vblank;

  uint32_t swaps_pending = 0;   // counted at the host write, as on the Voodoo
  uint32_t displayed = 0;       // the colour buffer scanout shows
  bool flip_pending = false;    // triple buffering: a SWAP waits for its vblank while drawing goes on
  uint32_t vsyncs = 0;
  uint32_t scan_line = 0;       // v_active and beyond: vertical blank

  FlipLog flips;          // the count, the frame-time range, recent records (all with keep_history)
  RegionLedger regions;   // per draw, clear, resolve and swap: those in flight (all with keep_history)
  uint32_t swaps_executed = 0;                 // never reset: the frame a command belongs to
  std::function<TimingSnapshot()> snapshot;    // set by the chip
  std::vector<TimingObserver*> observers;

  // Counters that are not a unit's or a FIFO's (all reset by COUNTER_RESET).
  uint64_t reset_ps = 0;
  uint32_t vsyncs_at_reset = 0, flips_at_reset = 0, vsync_waits = 0, tearing_flips = 0;
  uint64_t vsync_wait_ps = 0, host_stall_ps = 0;
};

}  // namespace rg1::sc
