// Statistics per region: each draw, clear, AA resolve and swap the command processor executes is
// a region with its span (from the command processor taking it to its last batch leaving colour
// write, or for a swap to its flip) and what it cost. Busy cycles, bytes and row misses come from
// the region's own batches; blocked and memory-wait cycles are measured on those batches by the
// unit holding them; "starved" is the rest of the span, so a unit's four states add up to the
// span (the unit may spend that rest on another region's batches: regions overlap in the pipe).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "rg1/regs.h"
#include "rtl_model/sc/timing_snapshot.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

enum class RegionKind : uint8_t { Draw, Clear, Resolve, Swap, kCount };
inline const char* region_kind_name(RegionKind k) {
  static const char* const n[] = {"draw", "clear", "resolve", "swap"};
  return n[static_cast<int>(k)];
}

struct RegionRecord {
  RegionKind kind = RegionKind::Draw;
  uint32_t index = 0;  // 1-based among regions of its kind (a draw's number)
  uint32_t frame = 0;  // 0-based: SWAPs the command processor had executed before it
  uint64_t begin_ps = 0, end_ps = 0;
  uint64_t cycles = 0;  // core cycles of its span
  bool done = false;
  UnitTimes unit[kUnitCount];  // cycles
  uint64_t mem_bytes[kClientCount] = {};
  // Row misses of the region's own traffic in draw order and the memory cycles it takes: counted
  // in a run whose regions somebody reads (ApproxChip::start_of_simulation), else 0.
  uint64_t mem_row_misses[kClientCount] = {};
  uint64_t mem_busy_cycles = 0;
  std::array<uint32_t, regs::COUNTER_COUNT> work{};  // the command processor's work counters it added

  std::string label() const { return std::string(region_kind_name(kind)) + " " + std::to_string(index); }
};

// The regions in flight and, when a report lists them (keep_all), every region the run had.
// Without keep_all, closed regions leave from the front as new ones open, so the ledger holds
// only what is still in the pipe (a few draws, one pending flip) however long the run.
// Ids are the regions' positions in the run (0-based, never reused).
class RegionLedger {
 public:
  // Before the first region.
  void keep_all(bool on) { keep_all_ = on; }
  bool keeps_all() const { return keep_all_; }

  uint32_t open(RegionKind k, uint32_t frame, uint64_t begin_ps) {
    // Pruned here rather than in close(): the record close() returns stays valid for the
    // observers it is handed to (a deque keeps references to the elements it does not erase).
    if (!keep_all_) {
      while (!r_.empty() && r_.front().done) {
        r_.pop_front();
        ++first_id_;
      }
    }
    RegionRecord r;
    r.kind = k;
    r.index = ++count_[static_cast<int>(k)];
    r.frame = frame;
    r.begin_ps = begin_ps;
    r_.push_back(r);
    return first_id_ + static_cast<uint32_t>(r_.size() - 1);
  }
  RegionRecord& at(uint32_t id) { return r_[id - first_id_]; }
  // Oldest first: every region with keep_all, else those from the oldest still open on.
  const std::deque<RegionRecord>& held() const { return r_; }
  // Adds a batch's own cost (busy cycles, traffic) to its region.
  void charge(const WorkBatch& b, uint64_t mem_cycles) {
    RegionRecord& r = at(b.region);
    for (int u = kFirstStage; u < kUnitCount; ++u) r.unit[u].busy += b.cycles[u];  // the CP's is measured
    for (int c = 0; c < kClientCount; ++c) {
      r.mem_bytes[c] += b.mem[c].bytes;
      r.mem_row_misses[c] += b.mem[c].row_misses;
    }
    r.mem_busy_cycles += mem_cycles;
  }
  // Closes a region at `end_ps`: starved is what its span leaves after the other states.
  RegionRecord& close(uint32_t id, uint64_t end_ps, uint64_t cycle_ps) {
    RegionRecord& r = at(id);
    r.end_ps = end_ps;
    r.done = true;
    const uint64_t span = (end_ps - r.begin_ps) / cycle_ps;
    r.cycles = span;
    for (UnitTimes& u : r.unit) {
      const uint64_t used = u.busy + u.blocked + u.mem_wait;
      u.starved = span > used ? span - used : 0;
    }
    return r;
  }

 private:
  bool keep_all_ = false;
  std::deque<RegionRecord> r_;
  uint32_t first_id_ = 0;  // the id of r_.front()
  uint32_t count_[static_cast<int>(RegionKind::kCount)] = {};
};

}  // namespace rg1::sc
