#include "rtl_model/sc/sampler.h"

#include <utility>

namespace rg1::sc {

Sampler::Sampler(sc_core::sc_module_name name, ChipState& st, std::function<TimingSnapshot()> snap)
    : sc_core::sc_module(name), st_(st), snap_(std::move(snap)) {
  SC_THREAD(run);
}

void Sampler::run() {
  if (st_.observers.empty() || st_.cfg.trace_interval_cycles == 0) return;
  const sc_core::sc_time period = st_.time_of_cycles(st_.cfg.trace_interval_cycles);
  for (;;) {
    const TimingSnapshot s = snap_();
    for (TimingObserver* o : st_.observers) o->on_sample(s);
    wait(period);
  }
}

}  // namespace rg1::sc
