#include "rtl_model/chip/host_if.h"

#include <vector>

namespace rg1::chip {

using namespace rg1::regs;

namespace {

// A function of the generated table alone, so it is built once rather than by every chip (a
// chip is built per fuzz input, per test and per replay).
const int16_t* decode_index() {
  static const std::vector<int16_t> index = [] {
    std::vector<int16_t> v(REGS_SIZE / 4, -1);
    for (uint32_t i = 0; i < kRegTableSize; ++i) v[kRegTable[i].addr / 4] = static_cast<int16_t>(i);
    return v;
  }();
  return index.data();
}

}  // namespace

HostInterface::HostInterface(ImmediateSource& src) : src_(src), index_(decode_index()) {}

const RegInfo* HostInterface::decode(uint32_t addr) const {
  if (addr % 4 != 0 || addr >= REGS_BASE + REGS_SIZE) return nullptr;
  const int16_t i = index_[(addr - REGS_BASE) / 4];
  return i < 0 ? nullptr : &kRegTable[i];
}

BusStatus HostInterface::bus_error(uint32_t addr) {
  ++bus_error_count_;
  bus_error_addr_ = addr;
  int_status_ |= int_status::BUS_ERROR.mask();
  return BusStatus::Error;
}

BusStatus HostInterface::write(uint32_t addr, uint32_t data,
                               const std::function<void(const Command&)>& push) {
  if (addr % 4 != 0) return bus_error(addr);
  if (addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE) {
    push({addr, data});
    return BusStatus::Ok;
  }
  const RegInfo* r = decode(addr);
  if (!r || r->access == Access::kRO) return bus_error(addr);
  if (const char* why = check_value(*r, data)) {
    (void)why;
    ++bad_value_count_;
    bad_value_addr_ = addr;
    int_status_ |= int_status::BAD_VALUE.mask();
    return BusStatus::BadValue;  // the transfer reached the register, which dropped the write
  }
  if (r->path == Path::kFifo) {
    push({addr, data & r->defined_mask});
    return BusStatus::Ok;
  }
  switch (addr) {
    case INT_STATUS: int_status_ &= ~data; break;
    case INT_ENABLE: int_enable_ = data & r->defined_mask; break;
    case COUNTER_RESET: src_.reset_counters(); break;
    default: break;
  }
  return BusStatus::Ok;
}

BusStatus HostInterface::read(uint32_t addr, uint32_t& data) {
  data = 0xFFFFFFFFu;  // what a PCI master abort returns
  if (addr % 4 != 0) return bus_error(addr);
  if (addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE) {
    if (!src_.read_memory(addr - MEMORY_BASE, data)) {
      data = 0xFFFFFFFFu;  // past the board's memory: a master abort, as anywhere unmapped
      return bus_error(addr);
    }
    return BusStatus::Ok;
  }
  const RegInfo* r = decode(addr);
  if (!r || r->access == Access::kWO) return bus_error(addr);
  if (addr >= COUNTER_BASE && addr < COUNTER_BASE + 4 * COUNTER_COUNT) {
    data = src_.counter((addr - COUNTER_BASE) / 4);
    return BusStatus::Ok;
  }
  switch (addr) {
    case ID: data = ID_RESET; break;
    case STATUS: data = src_.status(); break;
    case VSYNC_COUNT: data = src_.vsync_count(); break;
    case INT_STATUS: data = int_status_; break;
    case INT_ENABLE: data = int_enable_; break;
    case FENCE_DONE: data = src_.fence_done(); break;
    case BUS_ERROR_COUNT: data = bus_error_count_; break;
    case BUS_ERROR_ADDR: data = bus_error_addr_; break;
    case BAD_VALUE_COUNT: data = bad_value_count_; break;
    case BAD_VALUE_ADDR: data = bad_value_addr_; break;
    case FIFO_STALLS: data = fifo_stalls; break;
    default: data = 0; break;
  }
  return BusStatus::Ok;
}

}  // namespace rg1::chip
