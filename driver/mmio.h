// The bus the driver talks through: 32-bit MMIO reads and writes that report how the access
// ended, the host's simulated time, and a wait on the chip's interrupt line. Backends live
// beside the chips they reach (platform/: the functional chip, the approx chip's host bus) and
// in the capture library (the recorder, which wraps another bus); none of them is the driver's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace rg1::driver {

// How a bus access ended. kBusError: unmapped address, wrong access type or unaligned (the
// chip counts it in BUS_ERROR_COUNT; a read returns 0xFFFFFFFF, a PCI master abort).
// kBadValue: the write reached a register and was dropped for breaking its rules
// (BAD_VALUE_COUNT).
enum class BusResult : uint8_t { kOk, kBusError, kBadValue };

// Every error the driver reports: the message names the argument or register and the limit.
struct DriverError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What write32/read32 throw for an access that did not end kOk.
struct BusFault : DriverError {
  BusFault(BusResult result, bool write, uint32_t addr, uint32_t data);
  BusResult result;
  bool write;
  uint32_t addr, data;
};

class Mmio {
 public:
  virtual ~Mmio() = default;
  virtual BusResult write(uint32_t addr, uint32_t data) = 0;
  virtual BusResult read(uint32_t addr, uint32_t& data) = 0;

  // The host's simulated time in ps; a backend without time (the functional chip) stays at 0.
  virtual uint64_t now_ps() { return 0; }
  // Sleeps until the chip's interrupt line (INT_STATUS & INT_ENABLE) is asserted or
  // `timeout_ps` of simulated time has passed, and tells whether the line is asserted. A
  // backend without time answers at once: there, nothing the host does not cause can happen.
  virtual bool wait_interrupt(uint64_t timeout_ps) = 0;

  // A debug marker from the driver: not a bus access, and ignored by every chip. A capture
  // recorder keeps it, so rg1 dump shows where each draw and frame begins and rg1 replay can
  // stop there (docs/capture.md). Device marks kDraw n before the writes of its n-th draw and
  // kFrame n just before the SWAP that ends frame n; `number` counts from 0 per kind.
  enum class Mark : uint8_t { kDraw = 1, kFrame = 2 };
  virtual void mark(Mark kind, uint32_t number) {
    (void)kind;
    (void)number;
  }

  // Writes data[i] to addr + 4 i, in order, as n single writes, and stops at the first that does
  // not end kOk: returns the writes that ended kOk, and sets `failed` to how the next one ended
  // (kOk when all did). The default calls write(); a backend may issue the same accesses without
  // a virtual call each (a mesh upload is tens of thousands of them).
  virtual size_t write_words(uint32_t addr, const uint32_t* data, size_t n, BusResult& failed);

  // The same accesses, throwing BusFault unless they end kOk.
  void write32(uint32_t addr, uint32_t data);
  uint32_t read32(uint32_t addr);

  // Reads `addr` (as read32) until `done(value)` holds or the host's time has reached
  // `deadline_ps`, and returns the last value read; `reads` grows by the reads made. `done`
  // looks only at the bits of `mask` (a field, as STATUS.FIFO_FREE for FIFO credit). The
  // default issues every read. A backend may answer a run of reads that cannot see a change
  // of those bits without simulating each one: the values, the count and the host's time and
  // bus time come out the same.
  virtual uint32_t poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done, uint64_t deadline_ps,
                        uint64_t& reads);
};

// "MODELVIEW[3] (0x0000110C)", "MEM[0x00001000]" or "unmapped 0x7FFFFFF0".
std::string describe_address(uint32_t addr);

}  // namespace rg1::driver
