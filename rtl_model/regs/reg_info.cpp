#include "rtl_model/regs/reg_info.h"

namespace rg1::regs {

namespace {
uint32_t extract(uint32_t value, uint8_t shift, uint8_t width) {
  const uint32_t mask = width >= 32 ? 0xFFFFFFFFu : ((1u << width) - 1u);
  return (value >> shift) & mask;
}
}  // namespace

const RegInfo* find_register(uint32_t addr) {
  uint32_t lo = 0, hi = kRegTableSize;
  while (lo < hi) {
    const uint32_t mid = (lo + hi) / 2;
    if (kRegTable[mid].addr < addr) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo < kRegTableSize && kRegTable[lo].addr == addr ? &kRegTable[lo] : nullptr;
}

const char* check_value(const RegInfo& reg, uint32_t value) {
  for (uint32_t i = 0; i < reg.field_count; ++i) {
    const FieldInfo& f = reg.fields[i];
    if (f.valid_enum_values != 0) {
      const uint32_t v = extract(value, f.shift, f.width);
      if (v >= 32 || ((f.valid_enum_values >> v) & 1u) == 0) return f.name;
    }
  }
  for (uint32_t i = 0; i < reg.rule_count; ++i) {
    const RuleInfo& r = reg.rules[i];
    const uint32_t v = extract(value, r.shift, r.width);
    switch (r.kind) {
      case RuleKind::kNonZero:
        if (v == 0) return "nonzero";
        break;
      case RuleKind::kMin:
        if (v < r.value) return "min";
        break;
      case RuleKind::kMax:
        if (v > r.value) return "max";
        break;
      case RuleKind::kAlign:
        if (r.value != 0 && v % r.value != 0) return "align";
        break;
      case RuleKind::kPlaced:  // needs the writes before this one: the validator's
        break;
    }
  }
  return nullptr;
}

}  // namespace rg1::regs
