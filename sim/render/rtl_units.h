// The RTL units the rtl fidelity can run inside the approx model, described once: each one's
// name (as --rtl takes it), the pipeline unit it times and how to build it. A new RTL unit is one
// row of the table in rtl_units.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rtl_model/mem/memctl_if.h"
#include "rtl_model/sc/timed_unit.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::render {

struct RtlUnitInfo {
  const char* name;   // "zunit", "color", ...
  sc::Unit unit;      // the pipeline unit whose span cycles its clocks replace
  const char* what;   // for --help and reports
  std::unique_ptr<sc::TimedUnit> (*make)();
  bool beside = false;  // works beside `unit` in its stage (TimedUnit::beside()): the fog unit
  bool resolve = false;  // times the AA resolve of each SWAP (TimedUnit::resolves())
};

// Every RTL unit that exists, in pipeline order.
const std::vector<RtlUnitInfo>& rtl_unit_table();
// The row of `name`, or nullptr.
const RtlUnitInfo* find_rtl_unit(const std::string& name);

// The second kind: the memory controller is not a TimedUnit (it times no unit's spans but
// every unit's memory traffic), so its rows build a pin-level model that ApproxChip::use_memory
// takes in place of the memory cost model's arithmetic. The first row is the one "all" means.
struct RtlMemoryInfo {
  const char* name;  // "memory", "memory-model"
  const char* what;
  std::unique_ptr<mem::MemCtlModel> (*make)();
};
const std::vector<RtlMemoryInfo>& rtl_memory_table();
const RtlMemoryInfo* find_rtl_memory(const std::string& name);

// "zunit, color, memory" into names in table order (units, then memory), each once; "" and
// "all" are every unit and the first memory row. Throws std::invalid_argument naming the unknown
// unit and the choices, or when two memory rows are asked for.
std::vector<std::string> parse_rtl_units(const std::string& list);
// "zunit, color": the table's names, for messages and --help.
std::string rtl_unit_names();

// A set of built RTL units, owned, with the names they were asked by.
struct RtlUnitSet {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<sc::TimedUnit>> units;
  std::unique_ptr<mem::MemCtlModel> memory;  // null: the memory cost model times memory
  std::vector<sc::TimedUnit*> pointers() const;
};
// Builds the named units and memory model; empty is what "all" means. Throws std::invalid_argument for an unknown name.
RtlUnitSet make_rtl_units(const std::vector<std::string>& names);

// --wave: every unit of the set records its signals, from its next clock on, into an FST of its
// own, unit_wave_path(path, name). One file per unit: each verilated model has its own context
// and its own clock count, which is the time of its file. Throws std::invalid_argument for a
// path not ending in .fst, std::runtime_error naming a file that cannot be written.
void trace_rtl_units(const RtlUnitSet& set, const std::string& path);
// "run.fst", "zunit" -> "run.zunit.fst".
std::string unit_wave_path(const std::string& path, const std::string& unit);

}  // namespace rg1::render
