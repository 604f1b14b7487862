// The SDRAM controller as a shared resource: each client's traffic occupies the memory for its
// transfer and row-opening cycles, in the order requests arrive. Scanout is served first (a
// display must never starve), which shows up as time taken from everyone else.
#pragma once

#include <cstdint>

#include <systemc>

#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

class MemoryController {
 public:
  MemoryController(const MemoryParams& m, uint64_t cycle_ps) : m_(m), cycle_ps_(cycle_ps) {}

  // Queues traffic issued now behind what the memory already has; returns the absolute time
  // (ps) at which it is done.
  uint64_t request(Client c, const MemTraffic& t) {
    if (t.bytes == 0 && t.row_misses == 0) return now_ps();
    const uint64_t now = now_ps();
    const uint64_t start = free_at_ > now ? free_at_ : now;
    free_at_ = start + charge(c, t);
    return free_at_;
  }
  // Priority traffic completes as if alone; what was queued finishes that much later.
  uint64_t request_first(Client c, const MemTraffic& t) {
    const uint64_t now = now_ps();
    const uint64_t d = charge(c, t);
    free_at_ = (free_at_ > now ? free_at_ : now) + d;
    return now + d;
  }

  // Reservations are contiguous from the last idle moment to free_at_, so the part not yet
  // elapsed is exactly what lies beyond now.
  uint64_t busy_ps() const {
    const uint64_t now = now_ps();
    return busy_ps_ - (free_at_ > now ? free_at_ - now : 0);
  }
  uint64_t bytes(int c) const { return bytes_[c]; }
  uint64_t row_misses() const { return misses_; }
  void reset() {
    const uint64_t now = now_ps();
    busy_ps_ = free_at_ > now ? free_at_ - now : 0;
    misses_ = 0;
    for (uint64_t& b : bytes_) b = 0;
  }

 private:
  uint64_t charge(Client c, const MemTraffic& t) {
    const uint64_t d = memory_cycles(m_, t) * cycle_ps_;
    busy_ps_ += d;
    bytes_[c] += t.bytes;
    misses_ += t.row_misses;
    return d;
  }

  MemoryParams m_;
  uint64_t cycle_ps_;
  uint64_t free_at_ = 0, busy_ps_ = 0, misses_ = 0;
  uint64_t bytes_[kClientCount] = {};
};

}  // namespace rg1::sc
