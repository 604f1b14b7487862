// The SDRAM controller as a shared resource: each client's traffic occupies the memory for its
// transfer and row-opening cycles, in the order requests arrive. Scanout is served first (a
// display must never starve), which shows up as time taken from everyone else.
//
// Two ways to time it (docs/timing.md, "Memory"): the cost model's reservation arithmetic
// (memory_cycles(): words + row_miss_cycles x DramPages misses), or, under use_model(), a
// pin-level controller (the verilated rg1_memctl or its C++ reference) that plays each request's
// bursts cycle by cycle with mem::drive(). With a model the busy cycles and row misses are the
// controller's counters, and the arithmetic still runs on the same requests as the estimate.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "rtl_model/mem/memctl_if.h"
#include "rtl_model/mem/traffic.h"
#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/unit_stats.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

class MemoryController {
 public:
  MemoryController(const MemoryParams& m, uint64_t cycle_ps) : m_(m), cycle_ps_(cycle_ps) {}

  // The controller configuration that matches `m` (the pin models' parameters).
  static mem::MemCtlConfig controller_config(const MemoryParams& m);
  // Times every following request with `model` (not owned; nullptr: the arithmetic again).
  // Throws std::invalid_argument when its configuration is not controller_config() of the
  // memory parameters: the model's banks and rows must be the ones the bursts were cut for.
  void use_model(mem::MemCtlModel* model);
  bool timed_by_model() const { return model_ != nullptr; }

  // Queues traffic issued now behind what the memory already has; returns the absolute time
  // (ps) at which it is done. Arithmetic only: with a model, use the calls below.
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
  // One contiguous access of a client (host word, scanout line) over bytes [addr, addr + t.bytes):
  // the arithmetic on `t`, or with a model its bursts. `first`: scanout's priority (arithmetic).
  uint64_t request_range(Client c, const MemTraffic& t, uint32_t addr, bool write, bool first = false);
  // A pipeline unit's share of a batch: the traffic of `clients`; with a model, the batch's
  // bursts of those clients' ports in issue order. Returns when the last one is done.
  uint64_t request_batch(const std::vector<Client>& clients, const WorkBatch& b);

  // Reservations are contiguous from the last idle moment to free_at_, so the part not yet
  // elapsed is exactly what lies beyond now.
  uint64_t busy_ps() const {
    const uint64_t now = now_ps();
    const uint64_t ahead = free_at_ > now ? free_at_ - now : 0;
    return busy_ps_ > ahead ? busy_ps_ - ahead : 0;
  }
  uint64_t bytes(int c) const { return bytes_[c]; }
  uint64_t row_misses() const { return model_ ? model_misses_ : misses_; }
  // The cost model's busy time and row misses for the same requests (equal to busy_ps() and
  // row_misses() without a model).
  uint64_t estimate_busy_ps() const { return model_ ? estimate_ps_ : busy_ps(); }
  uint64_t estimate_row_misses() const { return misses_; }
  void reset();

 private:
  uint64_t charge(Client c, const MemTraffic& t) {
    const uint64_t d = memory_cycles(m_, t) * cycle_ps_;
    busy_ps_ += d;
    bytes_[c] += t.bytes;
    misses_ += t.row_misses;
    return d;
  }
  // The arithmetic's charge as an estimate only (a model keeps the time).
  void estimate(Client c, const MemTraffic& t) {
    estimate_ps_ += memory_cycles(m_, t) * cycle_ps_;
    bytes_[c] += t.bytes;
    misses_ += t.row_misses;
  }
  // Plays bursts through the model from max(now, where it stopped); returns the done time.
  uint64_t play(std::vector<mem::Burst>& bursts);

  MemoryParams m_;
  uint64_t cycle_ps_;
  uint64_t free_at_ = 0, busy_ps_ = 0, misses_ = 0;
  uint64_t bytes_[kClientCount] = {};

  mem::MemCtlModel* model_ = nullptr;
  uint64_t offset_ = 0;  // chip cycle of the model's cycle 0: the model never steps idle time
  uint64_t estimate_ps_ = 0, model_misses_ = 0;
  mem::WordArray cells_{0};  // the data lives in the functional chip; the pins' timing needs none
  std::vector<mem::Burst> scratch_;
  std::vector<mem::BurstResult> results_;
};

}  // namespace rg1::sc
