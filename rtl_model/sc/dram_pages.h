// Which SDRAM row each bank has open, so the cost models can count row misses from the
// addresses the units actually touch, in the order they touch them (docs/timing.md, Memory).
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

// Rows and banks of addresses.
class RowGeometry {
 public:
  explicit RowGeometry(const MemoryParams& m)
      : row_bytes_(m.row_bytes), banks_(m.banks), row_shift_(shift_of(m.row_bytes)), bank_shift_(shift_of(m.banks)) {}
  uint32_t banks() const { return banks_; }
  // Rows and banks come in powers of two on every board the tunables allow, and then a shift and
  // a mask do what a division would (every span touches a row three times); any other count
  // divides.
  uint32_t row_of(uint32_t addr) const { return row_shift_ >= 0 ? addr >> row_shift_ : addr / row_bytes_; }
  uint32_t bank_of(uint32_t row) const { return bank_shift_ >= 0 ? row & (banks_ - 1) : row % banks_; }

 private:
  static int shift_of(uint32_t n) { return n != 0 && (n & (n - 1)) == 0 ? __builtin_ctz(n) : -1; }
  uint32_t row_bytes_, banks_;
  int row_shift_, bank_shift_;
};

class DramPages {
 public:
  explicit DramPages(const MemoryParams& m) : geo_(m), open_(m.banks, kNone) {}

  // Row misses of a burst over [addr, addr + len): one per row it enters that its bank does
  // not have open.
  uint32_t touch(uint32_t addr, uint32_t len) {
    if (len == 0) return 0;
    const uint32_t first = geo_.row_of(addr), last = geo_.row_of(addr + len - 1);
    if (first == last) {  // most spans stay in one row
      uint32_t& open = open_[geo_.bank_of(first)];
      if (open == first) return 0;
      open = first;
      return 1;
    }
    uint32_t misses = 0;
    for (uint32_t row = first; row <= last; ++row) {
      uint32_t& open = open_[geo_.bank_of(row)];
      if (open != row) {
        open = row;
        ++misses;
      }
    }
    return misses;
  }

  // touch() of every access of pipeline unit `unit` (row_trace_of()) that a RowTracer put in b,
  // in the order issued, each client's misses added to misses[client]. The banks are
  // independent: a bank's first access misses unless its row is open now, and the bank is left
  // with its last row; the misses after the first access are b.row_changes.
  void replay(const WorkBatch& b, int unit, uint64_t (&misses)[kClientCount]) {
    for (const BankRows& r : b.bank_rows) {
      if (r.unit != unit) continue;
      uint32_t& open = open_[r.bank];
      if (open != r.first) ++misses[r.client];
      open = r.last;
    }
    for (int c = 0; c < kClientCount; ++c)
      if (row_trace_of(static_cast<Client>(c)) == unit) misses[c] += b.row_changes[c];
  }

  static constexpr uint32_t kNone = 0xFFFFFFFFu;

 private:
  RowGeometry geo_;
  std::vector<uint32_t> open_;
};

// Follows a batch's accesses as the recorder issues them and hands the batch what
// DramPages::replay() needs (WorkBatch::bank_rows, row_changes) instead of every access.
class RowTracer {
 public:
  static constexpr uint32_t kBanks = 16;  // the tunables' most (memory_banks)
  explicit RowTracer(const MemoryParams& m)
      : geo_(m), pow2_(pow2(m.row_bytes) && pow2(m.banks)), row_shift_(pow2_ ? __builtin_ctz(m.row_bytes) : 0),
        bank_mask_(m.banks - 1) {
    for (auto& u : last_)
      for (uint32_t& r : u) r = DramPages::kNone;
  }
  // Whether the banks fit; otherwise the batch carries every access (WorkBatch::ranges).
  bool usable() const { return geo_.banks() <= kBanks; }

  // An access of client c (one that a pipeline unit issues) over [addr, addr + len).
  void access(Client c, uint32_t addr, uint32_t len) { access(row_trace_of(c), c, addr, len); }
  // The same with c's unit, u = row_trace_of(c), given (the recorder's spans know it).
  __attribute__((always_inline)) void access(int u, Client c, uint32_t addr, uint32_t len) {
    if (len == 0) return;
    uint32_t* const last = last_[u];
    if (pow2_) {  // every board the tunables allow: a shift and a mask
      const int shift = row_shift_;
      const uint32_t mask = bank_mask_, row = addr >> shift, end = (addr + len - 1) >> shift;
      if (last[row & mask] != row) enter(u, c, row & mask, row);
      for (uint32_t r = row; r != end;) {  // most spans stay in one row
        ++r;
        if (last[r & mask] != r) enter(u, c, r & mask, r);
      }
      return;
    }
    uint32_t row = geo_.row_of(addr);
    const uint32_t end = geo_.row_of(addr + len - 1);
    for (;;) {
      const uint32_t b = geo_.bank_of(row);
      if (last[b] != row) enter(u, c, b, row);
      if (row == end) return;
      ++row;
    }
  }
  // Puts the accesses since the last finish() or discard() into b and starts again.
  void finish(WorkBatch& b) {
    for (BankRows& r : firsts_) {
      uint32_t& last = last_[r.unit][r.bank];
      r.last = last;
      last = DramPages::kNone;
    }
    b.bank_rows.assign(firsts_.begin(), firsts_.end());
    for (int c = 0; c < kClientCount; ++c) b.row_changes[c] = changes_[c];
    discard();
  }
  void discard() {
    for (const BankRows& r : firsts_) last_[r.unit][r.bank] = DramPages::kNone;
    firsts_.clear();
    for (uint32_t& n : changes_) n = 0;
  }

 private:
  static bool pow2(uint32_t n) { return n != 0 && (n & (n - 1)) == 0; }
  // A bank's first access of the batch, or one that changes its row.
  void enter(int u, Client c, uint32_t b, uint32_t row) {
    uint32_t& last = last_[u][b];
    if (last == DramPages::kNone)
      firsts_.push_back({row, row, static_cast<uint8_t>(u), static_cast<uint8_t>(b), c});
    else
      ++changes_[c];
    last = row;
  }

  RowGeometry geo_;
  bool pow2_;
  int row_shift_;
  uint32_t bank_mask_;
  uint32_t last_[kRowTraces][kBanks];  // each unit's bank's last row this batch, or kNone
  std::vector<BankRows> firsts_;
  uint32_t changes_[kClientCount] = {};
};

}  // namespace rg1::sc
