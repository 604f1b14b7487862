#include "driver/mmio.h"

#include <cstdio>

#include "rg1/regs.h"
#include "rtl_model/regs/reg_info.h"

namespace rg1::driver {

namespace {

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

std::string fault_text(BusResult result, bool write, uint32_t addr, uint32_t data) {
  const std::string where = describe_address(addr);
  if (result == BusResult::kBadValue) {
    std::string why;
    if (const regs::RegInfo* r = regs::find_register(addr))
      if (const char* c = regs::check_value(*r, data)) why = std::string(" (") + c + ")";
    return "bad value: the chip dropped the write of " + hex(data) + " to " + where + why;
  }
  return std::string("bus error: ") + (write ? "write of " + hex(data) + " to " : "read of ") + where;
}

}  // namespace

BusFault::BusFault(BusResult r, bool w, uint32_t a, uint32_t d)
    : DriverError(fault_text(r, w, a, d)), result(r), write(w), addr(a), data(d) {}

void Mmio::write32(uint32_t addr, uint32_t data) {
  const BusResult r = write(addr, data);
  if (r != BusResult::kOk) throw BusFault(r, true, addr, data);
}

size_t Mmio::write_words(uint32_t addr, const uint32_t* data, size_t n, BusResult& failed) {
  for (size_t i = 0; i < n; ++i) {
    const BusResult r = write(addr + 4 * static_cast<uint32_t>(i), data[i]);
    if (r != BusResult::kOk) {
      failed = r;
      return i;
    }
  }
  failed = BusResult::kOk;
  return n;
}

uint32_t Mmio::read32(uint32_t addr) {
  uint32_t v = 0xFFFFFFFFu;
  const BusResult r = read(addr, v);
  if (r != BusResult::kOk) throw BusFault(r, false, addr, 0);
  return v;
}

uint32_t Mmio::poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done, uint64_t deadline_ps,
                   uint64_t& reads) {
  (void)mask;
  for (;;) {
    const uint32_t v = read32(addr);
    ++reads;
    if (done(v) || now_ps() >= deadline_ps) return v;
  }
}

std::string describe_address(uint32_t addr) {
  if (addr >= regs::MEMORY_BASE && addr - regs::MEMORY_BASE < regs::MEMORY_SIZE)
    return "MEM[" + hex(addr - regs::MEMORY_BASE) + "]";
  if (const regs::RegInfo* r = regs::find_register(addr)) return std::string(r->name) + " (" + hex(addr) + ")";
  return "unmapped " + hex(addr);
}

}  // namespace rg1::driver
