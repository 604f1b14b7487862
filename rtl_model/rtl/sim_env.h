// Pieces of the C++ environment every verilated unit's wrapper models around its RTL: the
// seeded stall generator, word access to video memory through a byte-strobed port, the memory
// side of the units' read and write ports, and the watchdog on a unit that stops handshaking.
#pragma once

#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>

#include "rtl_model/core/memory.h"

namespace rg1::rtl {

// xorshift64*: cheap, and the same seed gives the same stall pattern on every platform.
class StallRng {
 public:
  explicit StallRng(uint64_t seed) : s_(seed ? seed : 0x9E3779B97F4A7C15ull) {}
  uint64_t next() {
    s_ ^= s_ >> 12;
    s_ ^= s_ << 25;
    s_ ^= s_ >> 27;
    return s_ * 0x2545F4914F6CDD1Dull;
  }
  // True with probability p / 256; p = 0 costs no draw, so an unstalled run stays cheap.
  bool chance(uint32_t p) { return p != 0 && (next() >> 56) < p; }

 private:
  uint64_t s_;
};

// The 32-bit word at word address `waddr`; bytes outside `mem` read as 0.
inline uint32_t read_word(const core::VideoMemory& mem, uint32_t waddr) {
  const uint64_t base = uint64_t{waddr} * 4;
  uint32_t w = 0;
  for (uint32_t b = 0; b < 4; ++b) {
    const uint64_t a = base + b;
    if (a < mem.size()) w |= uint32_t{*mem.raw(static_cast<uint32_t>(a))} << (8 * b);
  }
  return w;
}

// The lanes of `data` that `strb` selects, at word address `waddr`; bytes outside `mem` are
// dropped.
inline void write_word(core::VideoMemory& mem, uint32_t waddr, uint32_t data, uint32_t strb) {
  const uint64_t base = uint64_t{waddr} * 4;
  for (uint32_t b = 0; b < 4; ++b) {
    const uint64_t a = base + b;
    if ((strb >> b & 1u) && a < mem.size()) *mem.raw(static_cast<uint32_t>(a)) = static_cast<uint8_t>(data >> (8 * b));
  }
}

// The memory behind a unit's read port (mem_rd_req_*, mem_rd_rsp_*): answers in request order,
// each no earlier than `latency` cycles after its request, with the request's ready and the
// response's valid each stalled at random. A read samples memory when it is accepted, before
// that cycle's write lands: the stalest data the contract allows, so a unit that must forward
// its own writes is caught when it does not.
class ReadPort {
 public:
  // Before a run: nothing pending; answers `latency` (at least 1) cycles after the request.
  void start(uint32_t latency) {
    pending_.clear();
    offered_ = false;
    latency_ = latency ? latency : 1;
  }
  // Before the clock's low phase: this cycle's response and request ready.
  template <class Top>
  void drive(Top& t, uint64_t cycle, StallRng& rng, uint32_t rsp_stall, uint32_t req_stall) {
    if (!offered_ && !pending_.empty() && pending_.front().ready_at <= cycle && !rng.chance(rsp_stall)) offered_ = true;
    t.mem_rd_rsp_valid_i = offered_;
    if (offered_) t.mem_rd_rsp_data_i = pending_.front().data;
    req_ready_ = !rng.chance(req_stall);
    t.mem_rd_req_ready_i = req_ready_;
  }
  // After it: this cycle's handshakes; true when there was one. `reads` counts accepted requests.
  template <class Top, class Count>
  bool handshake(const Top& t, const core::VideoMemory& mem, uint64_t cycle, Count& reads) {
    bool any = false;
    if (offered_ && t.mem_rd_rsp_ready_o) {
      pending_.pop_front();
      offered_ = false;
      any = true;
    }
    if (t.mem_rd_req_valid_o && req_ready_) {
      pending_.push_back({read_word(mem, t.mem_rd_req_addr_o), cycle + latency_});
      ++reads;
      any = true;
    }
    return any;
  }
  bool idle() const { return pending_.empty(); }

 private:
  struct Pending {
    uint32_t data;
    uint64_t ready_at;  // first cycle the response may be presented
  };
  std::deque<Pending> pending_;
  uint32_t latency_ = 1;
  bool offered_ = false, req_ready_ = false;
};

// The memory behind a unit's write port (mem_wr_*): ready stalled at random, the strobed lanes
// written at the handshake.
class WritePort {
 public:
  template <class Top>
  void drive(Top& t, StallRng& rng, uint32_t stall) {
    ready_ = !rng.chance(stall);
    t.mem_wr_ready_i = ready_;
  }
  template <class Top, class Count>
  bool handshake(const Top& t, core::VideoMemory& mem, Count& writes) {
    if (!(t.mem_wr_valid_o && ready_)) return false;
    write_word(mem, t.mem_wr_addr_o, t.mem_wr_data_o, t.mem_wr_strb_o);
    ++writes;
    return true;
  }

 private:
  bool ready_ = false;
};

// Ends a run in which no handshake happened for 100 000 cycles, far above any latency the
// environments use: only a hung pipeline, or an environment that is never ready, gets there.
class HandshakeWatchdog {
 public:
  static constexpr uint64_t kCycles = 100000;
  explicit HandshakeWatchdog(uint64_t cycle) : last_(cycle) {}
  // After each cycle; throws std::runtime_error naming `unit` and `suspect`.
  void cycle_done(bool handshake, uint64_t cycle, const char* unit, const char* suspect) {
    if (handshake) {
      last_ = cycle;
    } else if (cycle - last_ > kCycles) {
      throw std::runtime_error(std::string(unit) + ": no handshake for too long (" + suspect + ")");
    }
  }

 private:
  uint64_t last_;
};

}  // namespace rg1::rtl
