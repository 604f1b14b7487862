// Samples every counter every N core cycles and at every vertical blank for the observers
// (trace writers). Without an observer it ends at once, so an untraced run pays nothing for it.
// With observers none of which wants samples (TimingObserver::wants_samples, the frame grabber)
// it keeps the schedule, since the FIFOs' interval maxima restart at each sample and the run's
// last snapshot reports them, but takes no snapshot.
#pragma once

#include <functional>

#include <systemc>

#include "rtl_model/sc/chip_state.h"

namespace rg1::sc {

class Sampler : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Sampler);
  Sampler(sc_core::sc_module_name name, ChipState& st, std::function<TimingSnapshot()> snap);

 private:
  void run();

  ChipState& st_;
  std::function<TimingSnapshot()> snap_;
};

}  // namespace rg1::sc
