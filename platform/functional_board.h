// The functional chip as a board: the cores back to back, no time. FunctionalMmio is its bus;
// a wait for the interrupt line answers at once, except that a host waiting with the VSYNC
// interrupt enabled is given the next vertical blank (the only event a chip without time can
// still produce on its own).
#pragma once

#include <cstdint>
#include <vector>

#include "driver/mmio.h"
#include "platform/board.h"
#include "rtl_model/chip/functional_chip.h"

namespace rg1::platform {

class FunctionalMmio final : public driver::Mmio {
 public:
  explicit FunctionalMmio(chip::FunctionalChip& c) : chip_(c) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override;
  driver::BusResult read(uint32_t addr, uint32_t& data) override;
  bool wait_interrupt(uint64_t timeout_ps) override;

 private:
  chip::FunctionalChip& chip_;
};

class FunctionalBoard final : public Board {
 public:
  explicit FunctionalBoard(const chip::ChipConfig& cfg = {}) : cfg_(cfg), chip_(cfg), bus_(chip_) {}
  void run(const Program& program) override { program(bus_); }
  uint32_t memory_bytes() const override { return cfg_.memory_bytes; }
  const char* fidelity() const override { return "functional"; }

  // The bus without run(): the functional chip needs no thread of its own.
  driver::Mmio& bus() { return bus_; }
  chip::FunctionalChip& chip() { return chip_; }

 private:
  chip::ChipConfig cfg_;
  chip::FunctionalChip chip_;
  FunctionalMmio bus_;
};

driver::BusResult to_bus_result(chip::BusStatus s);

}  // namespace rg1::platform
