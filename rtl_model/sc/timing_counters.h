// The one registry of the timing model's counters. Each counter is declared once, with its name,
// unit, kind and doc line; the counter registers, the CSV columns, the trace tracks, the
// report's counter section and the docs table are all walks of this list
// (docs/timing.md, Counters). The registers it names must be the ones rg1_regs.json declares
// (test Counters.RegistryMatchesTheRegisterMap).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::sc {

enum class CounterKind : uint8_t {
  Cumulative,  // counts up from the reset; an interval's value is the difference of two readings
  Level,       // a value at the moment (a FIFO's level, a high-water mark)
  Rate,        // a quotient of two cumulative readings over an interval (percent, MB/s, entries)
};
const char* kind_name(CounterKind k);

struct CounterInfo {
  std::string name;   // CSV column, report key: "tnl_busy", "bytes_z_read"
  std::string unit;   // what one count is: "cycles", "bytes", "entries", "%", "MB/s"
  CounterKind kind;
  std::string doc;
  std::string reg;    // the counter register (regs::Counter name) that holds it, or empty
  std::string track;  // the trace track a Rate or Level is drawn on ("tnl", "fifo cmd"), or empty
  std::string key;    // its series in that track ("busy", "avg")
  // Cumulative and Level: the value. Rate: the numerator; `per` is the denominator and `scale`
  // multiplies the quotient.
  std::function<uint64_t(const TimingSnapshot&)> value;
  std::function<uint64_t(const TimingSnapshot&)> per;
  double scale = 1.0;
  double reg_scale = 1.0;  // a Rate's register holds round(quotient since the reset x reg_scale)

  // A Rate between two readings (a before b); 0 over an empty interval.
  double rate(const TimingSnapshot& a, const TimingSnapshot& b) const;
};

// Every counter, in CSV and report order.
const std::vector<CounterInfo>& counter_registry();

// True when `index` is a counter register the registry defines (the timing counters, FRAMES
// and SWAPS); `value` is then its register value (32 bits, wrapped).
bool timing_counter(const TimingSnapshot& s, uint32_t index, uint32_t& value);

// The registry as a Markdown table, for docs/timing.md (test Counters.DocsTableUpToDate).
std::string counter_docs_table();

}  // namespace rg1::sc
