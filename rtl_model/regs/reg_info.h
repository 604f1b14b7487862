// Types of the chip's register decode table. The table itself (kRegTable) is generated from
// rg1_regs.json into the build tree (rg1/regs_table.cpp); see gen_regs.py.
#pragma once

#include <cstdint>

namespace rg1::regs {

enum class Access : uint8_t { kRO, kWO, kRW, kRW1C };
enum class Path : uint8_t { kImmediate, kFifo };
// kPlaced is a rule on the stream, not the value: a value N needs the N first words of the
// register array at `value` (its address) written since reset. check_value cannot know that;
// the validator (driver/validator.h) checks it.
enum class RuleKind : uint8_t { kNonZero, kMin, kMax, kAlign, kPlaced };

struct FieldInfo {
  const char* name;
  uint8_t shift;
  uint8_t width;
  uint32_t valid_enum_values;  // bit v set: value v is defined; 0: any value is fine
  const char* const* enum_names;  // enum_names[v] names value v (nullptr: undefined); nullptr without an enum
  uint32_t enum_name_count;
};

// The name of enum value `v` of field `f`, or nullptr (no enum, or v undefined).
inline const char* enum_name(const FieldInfo& f, uint32_t v) {
  return f.enum_names != nullptr && v < f.enum_name_count ? f.enum_names[v] : nullptr;
}

// A check applied to a written value before it takes effect (e.g. "align:64").
struct RuleInfo {
  RuleKind kind;
  uint8_t shift;
  uint8_t width;
  uint32_t value;
};

struct RegInfo {
  uint32_t addr;
  const char* name;  // e.g. "MODELVIEW[3]", "LIGHT2_POSITION[0]", "CNT_Z_FAILED"
  Access access;
  Path path;
  bool is_float;
  uint32_t reset;
  uint32_t defined_mask;  // bits that belong to a field; the rest are reserved
  const FieldInfo* fields;
  uint32_t field_count;
  const RuleInfo* rules;
  uint32_t rule_count;
};

extern const RegInfo kRegTable[];
extern const uint32_t kRegTableSize;

// The table entry of a register address, or nullptr (binary search: the table is sorted).
const RegInfo* find_register(uint32_t addr);

// Checks a value against a register's enum fields and rules; returns the first violated
// field or rule as text for logs, or nullptr when the value is acceptable.
const char* check_value(const RegInfo& reg, uint32_t value);

}  // namespace rg1::regs
