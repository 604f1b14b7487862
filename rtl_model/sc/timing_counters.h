// The timing counters as registers: CNT_CYCLES and the counters after it, read from a snapshot.
#pragma once

#include <cstdint>

#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::sc {

// True when `index` is a timing counter; `value` is then its register value (32 bits, wrapped).
bool timing_counter(const TimingSnapshot& s, uint32_t index, uint32_t& value);

}  // namespace rg1::sc
