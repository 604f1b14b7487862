// The bus the driver talks through: 32-bit MMIO reads and writes. Backends are the functional
// chip, the SystemC model's TLM-2.0 socket, and the capture recorder, which wraps another.
#pragma once

#include <cstdint>

namespace rg1::driver {

class Mmio {
 public:
  virtual ~Mmio() = default;
  virtual void write32(uint32_t addr, uint32_t data) = 0;
  virtual uint32_t read32(uint32_t addr) = 0;
};

}  // namespace rg1::driver
