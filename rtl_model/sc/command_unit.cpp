#include "rtl_model/sc/command_unit.h"

#include <utility>

namespace rg1::sc {

using namespace rg1::regs;
using sc_core::wait;

namespace {
// The memory cycles a batch's traffic occupies, over all its clients.
uint64_t memory_cycles_of(const MemoryParams& m, const WorkBatch& b) {
  uint64_t n = 0;
  for (const MemTraffic& t : b.mem) n += memory_cycles(m, t);
  return n;
}
}  // namespace

CommandUnit::CommandUnit(sc_core::sc_module_name name, ChipState& st)
    : sc_core::sc_module(name), st_(st), recorder_(st.cfg, st.cp) {
  st_.cp.set_observer(&recorder_);
  SC_THREAD(run);
  SC_THREAD(flipper);
}

void CommandUnit::flush() {
  if (pending_cycles_ == 0) return;
  wait(st_.time_of_cycles(pending_cycles_));
  pending_cycles_ = 0;
}

void CommandUnit::run() {
  for (;;) {
    if (st_.cmd.empty()) {
      flush();
      if (st_.cmd.empty()) {
        stats_.enter(kStarved);
        st_.cp_idle = true;
        st_.cp_idled.notify();
        if (st_.quiet()) st_.quieted.notify();
        while (st_.cmd.empty()) st_.cmd.wait_written();
      }
    }
    st_.cp_idle = false;
    stats_.enter(kBusy);
    // Entries leave the FIFO as they are decoded; decode time is waited in bursts, so the host
    // sees space appear a burst at a time (docs/timing.md, Command processor).
    execute(st_.cmd.pop());
    if (pending_cycles_ >= st_.cfg.cp_burst) flush();
  }
}

void CommandUnit::execute(const chip::Command& c) {
  pending_cycles_ += st_.cfg.cost.cp_per_command;
  if (c.addr >= MEMORY_BASE) {
    st_.cp.write_memory(c.addr - MEMORY_BASE, c.data);
    st_.mem.request_range(kHost, recorder_.host_write(c.addr - MEMORY_BASE, 4), c.addr - MEMORY_BASE, true);
    return;
  }
  const regs::RegInfo* r = st_.host.decode(c.addr);
  switch (c.addr) {
    case CMD_DRAW: {
      flush();
      const uint32_t region = st_.regions.open(RegionKind::Draw, st_.swaps_executed, now_ps());
      const Mark m = mark();
      const core::Counters before = st_.cp.counters();
      recorder_.start_draw(++draws_, cmd_draw::COUNT.get(c.data));
      st_.cp.execute(r, c);
      add_work(region, before);
      for (WorkBatch& b : recorder_.batches()) issue(std::move(b), region);
      credit(region, m);
      return;
    }
    case CMD_CLEAR: {
      flush();
      const uint32_t region = st_.regions.open(RegionKind::Clear, st_.swaps_executed, now_ps());
      const Mark m = mark();
      const core::Counters before = st_.cp.counters();
      st_.cp.execute(r, c);
      add_work(region, before);
      issue(recorder_.clear_batch(c.data), region);
      credit(region, m);
      return;
    }
    case CMD_SWAP: swap(c); return;
    case CMD_FENCE: fence(c); return;
    case BUFFER_COUNT: buffer_count(c); return;
    default: st_.cp.execute(r, c); return;
  }
}

CommandUnit::Mark CommandUnit::mark() const {
  Mark m;
  for (int s = 0; s < kStateCount; ++s) m.ps[s] = stats_.ps(static_cast<UnitState>(s));
  return m;
}

void CommandUnit::credit(uint32_t region, const Mark& from) {
  UnitTimes& u = st_.regions.at(region).unit[kCp];
  u.busy += st_.cycles(stats_.ps(kBusy) - from.ps[kBusy]);
  u.blocked += st_.cycles(stats_.ps(kBlocked) - from.ps[kBlocked]);
  u.mem_wait += st_.cycles(stats_.ps(kMemWait) - from.ps[kMemWait]);
}

void CommandUnit::add_work(uint32_t region, const core::Counters& before) {
  RegionRecord& r = st_.regions.at(region);
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) r.work[i] += st_.cp.counters().v[i] - before.v[i];
}

void CommandUnit::issue(WorkBatch b, uint32_t region) {
  flush();
  b.region = region;
  st_.regions.charge(b, recorder_.counts_region_memory() ? memory_cycles_of(st_.cfg.memory, b) : 0);
  ++st_.in_flight;
  BatchFifo& f = *st_.into[0];
  if (f.full()) stats_.enter(kBlocked);
  f.put(std::move(b));
  stats_.enter(kBusy);
}

void CommandUnit::drain() {
  flush();
  if (st_.in_flight == 0) return;
  stats_.enter(kBlocked);
  while (st_.in_flight != 0) wait(st_.drained);
  stats_.enter(kBusy);
}

void CommandUnit::fence(const chip::Command& c) {
  drain();
  st_.cp.execute(st_.host.decode(c.addr), c);
  st_.raise(int_status::FENCE.mask());
}

void CommandUnit::buffer_count(const chip::Command& c) {
  // A new count renumbers the flip chain from the buffer on display
  // (CommandProcessor::restart_flip_chain). A flip still waiting for its vblank (triple
  // buffering) is let through first, so the buffer on display is the command processor's front
  // and scanout moves with it when the chain has to start again from buffer 0.
  if (st_.flip_pending) {
    flush();
    stats_.enter(kBlocked);
    while (st_.flip_pending) wait(flip_done_);
    stats_.enter(kBusy);
  }
  st_.cp.execute(st_.host.decode(c.addr), c);
  st_.displayed = st_.cp.front_buffer();
}

void CommandUnit::swap(const chip::Command& c) {
  flush();
  const uint32_t region = st_.regions.open(RegionKind::Swap, st_.swaps_executed, now_ps());
  const Mark m = mark();
  drain();
  const uint64_t drawn_ps = now_ps();  // everything before the SWAP has drawn
  const bool waited = st_.flip_pending;
  if (st_.flip_pending) {
    // Triple buffering: the one spare buffer is taken by the flip still waiting.
    stats_.enter(kBlocked);
    while (st_.flip_pending) wait(flip_done_);
    stats_.enter(kBusy);
  }
  const core::Counters before = st_.cp.counters();
  const chip::WorkItem w = st_.cp.execute(st_.host.decode(c.addr), c);
  add_work(region, before);
  WorkBatch resolve;
  if (recorder_.resolve_batch(w, resolve)) {
    const uint32_t rr = st_.regions.open(RegionKind::Resolve, st_.swaps_executed, now_ps());
    st_.regions.at(rr).work[static_cast<uint32_t>(Counter::RESOLVED_PIXELS)] = w.resolved_pixels;
    issue(std::move(resolve), rr);
    drain();
  }
  ++st_.swaps_executed;
  FlipRecord f;
  f.frame = st_.flips.count();
  f.interval = w.swap_interval;
  // Ready is when the frame was done: after its resolve, or, when it had to wait for the
  // previous flip to free a buffer, when its drawing ended.
  f.ready_ps = waited ? drawn_ps : now_ps();
  if (w.swap_interval > 0 && st_.cp.reg(regs::BUFFER_COUNT) == 3) {
    // With a third buffer, drawing after the SWAP goes into a buffer scanout does not show, so
    // the command processor goes on and the flip happens on its own at the vblank.
    pending_ = f;
    pending_target_vsync_ = st_.vsyncs + w.swap_interval;
    pending_region_ = region;
    st_.flip_pending = true;
    flip_requested_.notify();
    credit(region, m);
    return;
  }
  if (w.swap_interval > 0) {
    // The n-th vertical blank from now; later commands wait with the flip.
    const uint32_t target = st_.vsyncs + w.swap_interval;
    stats_.enter(kBlocked);
    while (st_.vsyncs < target) wait(st_.vblank);
    stats_.enter(kBusy);
    ++st_.vsync_waits;
    st_.vsync_wait_ps += now_ps() - f.ready_ps;
  } else if (st_.scan_line < st_.cfg.scanout.v_active) {
    f.tear_line = static_cast<int>(st_.scan_line);
    ++st_.tearing_flips;
  }
  credit(region, m);
  complete_flip(f, region);
}

void CommandUnit::complete_flip(FlipRecord f, uint32_t region) {
  st_.displayed = st_.cp.front_buffer();
  if (st_.swaps_pending > 0) --st_.swaps_pending;
  f.flip_ps = now_ps();
  f.vsync = st_.vsyncs;
  if (st_.snapshot && st_.flips.keeps_all()) {
    const TimingSnapshot at_flip = st_.snapshot();
    st_.flips.add(f, &at_flip);
  } else {
    st_.flips.add(f, nullptr);
  }
  const RegionRecord& r = st_.regions.close(region, f.flip_ps, st_.cycle_ps);
  for (TimingObserver* o : st_.observers) {
    o->on_flip(f);
    o->on_region(r);
  }
  st_.raise(int_status::FLIP.mask());
}

void CommandUnit::flipper() {
  for (;;) {
    wait(flip_requested_);
    while (st_.vsyncs < pending_target_vsync_) wait(st_.vblank);
    ++st_.vsync_waits;
    st_.vsync_wait_ps += now_ps() - pending_.ready_ps;
    complete_flip(pending_, pending_region_);
    st_.flip_pending = false;
    flip_done_.notify();
    if (st_.quiet()) st_.quieted.notify();
  }
}

}  // namespace rg1::sc
