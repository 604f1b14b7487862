#include "driver/validator.h"

#include <cstdio>
#include <functional>

#include "rg1/regs.h"
#include "rtl_model/regs/reg_info.h"

namespace rg1::driver {

using namespace rg1::regs;

namespace {

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

bool in_memory(uint32_t addr) { return addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE; }

// The first field or rule of `r` that `v` breaks, in words, or "". `written(addr)`: whether
// the register at addr was written before (for the rules on the stream).
std::string broken_rule(const RegInfo& r, uint32_t v, const std::function<bool(uint32_t)>& written) {
  if (r.field_count > 0 && (v & ~r.defined_mask) != 0) return "reserved bits " + hex(v & ~r.defined_mask) + " set";
  for (uint32_t i = 0; i < r.field_count; ++i) {
    const FieldInfo& f = r.fields[i];
    if (f.valid_enum_values == 0) continue;
    const uint32_t x = (v >> f.shift) & (f.width >= 32 ? 0xFFFFFFFFu : (1u << f.width) - 1u);
    if (x >= 32 || ((f.valid_enum_values >> x) & 1u) == 0)
      return std::string("field ") + f.name + " = " + std::to_string(x) + " is not a defined enum value";
  }
  for (uint32_t i = 0; i < r.rule_count; ++i) {
    const RuleInfo& k = r.rules[i];
    const uint32_t x = (v >> k.shift) & (k.width >= 32 ? 0xFFFFFFFFu : (1u << k.width) - 1u);
    switch (k.kind) {
      case RuleKind::kNonZero:
        if (x == 0) return "rule nonzero: the value is 0";
        break;
      case RuleKind::kMin:
        if (x < k.value) return "rule min:" + std::to_string(k.value) + ": " + std::to_string(x) + " is below";
        break;
      case RuleKind::kMax:
        if (x > k.value) return "rule max:" + std::to_string(k.value) + ": " + std::to_string(x) + " is above";
        break;
      case RuleKind::kAlign:
        if (k.value != 0 && x % k.value != 0) return "rule align:" + std::to_string(k.value) + ": " + std::to_string(x) + " is not a multiple";
        break;
      case RuleKind::kPlaced:
        for (uint32_t n = 0; n < x; ++n)
          if (!written(k.value + 4 * n)) {
            const RegInfo* a = find_register(k.value + 4 * n);
            const std::string name = a ? a->name : hex(k.value + 4 * n);
            std::string array = name.substr(0, name.find('['));
            return "rule placed:" + array + ": " + std::to_string(x) + " needs " + array + "[0.." + std::to_string(x - 1) +
                   "] written first, and " + name + " was not (that buffer would lie at address 0)";
          }
        break;
    }
  }
  return "";
}

}  // namespace

std::string AccessRules::check_write(uint32_t addr, uint32_t data) {
  if (addr % 4 != 0) return "write to unaligned address " + hex(addr);
  bool fifo = false;
  if (in_memory(addr)) {
    fifo = true;
  } else {
    const RegInfo* r = find_register(addr);
    if (!r) return "write of " + hex(data) + " to unmapped address " + hex(addr);
    if (r->access == Access::kRO) return std::string("write of ") + hex(data) + " to " + r->name + ", which is read-only";
    const std::string why = broken_rule(*r, data, [&](uint32_t a) { return written_[a / 4]; });
    if (!why.empty()) return std::string("write of ") + hex(data) + " to " + r->name + ": " + why;
    fifo = r->path == Path::kFifo;
  }
  if (fifo) {
    if (fifo_free_ == 0)
      return "FIFO overrun: write to " + describe_address(addr) +
             " with no free command FIFO entry known (read STATUS.FIFO_FREE first)";
    --fifo_free_;
  }
  if (!in_memory(addr)) written_[addr / 4] = true;
  return "";
}

std::string AccessRules::check_read(uint32_t addr) const {
  if (addr % 4 != 0) return "read of unaligned address " + hex(addr);
  if (!in_memory(addr)) {
    const RegInfo* r = find_register(addr);
    if (!r) return "read of unmapped address " + hex(addr);
    if (r->access == Access::kWO) return std::string("read of ") + r->name + ", which is write-only";
  }
  return "";
}

void AccessRules::read_done(uint32_t addr, uint32_t data, BusResult result) {
  if (addr == STATUS && result == BusResult::kOk) fifo_free_ = status::FIFO_FREE.get(data);
}

void ValidatingMmio::violation(uint32_t addr, const std::string& what) {
  const uint64_t t = inner_.now_ps();
  char at[48];
  std::snprintf(at, sizeof at, "t=%.6fus", static_cast<double>(t) * 1e-6);
  throw ValidationError("validator: access #" + std::to_string(accesses_) + " at " + at + ": " + what, t, addr);
}

BusResult ValidatingMmio::write(uint32_t addr, uint32_t data) {
  ++accesses_;
  const std::string why = rules_.check_write(addr, data);
  if (!why.empty()) violation(addr, why);
  return inner_.write(addr, data);
}

BusResult ValidatingMmio::read(uint32_t addr, uint32_t& data) {
  ++accesses_;
  const std::string why = rules_.check_read(addr);
  if (!why.empty()) violation(addr, why);
  const BusResult s = inner_.read(addr, data);
  rules_.read_done(addr, data, s);
  return s;
}

uint32_t ValidatingMmio::poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done, uint64_t deadline_ps,
                              uint64_t& reads) {
  const std::string why = rules_.check_read(addr);  // the same for every read of the poll
  if (!why.empty()) {
    ++accesses_;
    violation(addr, why);
  }
  const uint64_t before = reads;
  const uint32_t v = inner_.poll(addr, mask, [&](uint32_t value) {
    rules_.read_done(addr, value, BusResult::kOk);
    return done(value);
  }, deadline_ps, reads);
  accesses_ += reads - before;
  return v;
}

}  // namespace rg1::driver
