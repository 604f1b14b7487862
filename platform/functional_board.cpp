#include "platform/functional_board.h"

namespace rg1::platform {

using namespace rg1::regs;

driver::BusResult to_bus_result(chip::BusStatus s) {
  switch (s) {
    case chip::BusStatus::Ok: return driver::BusResult::kOk;
    case chip::BusStatus::Error: return driver::BusResult::kBusError;
    case chip::BusStatus::BadValue: return driver::BusResult::kBadValue;
  }
  return driver::BusResult::kBusError;
}

driver::BusResult FunctionalMmio::write(uint32_t addr, uint32_t data) { return to_bus_result(chip_.write32(addr, data)); }

driver::BusResult FunctionalMmio::read(uint32_t addr, uint32_t& data) { return to_bus_result(chip_.read32(addr, data)); }

bool FunctionalMmio::wait_interrupt(uint64_t) {
  if (chip_.irq()) return true;
  if (int_enable::VSYNC.get(chip_.host().int_enable()) != 0) chip_.vblank();
  return chip_.irq();
}

}  // namespace rg1::platform
