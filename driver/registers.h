// The driver's low level: typed access to every register of the generated map (rg1/regs.h)
// over an Mmio, with the rules of rg1_regs.json checked at the call, FIFO flow control by
// credit, interrupt status and acknowledge, and bounded waits. The fixed-function context
// (device.h) is built on it; a program that wants the registers themselves uses it directly:
//
//   driver::Registers regs(bus);
//   regs.write(FOG_CTRL, fog_ctrl::MODE.put(uint32_t(fog_ctrl::Mode::LINEAR)));  // FIFO: one credit
//   regs.write(INT_ENABLE, int_enable::VSYNC.mask());                             // immediate
//   const uint32_t front = regs.read(STATUS, status::FRONT);
//   regs.wait_idle();
//
// FIFO rules (docs/driver.md): every FIFO register write and every video-memory write takes
// one command-FIFO entry. The driver keeps a count of entries known to be free (credits) and
// reads STATUS.FIFO_FREE only when it runs out, so a write never stalls the bus.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "driver/mmio.h"
#include "rg1/regs.h"

namespace rg1::driver {

struct RegisterStats {
  uint64_t writes = 0;      // MMIO writes issued
  uint64_t reads = 0;       // MMIO reads issued
  uint64_t fifo_polls = 0;  // STATUS reads made to wait for FIFO space
  uint64_t waits = 0;       // sleeps on the interrupt line (or a poll interval)
};

class Registers {
 public:
  // Reads ID; throws DriverError when no RG-1 answers. `watchdog_ps`: how much simulated time
  // a wait may take before it is reported as one that can never end.
  explicit Registers(Mmio& bus, uint64_t watchdog_ps = kDefaultWatchdogPs);

  // 1 s: longer than any wait a working chip asks for (a SWAP's 15 vblanks at 60 Hz are 250 ms).
  static constexpr uint64_t kDefaultWatchdogPs = 1'000'000'000'000ull;
  static constexpr uint32_t kFifoEntries = 512;

  // Any writable register by address. The value must pass the register's rules (enum fields,
  // reserved bits, nonzero/min/max/align): otherwise DriverError names register, field and value,
  // and nothing is written. Immediate registers act at once; FIFO registers take a credit.
  void write(uint32_t addr, uint32_t value);
  // The checks of write() alone: throws what write() would, writes nothing.
  void check(uint32_t addr, uint32_t value) const;
  void write_f(uint32_t addr, float value);
  // Any readable register by address; a field of it.
  uint32_t read(uint32_t addr);
  uint32_t read(uint32_t addr, regs::Field field) { return field.get(read(addr)); }
  // Video memory through the aperture: writes take a FIFO credit; reads wait for the FIFO to
  // drain (the chip holds them). Offsets past the board are a bus error (BusFault).
  void write_memory(uint32_t offset, uint32_t word);
  // write_memory() of words[i] at offset + 4 i, in order: the same accesses, credits and polls,
  // with the range checked once and the words the credits in hand cover issued in one call.
  void write_memory(uint32_t offset, const uint32_t* words, size_t n);
  uint32_t read_memory(uint32_t offset);

  // FIFO entries known to be free without a bus read.
  uint32_t fifo_credits() const { return credits_; }
  // Until at least `entries` (1..512) are free; throws after the watchdog.
  void wait_fifo(uint32_t entries);
  // Until the FIFO is empty, no unit is busy and no SWAP waits to flip (STATUS polled).
  void wait_idle();

  // INT_STATUS, and writing 1s to clear causes.
  uint32_t interrupt_status() { return read(regs::INT_STATUS); }
  void acknowledge(uint32_t causes) { write(regs::INT_STATUS, causes); }
  // Sleeps until `ready()` holds. `causes` (INT_STATUS bits) are enabled on the interrupt line
  // and acknowledged before each check, so a cause raised after the check wakes the host; with
  // `poll_ps` the host also wakes that often to check again (a condition without interrupt).
  // Throws DriverError naming `what` after the watchdog, or at once on a chip without time
  // where nothing can happen any more.
  void wait_until(uint32_t causes, const std::string& what, const std::function<bool()>& ready, uint64_t poll_ps = 0);

  uint64_t watchdog_ps() const { return watchdog_ps_; }
  void set_watchdog_ps(uint64_t ps) { watchdog_ps_ = ps; }
  const RegisterStats& stats() const { return stats_; }
  Mmio& bus() { return bus_; }

 private:
  void fifo_write(uint32_t addr, uint32_t value);
  void take_credit();
  uint32_t raw_read(uint32_t addr);
  [[noreturn]] void timeout(const std::string& what, uint64_t waited_ps, bool no_time) const;

  Mmio& bus_;
  uint64_t watchdog_ps_;
  uint32_t credits_ = 0;
  uint32_t int_enable_ = 0;
  RegisterStats stats_;
};

}  // namespace rg1::driver
