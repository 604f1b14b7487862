#include "driver/registers.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "rtl_model/regs/reg_info.h"

namespace rg1::driver {

using namespace rg1::regs;

namespace {

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

std::string ms(uint64_t ps) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f ms", static_cast<double>(ps) * 1e-9);
  return b;
}

bool in_memory(uint32_t addr) { return addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE; }

// What check_value's answer means, for the message.
std::string rule_text(const RegInfo& r, const char* what) {
  for (uint32_t i = 0; i < r.rule_count; ++i) {
    const RuleInfo& k = r.rules[i];
    const bool named = (k.kind == RuleKind::kNonZero && std::strcmp(what, "nonzero") == 0) ||
                       (k.kind == RuleKind::kMin && std::strcmp(what, "min") == 0) ||
                       (k.kind == RuleKind::kMax && std::strcmp(what, "max") == 0) ||
                       (k.kind == RuleKind::kAlign && std::strcmp(what, "align") == 0);
    if (!named) continue;
    switch (k.kind) {
      case RuleKind::kNonZero: return "must not be 0";
      case RuleKind::kMin: return "must be at least " + std::to_string(k.value);
      case RuleKind::kMax: return "must be at most " + std::to_string(k.value);
      case RuleKind::kAlign: return "must be a multiple of " + std::to_string(k.value);
      case RuleKind::kPlaced: break;  // check_value never names it
    }
  }
  return std::string("field ") + what + " holds a value its enum does not define";
}

}  // namespace

Registers::Registers(Mmio& bus, uint64_t watchdog_ps) : bus_(bus), watchdog_ps_(watchdog_ps) {
  const uint32_t id = raw_read(ID);
  if (id::MAGIC.get(id) != 0x5247) throw DriverError("no RG-1 on the bus (ID register reads " + hex(id) + ")");
}

uint32_t Registers::raw_read(uint32_t addr) {
  ++stats_.reads;
  return bus_.read32(addr);
}

void Registers::write(uint32_t addr, uint32_t value) {
  if (in_memory(addr)) {
    write_memory(addr - MEMORY_BASE, value);
    return;
  }
  check(addr, value);
  const RegInfo* r = find_register(addr);
  if (r->path == Path::kFifo) {
    fifo_write(addr, value);
    return;
  }
  if (addr == INT_ENABLE) int_enable_ = value;
  ++stats_.writes;
  bus_.write32(addr, value);
}

void Registers::check(uint32_t addr, uint32_t value) const {
  if (in_memory(addr)) return;
  const RegInfo* r = find_register(addr);
  if (!r) throw DriverError("write to " + hex(addr) + ": no register there");
  if (r->access == Access::kRO) throw DriverError(std::string("write to ") + r->name + ": the register is read-only");
  if ((value & ~r->defined_mask) != 0 && r->field_count > 0)
    throw DriverError(std::string("write of ") + hex(value) + " to " + r->name + ": bits " +
                      hex(value & ~r->defined_mask) + " are reserved");
  if (const char* why = check_value(*r, value))
    throw DriverError(std::string("write of ") + hex(value) + " to " + r->name + ": " + rule_text(*r, why));
}

void Registers::write_f(uint32_t addr, float value) {
  uint32_t u;
  std::memcpy(&u, &value, 4);
  write(addr, u);
}

uint32_t Registers::read(uint32_t addr) {
  if (in_memory(addr)) return read_memory(addr - MEMORY_BASE);
  const RegInfo* r = find_register(addr);
  if (!r) throw DriverError("read of " + hex(addr) + ": no register there");
  if (r->access == Access::kWO) throw DriverError(std::string("read of ") + r->name + ": the register is write-only");
  const uint32_t v = raw_read(addr);
  if (addr == STATUS) credits_ = status::FIFO_FREE.get(v);  // a fresh count costs nothing more
  return v;
}

void Registers::write_memory(uint32_t offset, uint32_t word) {
  if (offset >= MEMORY_SIZE || offset % 4 != 0)
    throw DriverError("video memory write at offset " + hex(offset) + ": outside the aperture or not 4-byte aligned");
  fifo_write(MEMORY_BASE + offset, word);
}

void Registers::write_memory(uint32_t offset, const uint32_t* words, size_t n) {
  if (offset >= MEMORY_SIZE || offset % 4 != 0 || n > (MEMORY_SIZE - offset) / 4) {
    // Word by word, so the words before the first bad offset are written and it throws there.
    for (size_t i = 0; i < n; ++i) write_memory(offset + 4 * static_cast<uint32_t>(i), words[i]);
    return;
  }
  uint32_t addr = MEMORY_BASE + offset;
  while (n > 0) {
    // Each word takes one credit before its write, as fifo_write() does; a run the credits in
    // hand cover has no poll in it, so it goes to the bus in one call.
    if (credits_ == 0) {
      fifo_write(addr, *words);
      addr += 4;
      ++words;
      --n;
      continue;
    }
    const size_t run = std::min<size_t>(n, credits_);
    BusResult failed = BusResult::kOk;
    const size_t done = bus_.write_words(addr, words, run, failed);
    // The failed word took its credit and counts as a write, as in fifo_write().
    const size_t issued = done < run ? done + 1 : done;
    credits_ -= static_cast<uint32_t>(issued);
    stats_.writes += issued;
    if (done < run) throw BusFault(failed, true, addr + 4 * static_cast<uint32_t>(done), words[done]);
    addr += 4 * static_cast<uint32_t>(run);
    words += run;
    n -= run;
  }
}

uint32_t Registers::read_memory(uint32_t offset) {
  if (offset >= MEMORY_SIZE || offset % 4 != 0)
    throw DriverError("video memory read at offset " + hex(offset) + ": outside the aperture or not 4-byte aligned");
  return raw_read(MEMORY_BASE + offset);
}

void Registers::take_credit() {
  // Voodoo-style flow control: spend known free entries, and only when they run out pay for a
  // STATUS read to learn how many the chip has drained since. The polls cost bus time, so the
  // watchdog sees simulated time pass.
  if (credits_ > 0) {
    --credits_;
    return;
  }
  const uint64_t start = bus_.now_ps();
  const uint64_t deadline = watchdog_ps_ > UINT64_MAX - start ? UINT64_MAX : start + watchdog_ps_;
  uint64_t polls = 0;
  const uint32_t s =
      bus_.poll(STATUS, status::FIFO_FREE.mask(), [](uint32_t v) { return status::FIFO_FREE.get(v) > 0; }, deadline, polls);
  stats_.reads += polls;
  stats_.fifo_polls += polls;
  credits_ = status::FIFO_FREE.get(s);
  if (credits_ == 0) timeout("waiting for command FIFO space", bus_.now_ps() - start, false);
  --credits_;
}

void Registers::fifo_write(uint32_t addr, uint32_t value) {
  take_credit();
  ++stats_.writes;
  bus_.write32(addr, value);
}

void Registers::wait_fifo(uint32_t entries) {
  if (entries < 1 || entries > kFifoEntries)
    throw DriverError("wait_fifo(" + std::to_string(entries) + "): entries must be 1.." + std::to_string(kFifoEntries));
  if (credits_ >= entries) return;
  wait_until(0, "waiting for " + std::to_string(entries) + " free command FIFO entries",
             [&] { return read(STATUS, status::FIFO_FREE) >= entries; }, 1'000'000);
}

void Registers::wait_idle() {
  wait_until(int_status::FLIP.mask() | int_status::FENCE.mask(), "waiting for the chip to go idle", [&] {
    const uint32_t s = read(STATUS);
    return status::FIFO_FREE.get(s) == kFifoEntries && status::BUSY.get(s) == 0 && status::SWAPS_PENDING.get(s) == 0;
  }, 1'000'000);
}

void Registers::wait_until(uint32_t causes, const std::string& what, const std::function<bool()>& ready, uint64_t poll_ps) {
  const uint32_t enable = (int_enable_ & ~(int_status::FLIP.mask() | int_status::FENCE.mask() | int_status::VSYNC.mask())) | causes;
  if (enable != int_enable_) write(INT_ENABLE, enable);
  const uint64_t start = bus_.now_ps();
  for (;;) {
    if (causes != 0) acknowledge(causes);
    if (ready()) return;
    const uint64_t now = bus_.now_ps(), waited = now - start;
    if (waited >= watchdog_ps_) timeout(what, waited, false);
    const uint64_t left = watchdog_ps_ - waited;
    ++stats_.waits;
    const bool woke = bus_.wait_interrupt(poll_ps > 0 ? std::min(left, poll_ps) : left);
    if (!woke && bus_.now_ps() == now) timeout(what, 0, true);
  }
}

void Registers::timeout(const std::string& what, uint64_t waited_ps, bool no_time) const {
  if (no_time)
    throw DriverError(what + ": can never complete (the chip has no time of its own and nothing it has been "
                             "given would complete it)");
  throw DriverError(what + ": not done after " + ms(waited_ps) + " of simulated time (the watchdog's limit is " +
                    ms(watchdog_ps_) + "); the chip cannot finish it");
}

}  // namespace rg1::driver
