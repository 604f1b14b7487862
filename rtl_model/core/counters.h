// The chip's performance counters, one per entry of the generated counter table.
#pragma once

#include <array>
#include <cstdint>

#include "rg1/regs.h"

namespace rg1::core {

struct Counters {
  std::array<uint32_t, regs::COUNTER_COUNT> v{};
  void add(regs::Counter c, uint32_t n = 1) { v[static_cast<uint32_t>(c)] += n; }
  uint32_t get(regs::Counter c) const { return v[static_cast<uint32_t>(c)]; }
  void reset() { v.fill(0); }
};

}  // namespace rg1::core
