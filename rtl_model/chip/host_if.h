// Host interface: decodes bus accesses against the generated register table. Immediate
// registers act at once; FIFO registers and memory-aperture writes become command words for
// the command processor. Bad accesses are bus errors, counted, never undefined behaviour.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "rg1/regs.h"
#include "rtl_model/regs/reg_info.h"

namespace rg1::chip {

// Error: unmapped, wrong access type or unaligned (BUS_ERROR_COUNT). BadValue: the transfer
// reached a register, whose rules refused the value; the write was dropped (BAD_VALUE_COUNT).
enum class BusStatus : uint8_t { Ok, Error, BadValue };

// One entry of the command FIFO: a register write or a video-memory write.
struct Command {
  uint32_t addr;
  uint32_t data;
};

// What an immediate register read or write needs from the rest of the chip.
struct ImmediateSource {
  virtual ~ImmediateSource() = default;
  virtual uint32_t status() = 0;
  virtual uint32_t vsync_count() = 0;
  virtual uint32_t fence_done() = 0;
  virtual uint32_t counter(uint32_t index) = 0;
  virtual void reset_counters() = 0;
  // A read of the memory aperture (the caller has drained the FIFO first).
  virtual bool read_memory(uint32_t offset, uint32_t& value) = 0;
};

class HostInterface {
 public:
  explicit HostInterface(ImmediateSource& src);

  // `push` receives every accepted FIFO command in order.
  BusStatus write(uint32_t addr, uint32_t data, const std::function<void(const Command&)>& push);
  BusStatus read(uint32_t addr, uint32_t& data);

  // The decode entry of a register address, or nullptr when unmapped.
  const regs::RegInfo* decode(uint32_t addr) const;

  void raise(uint32_t int_status_bits) { int_status_ |= int_status_bits; }
  uint32_t int_status() const { return int_status_; }
  uint32_t int_enable() const { return int_enable_; }
  bool irq() const { return (int_status_ & int_enable_) != 0; }
  uint32_t bus_errors() const { return bus_error_count_; }
  uint32_t bad_values() const { return bad_value_count_; }
  uint32_t fifo_stalls = 0;  // written by the timing model, which owns the FIFO

 private:
  BusStatus bus_error(uint32_t addr);

  ImmediateSource& src_;
  const int16_t* index_;  // register window word -> kRegTable entry, -1 unmapped (one table for every chip)
  uint32_t int_status_ = 0, int_enable_ = 0;
  uint32_t bus_error_count_ = 0, bus_error_addr_ = 0;
  uint32_t bad_value_count_ = 0, bad_value_addr_ = 0;
};

}  // namespace rg1::chip
