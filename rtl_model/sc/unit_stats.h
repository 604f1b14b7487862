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
    settle(now);
    acc_[cur_] += now - since_;
    cur_ = s;
    since_ = now;
  }
  // enter(s) at time `at` (ps, not before now) without waking the unit's thread there: until
  // then readings see the state the unit is in now, from then on s. A thread that would only
  // change its state at `at` and wait again saves the wait. The next enter() comes after it.
  void enter_at(UnitState s, uint64_t at) {
    next_ = s;
    next_at_ = at;
    pending_ = true;
  }
  uint64_t ps(UnitState s) const {
    const uint64_t now = now_ps();
    if (pending_ && now >= next_at_)
      return acc_[s] + (cur_ == s ? next_at_ - since_ : 0) + (next_ == s ? now - next_at_ : 0);
    return acc_[s] + (cur_ == s ? now - since_ : 0);
  }
  UnitState state() const { return pending_ && now_ps() >= next_at_ ? next_ : cur_; }
  void reset() {
    const uint64_t now = now_ps();
    settle(now);
    for (uint64_t& a : acc_) a = 0;
    since_ = now;
  }

 private:
  void settle(uint64_t now) {
    if (!pending_ || now < next_at_) return;
    acc_[cur_] += next_at_ - since_;
    cur_ = next_;
    since_ = next_at_;
    pending_ = false;
  }

  uint64_t acc_[kStateCount] = {};
  UnitState cur_ = kStarved;
  uint64_t since_ = 0;
  bool pending_ = false;  // enter_at() not yet reached
  UnitState next_ = kStarved;
  uint64_t next_at_ = 0;
};

}  // namespace rg1::sc
