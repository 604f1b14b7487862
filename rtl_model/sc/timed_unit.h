// A pipeline unit's implementation that keeps its own time (the verilated RTL twin): installed
// in the chip in place of the C++ core, its clock count, read around each span, times that unit
// instead of the cost model (docs/timing.md, docs/rtl.md "Swapping"). The approx model takes any
// set of them through ApproxChip::use_units.
#pragma once

#include <cstdint>

#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

class TimedUnit {
 public:
  virtual ~TimedUnit() = default;
  // The pipeline unit whose span cycles this one's clocks replace.
  virtual Unit unit() const = 0;
  // Puts itself into its slot of the chip's unit implementations.
  virtual void install(core::PixelUnits& slots) = 0;
  // Clocks since construction: only differences are used.
  virtual uint64_t clocks() const = 0;
  // True for a unit that works beside unit() on the same samples, in the same stage (the fog
  // unit beside the Z unit): the stage then takes the longer of the two per span, and the unit
  // keeps its own busy count (WorkRecorder::fog_busy()).
  virtual bool beside() const { return false; }
  // True for the AA resolve: its clocks time the resolve batch of each SWAP (charged to
  // unit(), colour write's stage), not spans, and it keeps its own busy count
  // (WorkRecorder::resolve_busy()).
  virtual bool resolves() const { return false; }
};

}  // namespace rg1::sc
