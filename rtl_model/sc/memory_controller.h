// The SDRAM controller as a shared resource: each client's traffic occupies the memory for its
// transfer and row-opening cycles, in the order requests arrive. Scanout is served first (a
// display must never starve), which shows up as time taken from everyone else.
//
// Two ways to time it (docs/timing.md, "Memory"): the cost model's reservation arithmetic
// (memory_cycles(): words + row_miss_cycles x DramPages misses), or, under use_model(), a
// pin-level controller (the verilated rg1_memctl or its C++ reference) that plays each request's
// bursts cycle by cycle (mem::BurstPlayer). With a model the busy cycles and row misses are the
// controller's counters, and the arithmetic still runs on the same requests as the estimate.
//
// Counting: a request reserves a stretch of the memory's timeline; its bytes are counted as
// that stretch elapses (evenly over it), and its row misses when it starts. So a counter read at
// any moment holds what has moved by then, and no interval shows more than bus_bytes per cycle.
// Under a model the stretch is the controller's time for the request, shared among the request's
// clients by their bytes, and the controller's row misses are shared by the cost model's.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "rtl_model/mem/memctl_if.h"
#include "rtl_model/mem/traffic.h"
#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/dram_pages.h"
#include "rtl_model/sc/ring_deque.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/unit_stats.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

class MemoryController {
  __extension__ typedef unsigned __int128 Wide;  // bytes x ps of a long clear can pass 2^64

 public:
  MemoryController(const MemoryParams& m, uint64_t cycle_ps) : m_(m), cycle_ps_(cycle_ps), pages_(m) {
    for (uint64_t w = 1; w < kSmall; ++w)
      for (uint64_t r = 0; r < kSmall; ++r) small_ps_[w][r] = memory_cycles(m_, {0, r, w}) * cycle_ps_;
  }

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
    retire(now);
    const uint64_t start = free_at_ > now ? free_at_ : now;
    const uint64_t d = charge(t);
    if (queue_.empty()) head_start_ = start;
    queue_.push_back({c, t.bytes, t.row_misses, d});
    free_at_ = start + d;
    return free_at_;
  }
  // Priority traffic completes as if alone; what was queued finishes that much later.
  uint64_t request_first(Client c, const MemTraffic& t) {
    const uint64_t now = now_ps();
    retire(now);
    const uint64_t d = charge(t);
    if (!queue_.empty() && head_start_ < now) {
      // The transfer under way is split at now: its part done so far is counted, the rest
      // moves behind the priority traffic.
      Segment& h = queue_.front();
      const uint64_t done = moved(h, now - head_start_);
      done_bytes_[h.client] += done;
      if (h.misses) done_misses_[h.client] += h.misses;
      h.bytes -= done;
      h.misses = 0;
      h.dur_ps -= now - head_start_;
    }
    head_start_ = now;
    queue_.push_front({c, t.bytes, t.row_misses, d});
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
  // Under a model the controller's busy cycles are fewer than its stretches, so they are counted
  // as the stretches elapse, like the bytes.
  uint64_t busy_ps() const {
    const uint64_t now = now_ps();
    if (model_) return model_busy_now() - busy_at_reset_;
    const uint64_t ahead = free_at_ > now ? free_at_ - now : 0;
    return busy_ps_ > ahead ? busy_ps_ - ahead : 0;
  }
  // Bytes moved for client c by now, and row misses opened by now, since the reset.
  uint64_t bytes(int c) const { return moved_now(c, true) - bytes_at_reset_[c]; }
  uint64_t row_misses(int c) const { return moved_now(c, false) - misses_at_reset_[c]; }
  uint64_t row_misses() const {
    uint64_t n = 0;
    for (int c = 0; c < kClientCount; ++c) n += row_misses(c);
    return n;
  }
  // The cost model's busy time and row misses for the same requests (equal to busy_ps() and
  // row_misses() without a model).
  uint64_t estimate_busy_ps() const { return model_ ? estimate_ps_ : busy_ps(); }
  uint64_t estimate_row_misses() const { return model_ ? estimate_misses_ : row_misses(); }
  // Bytes per picosecond the bus moves at most: what no interval's bandwidth may exceed.
  double peak_bytes_per_ps() const { return static_cast<double>(m_.bus_bytes) / static_cast<double>(cycle_ps_); }
  void reset();

 private:
  struct Segment {
    Client client;
    uint64_t bytes, misses, dur_ps;
    uint64_t busy_ps = 0;  // under a model: the controller's busy time in it (else unused)
  };
  // Bytes of s moved after `elapsed` ps of its stretch: evenly over it, so at most the whole.
  static uint64_t moved(const Segment& s, uint64_t elapsed) {
    if (elapsed >= s.dur_ps) return s.bytes;
    return static_cast<uint64_t>(static_cast<Wide>(s.bytes) * elapsed / s.dur_ps);
  }
  // Counts every segment that ended by `now` and drops it, so the queue stays short.
  void retire(uint64_t now) {
    while (!queue_.empty() && head_start_ + queue_.front().dur_ps <= now) {
      const Segment& s = queue_.front();
      done_bytes_[s.client] += s.bytes;
      done_misses_[s.client] += s.misses;
      done_busy_ps_ += s.busy_ps;
      head_start_ += s.dur_ps;
      queue_.pop_front();
    }
  }
  uint64_t moved_now(int c, bool bytes) const {
    const uint64_t now = now_ps();
    uint64_t v = bytes ? done_bytes_[c] : done_misses_[c];
    uint64_t start = head_start_;
    for (const Segment& s : queue_) {
      if (start > now || (start == now && bytes)) break;
      if (s.client == c) v += bytes ? moved(s, now - start) : s.misses;
      start += s.dur_ps;
    }
    return v;
  }
  uint64_t model_busy_now() const {
    const uint64_t now = now_ps();
    uint64_t v = done_busy_ps_, start = head_start_;
    for (const Segment& s : queue_) {
      if (start >= now) break;
      const uint64_t e = now - start;
      v += e >= s.dur_ps ? s.busy_ps : static_cast<uint64_t>(static_cast<Wide>(s.busy_ps) * e / s.dur_ps);
      start += s.dur_ps;
    }
    return v;
  }
  uint64_t charge(const MemTraffic& t) {
    // With its bus words counted, a request's time does not depend on its bytes: a host word's
    // (one word, at most a row miss or two) is looked up.
    const uint64_t d = t.words - 1 < kSmall - 1 && t.row_misses < kSmall ? small_ps_[t.words][t.row_misses]
                                                                          : memory_cycles(m_, t) * cycle_ps_;
    busy_ps_ += d;
    return d;
  }
  // Plays the bursts of `traffic` (clients with their cost-model traffic) through the model
  // from max(now, where it stopped) and queues their segments; returns the done time.
  struct Share {
    Client client;
    MemTraffic t;
  };
  uint64_t play(const std::vector<mem::Burst>& bursts, const std::vector<Share>& traffic);
  // shares_ = the traffic of `clients` in b; with MemoryParams::request_order their row misses
  // are replayed from b.ranges on the controller's own open rows, now, in the order issued.
  void batch_shares(const std::vector<Client>& clients, const WorkBatch& b);

  MemoryParams m_;
  uint64_t cycle_ps_;
  static constexpr uint64_t kSmall = 4;
  uint64_t small_ps_[kSmall][kSmall] = {};  // [words][row misses]: memory_cycles() x cycle_ps_, words >= 1
  DramPages pages_;  // the banks' open rows in request order (MemoryParams::request_order)
  uint64_t free_at_ = 0, busy_ps_ = 0;
  RingDeque<Segment> queue_;  // reservations not yet over, contiguous from head_start_
  uint64_t head_start_ = 0;
  uint64_t done_bytes_[kClientCount] = {}, done_misses_[kClientCount] = {};
  uint64_t bytes_at_reset_[kClientCount] = {}, misses_at_reset_[kClientCount] = {};

  mem::MemCtlModel* model_ = nullptr;
  uint64_t offset_ = 0;  // chip cycle of the model's cycle 0: the model never steps idle time
  uint64_t estimate_ps_ = 0, estimate_misses_ = 0;
  uint64_t done_busy_ps_ = 0, busy_at_reset_ = 0;
  mem::BurstPlayer player_;  // the data lives in the functional chip; the pins' timing needs none
  std::vector<mem::Burst> scratch_;
  std::vector<Share> shares_;
  std::vector<mem::BurstResult> results_;
};

}  // namespace rg1::sc
