// Which SDRAM row each bank has open, so the cost models can count row misses from the
// addresses the units actually touch, in the order they touch them (docs/timing.md, Memory).
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/sc/timing_config.h"

namespace rg1::sc {

class DramPages {
 public:
  explicit DramPages(const MemoryParams& m)
      : row_bytes_(m.row_bytes), banks_(m.banks), open_(m.banks, kNone) {}

  // Row misses of a burst over [addr, addr + len): one per row it enters that its bank does
  // not have open.
  uint32_t touch(uint32_t addr, uint32_t len) {
    if (len == 0) return 0;
    uint32_t misses = 0;
    const uint32_t first = addr / row_bytes_, last = (addr + len - 1) / row_bytes_;
    for (uint32_t row = first; row <= last; ++row) {
      uint32_t& open = open_[row % banks_];
      if (open != row) {
        open = row;
        ++misses;
      }
    }
    return misses;
  }

 private:
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  uint32_t row_bytes_, banks_;
  std::vector<uint32_t> open_;
};

}  // namespace rg1::sc
