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
      : row_bytes_(m.row_bytes), banks_(m.banks), row_shift_(shift_of(m.row_bytes)), bank_shift_(shift_of(m.banks)),
        open_(m.banks, kNone) {}

  // Row misses of a burst over [addr, addr + len): one per row it enters that its bank does
  // not have open.
  uint32_t touch(uint32_t addr, uint32_t len) {
    if (len == 0) return 0;
    const uint32_t first = row_of(addr), last = row_of(addr + len - 1);
    if (first == last) {  // most spans stay in one row
      uint32_t& open = open_[bank_of(first)];
      if (open == first) return 0;
      open = first;
      return 1;
    }
    uint32_t misses = 0;
    for (uint32_t row = first; row <= last; ++row) {
      uint32_t& open = open_[bank_of(row)];
      if (open != row) {
        open = row;
        ++misses;
      }
    }
    return misses;
  }

 private:
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  // Rows and banks come in powers of two on every board the tunables allow, and then a shift and
  // a mask do what a division would (every span touches a row three times); any other count
  // divides.
  static int shift_of(uint32_t n) { return n != 0 && (n & (n - 1)) == 0 ? __builtin_ctz(n) : -1; }
  uint32_t row_of(uint32_t addr) const { return row_shift_ >= 0 ? addr >> row_shift_ : addr / row_bytes_; }
  uint32_t bank_of(uint32_t row) const { return bank_shift_ >= 0 ? row & (banks_ - 1) : row % banks_; }

  uint32_t row_bytes_, banks_;
  int row_shift_, bank_shift_;
  std::vector<uint32_t> open_;
};

}  // namespace rg1::sc
