// A validating bus: sits between a driver and any other Mmio and checks every access against
// the rules of rg1_regs.json before it passes it on: the address decodes (a register, or the
// memory aperture, 4-byte aligned), the access type allows it (no write of a read-only
// register, no read of a write-only one), no reserved bit is set, every enum field holds a
// defined value, the register's rules hold (nonzero, min, max, align; placed: the array words a
// value needs were written before, as BUFFER_COUNT's COLOR_BASE[0..N-1]), and no FIFO write goes
// out without a free entry known from the last STATUS read (an overrun stalls the bus on
// hardware). The first violation throws ValidationError with the register, the field or rule,
// the value and the host's simulated time; the access does not reach the chip.
// `rg1 render --validate` puts one under the driver.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "driver/mmio.h"
#include "rg1/regs.h"

namespace rg1::driver {

struct ValidationError : DriverError {
  ValidationError(const std::string& what, uint64_t at_ps, uint32_t address)
      : DriverError(what), time_ps(at_ps), addr(address) {}
  uint64_t time_ps;
  uint32_t addr;
};

// The validator's rules over a stream of accesses, without a bus: each check returns why the
// access breaks a rule ("" when it does not) and keeps the FIFO credit the stream has earned.
// ValidatingMmio uses it before every access; rg1 dump runs one over a capture to mark what the
// validator would refuse.
class AccessRules {
 public:
  std::string check_write(uint32_t addr, uint32_t data);  // spends a FIFO entry when it passes
  std::string check_read(uint32_t addr) const;
  void read_done(uint32_t addr, uint32_t data, BusResult result);  // a STATUS read refreshes the credit

 private:
  uint32_t fifo_free_ = 512;  // STATUS_RESET: the FIFO starts empty
  // Which register words were written (for rules such as placed:COLOR_BASE on BUFFER_COUNT).
  std::vector<bool> written_ = std::vector<bool>(regs::MEMORY_BASE / 4, false);
};

class ValidatingMmio final : public Mmio {
 public:
  explicit ValidatingMmio(Mmio& inner) : inner_(inner) {}
  BusResult write(uint32_t addr, uint32_t data) override;
  BusResult read(uint32_t addr, uint32_t& data) override;
  uint64_t now_ps() override { return inner_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override { return inner_.wait_interrupt(timeout_ps); }
  void mark(Mark kind, uint32_t number) override { inner_.mark(kind, number); }
  // The inner bus's poll, each read checked and counted as read() does.
  uint32_t poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done, uint64_t deadline_ps,
                uint64_t& reads) override;

  uint64_t accesses() const { return accesses_; }

 private:
  [[noreturn]] void violation(uint32_t addr, const std::string& what);

  Mmio& inner_;
  AccessRules rules_;
  uint64_t accesses_ = 0;
};

}  // namespace rg1::driver
