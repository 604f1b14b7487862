#include "rtl_model/sc/sampler.h"

#include <utility>

namespace rg1::sc {

Sampler::Sampler(sc_core::sc_module_name name, ChipState& st, std::function<TimingSnapshot()> snap)
    : sc_core::sc_module(name), st_(st), snap_(std::move(snap)) {
  SC_THREAD(run);
}

void Sampler::run() {
  if (st_.observers.empty() || st_.cfg.trace_interval_cycles == 0) return;
  const uint64_t period = st_.cfg.trace_interval_cycles * st_.cycle_ps;
  uint64_t next = 0;
  for (;;) {
    if (st_.observers.empty()) return;  // detached at the end of the run
    // One delta later, so the sample holds everything that happens at this time (a flip at the
    // vblank that woke us), and a row at time T is the state after T.
    wait(sc_core::SC_ZERO_TIME);
    const uint64_t now = now_ps();
    if (now >= next) next += period;  // a vsync sample in between keeps the grid where it was
    bool wanted = false;
    for (const TimingObserver* o : st_.observers) wanted = wanted || o->wants_samples();
    if (wanted) {
      const TimingSnapshot s = snap_();
      for (TimingObserver* o : st_.observers) o->on_sample(s);
    }
    // The FIFOs' interval maxima start over with each sample.
    st_.cmd.occupancy().restart_window();
    for (auto& f : st_.into) f->occupancy().restart_window();
    // Every N cycles, and at every vertical blank, where frame figures change.
    wait(sc_core::sc_time::from_value(next - now_ps()), st_.vblank);
  }
}

}  // namespace rg1::sc
