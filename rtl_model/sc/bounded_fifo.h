// A bounded FIFO between two threads: a full FIFO blocks the writer, an empty one the reader,
// which is how back-pressure travels up the pipeline. It keeps its occupancy over time (max
// and time-weighted average) for the counters.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <systemc>

#include "rtl_model/sc/unit_stats.h"

namespace rg1::sc {

class FifoOccupancy {
 public:
  void change(uint32_t level) {
    const uint64_t now = now_ps();
    area_ += uint64_t{level_} * (now - last_);
    last_ = now;
    level_ = level;
    if (level > max_) max_ = level;
    if (level > window_max_) window_max_ = level;
  }
  uint32_t level() const { return level_; }
  uint32_t max() const { return max_; }
  // The highest level since restart_window(): the sampler's interval maximum.
  uint32_t window_max() const { return window_max_; }
  void restart_window() { window_max_ = level_; }
  // Entries times picoseconds since the reset, for averages over any interval.
  uint64_t area() const { return area_ + uint64_t{level_} * (now_ps() - last_); }
  double average() const {
    const uint64_t span = now_ps() - reset_at_;
    return span == 0 ? level_ : static_cast<double>(area()) / static_cast<double>(span);
  }
  void reset() {
    area_ = 0;
    last_ = reset_at_ = now_ps();
    max_ = window_max_ = level_;
  }

 private:
  uint32_t level_ = 0, max_ = 0, window_max_ = 0;
  uint64_t area_ = 0, last_ = 0, reset_at_ = 0;
};

template <typename T>
class BoundedFifo {
 public:
  explicit BoundedFifo(uint32_t capacity) : buf_(capacity) {}

  uint32_t capacity() const { return static_cast<uint32_t>(buf_.size()); }
  uint32_t size() const { return count_; }
  uint32_t free() const { return capacity() - count_; }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == capacity(); }

  // Blocking ends, for the threads on either side. Entries move in and out: a work batch's
  // vectors (ranges, bursts) pass down the pipeline without a copy.
  void put(T v) {
    while (full()) wait_read();
    push(std::move(v));
  }
  T get() {
    while (empty()) wait_written();
    return pop();
  }
  // Waits for the next push (pop) from the calling thread. The FIFO counts its waiters: an
  // immediate notification nobody waits for changes nothing (these events are never notified
  // late), so push and pop notify only when someone waits. One notification wakes every thread
  // waiting then, so the count restarts there: the pushes after it, before the woken thread
  // runs (the host posts a quantum's writes in a row), find nobody waiting and notify nothing.
  void wait_written() {
    ++written_waiters_;
    sc_core::wait(written_);
  }
  void wait_read() {
    ++read_waiters_;
    sc_core::wait(read_);
  }
  // wait_read(), or until `other` fires. Woken by `other`, the count stays up, so the next pop
  // notifies nobody: an immediate notification without a waiter changes nothing.
  void wait_read_or(const sc_core::sc_event& other) {
    ++read_waiters_;
    sc_core::wait(read_ | other);
  }

  // Non-blocking ends, for callers that checked first.
  void push(T v) {
    const uint32_t at = head_ + count_;
    buf_[at >= capacity() ? at - capacity() : at] = std::move(v);
    ++count_;
    occ_.change(count_);
    if (written_waiters_) {
      written_waiters_ = 0;
      written_.notify();
    }
  }
  T pop() {
    T v = std::move(buf_[head_]);
    head_ = head_ + 1 == capacity() ? 0 : head_ + 1;
    --count_;
    occ_.change(count_);
    if (read_waiters_) {
      read_waiters_ = 0;
      read_.notify();
    }
    return v;
  }
  const T& front() const { return buf_[head_]; }

  FifoOccupancy& occupancy() { return occ_; }
  const FifoOccupancy& occupancy() const { return occ_; }

 private:
  std::vector<T> buf_;
  uint32_t head_ = 0, count_ = 0;
  FifoOccupancy occ_;
  sc_core::sc_event written_, read_;
  uint32_t written_waiters_ = 0, read_waiters_ = 0;
};

}  // namespace rg1::sc
