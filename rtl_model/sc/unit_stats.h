// Where a unit's time goes: working (busy), waiting for input (starved), held by the unit after
// it (blocked: a full output FIFO, or for the command processor a drain or a flip) or waiting for
// its own memory traffic after its compute is done (memory wait). Time is accumulated at state changes, so a reading at any moment
// includes the state the unit is in now.
#pragma once

#include <cstdint>

#include <systemc>

namespace rg1::sc {

enum UnitState : uint8_t { kStarved, kBusy, kBlocked, kMemWait, kStateCount };

// The kernel's time, read inline: sc_time_stamp() is the same read behind a call into the
// library, and the timing model asks for the time several times per span and per host write.
inline uint64_t now_ps() { return sc_core::sc_get_curr_simcontext()->time_stamp().value(); }

class UnitStats {
 public:
  void enter(UnitState s) {
    const uint64_t now = now_ps();
    acc_[cur_] += now - since_;
    cur_ = s;
    since_ = now;
  }
  uint64_t ps(UnitState s) const { return acc_[s] + (cur_ == s ? now_ps() - since_ : 0); }
  UnitState state() const { return cur_; }
  void reset() {
    for (uint64_t& a : acc_) a = 0;
    since_ = now_ps();
  }

 private:
  uint64_t acc_[kStateCount] = {};
  UnitState cur_ = kStarved;
  uint64_t since_ = 0;
};

}  // namespace rg1::sc
