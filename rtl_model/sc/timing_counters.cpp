#include "rtl_model/sc/timing_counters.h"

#include <cmath>

#include "rg1/regs.h"

namespace rg1::sc {

using regs::Counter;

namespace {
constexpr uint32_t at(Counter c) { return static_cast<uint32_t>(c); }
// The register list is laid out unit by unit and client by client in the order of the
// enums here; these keep the two from drifting apart.
static_assert(at(Counter::COLOR_BLOCKED_CYCLES) - at(Counter::CP_BUSY_CYCLES) == 3 * kUnitCount - 1);
static_assert(at(Counter::FIFO_COLOR_AVG) - at(Counter::FIFO_CMD_MAX) == 2 * kFifoCount - 1);
static_assert(at(Counter::MEM_BYTES_HOST) - at(Counter::MEM_BYTES_Z_READ) == kClientCount - 1);
static_assert(at(Counter::HOST_STALL_CYCLES) + 1 == regs::COUNTER_COUNT);
uint32_t wrap(uint64_t v) { return static_cast<uint32_t>(v); }
}  // namespace

bool timing_counter(const TimingSnapshot& s, uint32_t i, uint32_t& v) {
  if (i < at(Counter::CYCLES) || i >= regs::COUNTER_COUNT) return false;
  if (i >= at(Counter::CP_BUSY_CYCLES) && i <= at(Counter::COLOR_BLOCKED_CYCLES)) {
    const uint32_t k = i - at(Counter::CP_BUSY_CYCLES);
    const UnitTimes& u = s.unit[k / 3];
    v = wrap(k % 3 == 0 ? u.busy : k % 3 == 1 ? u.starved : u.blocked);
    return true;
  }
  if (i >= at(Counter::FIFO_CMD_MAX) && i <= at(Counter::FIFO_COLOR_AVG)) {
    const uint32_t k = i - at(Counter::FIFO_CMD_MAX);
    const FifoLevels& f = s.fifo[k / 2];
    v = k % 2 == 0 ? f.max : static_cast<uint32_t>(std::llround(f.average * 256.0));
    return true;
  }
  if (i >= at(Counter::MEM_BYTES_Z_READ) && i <= at(Counter::MEM_BYTES_HOST)) {
    v = wrap(s.mem_bytes[i - at(Counter::MEM_BYTES_Z_READ)]);
    return true;
  }
  switch (static_cast<Counter>(i)) {
    case Counter::CYCLES: v = wrap(s.cycles); break;
    case Counter::MEM_BUSY_CYCLES: v = wrap(s.mem_busy_cycles); break;
    case Counter::MEM_ROW_MISSES: v = wrap(s.row_misses); break;
    case Counter::VSYNC_WAITS: v = s.vsync_waits; break;
    case Counter::VSYNC_WAIT_CYCLES: v = wrap(s.vsync_wait_cycles); break;
    case Counter::TEARING_FLIPS: v = s.tearing_flips; break;
    case Counter::HOST_STALL_CYCLES: v = wrap(s.host_stall_cycles); break;
    default: v = 0; break;
  }
  return true;
}

}  // namespace rg1::sc
