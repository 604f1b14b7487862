// What the approx chip remembers of its flips (docs/robustness.md, "Memory over frames"): how
// many there were (the FRAMES counter and each record's frame number), the shortest and longest
// frame, and the records themselves with every counter at each flip. A report that lists every
// frame asks for the whole history (keep_all); otherwise the log holds the last kRecent records
// and no snapshots, so its memory stays flat over any number of frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::sc {

// The whole run's flips in three numbers, whatever the log kept.
struct FlipSummary {
  uint32_t count = 0;
  // Frame time: from the previous flip (the first frame: from time 0) to this one, picoseconds;
  // both 0 before the first flip.
  uint64_t shortest_ps = 0, longest_ps = 0;
};

class FlipLog {
 public:
  // Records held without keep_all: enough for a reader to see the last frames (a test, a
  // debugger), small enough to be noise (32 bytes each).
  static constexpr size_t kRecent = 16;

  // Before the first flip: with keep_all every record and every snapshot is held.
  void keep_all(bool on) { keep_all_ = on; }
  bool keeps_all() const { return keep_all_; }

  // The number the next flip gets (0-based), which is also the flips so far.
  uint32_t count() const { return summary_.count; }

  void add(const FlipRecord& f, const TimingSnapshot* at_flip) {
    const uint64_t frame_ps = f.flip_ps - last_flip_ps_;
    if (summary_.count == 0 || frame_ps < summary_.shortest_ps) summary_.shortest_ps = frame_ps;
    if (summary_.count == 0 || frame_ps > summary_.longest_ps) summary_.longest_ps = frame_ps;
    last_flip_ps_ = f.flip_ps;
    ++summary_.count;
    records_.push_back(f);
    if (keep_all_) {
      if (at_flip) snapshots_.push_back(*at_flip);
    } else if (records_.size() > kRecent) {
      records_.pop_front();
    }
  }

  const FlipSummary& summary() const { return summary_; }
  // Oldest first: every flip with keep_all, else the last kRecent.
  const std::deque<FlipRecord>& records() const { return records_; }
  // Every counter at each flip, in flip order; empty without keep_all (per-frame figures are
  // differences of consecutive snapshots, so a partial window would misstate its first frame).
  const std::deque<TimingSnapshot>& snapshots() const { return snapshots_; }

 private:
  bool keep_all_ = false;
  FlipSummary summary_;
  uint64_t last_flip_ps_ = 0;
  std::deque<FlipRecord> records_;
  std::deque<TimingSnapshot> snapshots_;
};

}  // namespace rg1::sc
