// The SDRAM controller as a shared resource: each client's traffic occupies the memory for its
// transfer and row-opening cycles, in the order requests arrive. Scanout is served first (a
// display must never starve), which shows up as time taken from everyone else.
//
// Counting: a request reserves a stretch of the memory's timeline; its bytes are counted as
// that stretch elapses (evenly over it), and its row misses when it starts. So a counter read at
// any moment holds what has moved by then, and no interval shows more than bus_bytes per cycle.
#pragma once

#include <cstdint>
#include <deque>

#include <systemc>

#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/unit_stats.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

class MemoryController {
  __extension__ typedef unsigned __int128 Wide;  // bytes x ps of a long clear can pass 2^64

 public:
  MemoryController(const MemoryParams& m, uint64_t cycle_ps) : m_(m), cycle_ps_(cycle_ps) {}

  // Queues traffic issued now behind what the memory already has; returns the absolute time
  // (ps) at which it is done.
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

  // Reservations are contiguous from the last idle moment to free_at_, so the part not yet
  // elapsed is exactly what lies beyond now.
  uint64_t busy_ps() const {
    const uint64_t now = now_ps();
    return busy_ps_ - (free_at_ > now ? free_at_ - now : 0);
  }
  // Bytes moved for client c by now, and row misses opened by now, since the reset.
  uint64_t bytes(int c) const { return moved_now(c, true) - bytes_at_reset_[c]; }
  uint64_t row_misses(int c) const { return moved_now(c, false) - misses_at_reset_[c]; }
  uint64_t row_misses() const {
    uint64_t n = 0;
    for (int c = 0; c < kClientCount; ++c) n += row_misses(c);
    return n;
  }
  // Bytes per picosecond the bus moves at most: what no interval's bandwidth may exceed.
  double peak_bytes_per_ps() const { return static_cast<double>(m_.bus_bytes) / static_cast<double>(cycle_ps_); }
  void reset() {
    const uint64_t now = now_ps();
    busy_ps_ = free_at_ > now ? free_at_ - now : 0;
    for (int c = 0; c < kClientCount; ++c) {
      bytes_at_reset_[c] = moved_now(c, true);
      misses_at_reset_[c] = moved_now(c, false);
    }
  }

 private:
  struct Segment {
    Client client;
    uint64_t bytes, misses, dur_ps;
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
  uint64_t charge(const MemTraffic& t) {
    const uint64_t d = memory_cycles(m_, t) * cycle_ps_;
    busy_ps_ += d;
    return d;
  }

  MemoryParams m_;
  uint64_t cycle_ps_;
  uint64_t free_at_ = 0, busy_ps_ = 0;
  std::deque<Segment> queue_;  // reservations not yet over, contiguous from head_start_
  uint64_t head_start_ = 0;
  uint64_t done_bytes_[kClientCount] = {}, done_misses_[kClientCount] = {};
  uint64_t bytes_at_reset_[kClientCount] = {}, misses_at_reset_[kClientCount] = {};
};

}  // namespace rg1::sc
