// Setup's integer half as a swappable part: a SetupInput in, the outcome and the set-up
// Triangle out. The C++ core (SetupCore, below) and the verilated RTL (rtl::SetupRtl,
// rtl_model/rtl/setup_rtl.h) both implement it, so the command processor can take either
// (docs/rtl.md, "Triangle setup").
#pragma once

#include "rtl_model/core/setup.h"

namespace rg1::core {

class SetupUnit {
 public:
  virtual ~SetupUnit() = default;
  // setup_fixed()'s contract: the outcome, and for Ok every field of `out` the interpolator
  // reads (vertices, area2, edges, bias, bbox, plane_count planes, front, fog_dmax).
  virtual SetupOutcome setup(const SetupState& s, const SetupInput& in, Triangle& out) = 0;
};

// The functional core: setup_fixed(), untimed.
class SetupCore final : public SetupUnit {
 public:
  SetupOutcome setup(const SetupState& s, const SetupInput& in, Triangle& out) override {
    return setup_fixed(s, in, out);
  }
};

}  // namespace rg1::core
