// The functional chip as the driver's bus. A bus error reads as 0xFFFFFFFF, what a PCI master
// abort returns (the chip counts the error in BUS_ERROR_COUNT).
#pragma once

#include <cstdint>

#include "driver/mmio.h"
#include "rtl_model/chip/functional_chip.h"

namespace rg1::render {

class FunctionalBus final : public driver::Mmio {
 public:
  explicit FunctionalBus(chip::FunctionalChip& c) : chip_(c) {}
  void write32(uint32_t addr, uint32_t data) override { chip_.write32(addr, data); }
  uint32_t read32(uint32_t addr) override {
    uint32_t v = 0;
    chip_.read32(addr, v);
    return v;
  }

 private:
  chip::FunctionalChip& chip_;
};

}  // namespace rg1::render
