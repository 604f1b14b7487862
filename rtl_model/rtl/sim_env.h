// Pieces of the C++ environment every verilated unit's wrapper models around its RTL: the
// seeded stall generator and word access to video memory through a byte-strobed port.
#pragma once

#include <cstdint>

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

}  // namespace rg1::rtl
