// Every timing counter of the chip at one moment, since the last counter reset: what the
// counter registers, the report and the trace writers read.
#pragma once

#include <array>
#include <cstdint>

#include "rg1/regs.h"

#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

struct UnitTimes {
  uint64_t busy = 0, starved = 0, blocked = 0, mem_wait = 0;  // cycles (unit_stats.h)
};

struct FifoLevels {
  uint32_t level = 0;
  uint32_t max = 0;         // run-wide high-water mark since the reset
  uint32_t window_max = 0;  // highest level since the sampler's previous sample (the interval's)
  uint32_t capacity = 0;
  uint64_t area_ps = 0;  // entries x picoseconds, for averages over any interval
  double average = 0;    // entries, since the reset
};

// FIFO index 0 is the command FIFO; 1 + s feeds pipeline stage s (kFirstStage + s).
constexpr int kFifoCount = 1 + kStageCount;
inline const char* fifo_name(int f) {
  static const char* const n[kFifoCount] = {"cmd", "tnl", "setup", "raster", "zunit", "color"};
  return n[f];
}

struct TimingSnapshot {
  uint64_t time_ps = 0;     // simulated time now
  uint64_t elapsed_ps = 0;  // simulated time since the counter reset
  uint64_t cycles = 0;   // core cycles since the reset
  UnitTimes unit[kUnitCount];
  FifoLevels fifo[kFifoCount];
  uint64_t mem_busy_cycles = 0, row_misses = 0;
  // The cost model's memory charge for the same requests: equal to the two above in approx, the
  // estimate beside the controller's counters when a pin-level memory model times the run.
  uint64_t mem_busy_estimate_cycles = 0, row_misses_estimate = 0;
  uint64_t mem_bytes[kClientCount] = {};       // moved by now (memory_controller.h)
  uint64_t mem_row_misses[kClientCount] = {};  // rows opened by now, by the client that opened them
  uint32_t vsyncs = 0;
  uint32_t frames = 0;  // flips whose displayed buffer has changed by now
  uint32_t swaps = 0;   // SWAP commands executed by the command processor
  uint32_t vsync_waits = 0, tearing_flips = 0;
  uint64_t vsync_wait_cycles = 0;
  uint32_t fifo_stalls = 0;
  uint64_t host_stall_cycles = 0;
  std::array<uint32_t, regs::COUNTER_COUNT> work{};  // the command processor's work counters
};

// One SWAP: when its work was done, when it flipped, and where scanout was.
struct FlipRecord {
  uint32_t frame = 0;       // 0-based
  uint32_t interval = 0;
  uint64_t ready_ps = 0;    // everything before the SWAP had drawn
  uint64_t flip_ps = 0;     // the displayed buffer changed
  uint32_t vsync = 0;       // VSYNC_COUNT at the flip
  int tear_line = -1;       // interval 0 inside the visible lines: the line scanout was on
};

struct RegionRecord;  // region_stats.h

// Watchers of the timing model (trace writers, frame grabbers). Units never format output;
// they report here.
class TimingObserver {
 public:
  virtual ~TimingObserver() = default;
  virtual void on_sample(const TimingSnapshot&) {}
  // False for an observer that ignores on_sample (a frame grabber): with no observer that wants
  // them, the sampler keeps its schedule (the FIFOs' interval maxima restart at each sample) but
  // takes no snapshot.
  virtual bool wants_samples() const { return true; }
  // A draw, clear, resolve or swap ended (region_stats.h).
  virtual void on_region(const RegionRecord&) {}
  // False for an observer that ignores on_region (a frame grabber): with no observer that wants
  // them and no kept history, nobody reads a region's memory figures, and the run leaves out
  // the draw-order page model behind them (WorkRecorder::count_region_memory).
  virtual bool wants_regions() const { return true; }
  virtual void on_flip(const FlipRecord&) {}
};

}  // namespace rg1::sc
