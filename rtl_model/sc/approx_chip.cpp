#include "rtl_model/sc/approx_chip.h"

#include "rtl_model/sc/timing_counters.h"

namespace rg1::sc {

using namespace rg1::regs;

namespace {
// The memory clients each pipeline unit issues, by stage.
std::vector<Client> clients_of(int unit) {
  switch (unit) {
    case kTnl: return {kVertex};
    case kZunit: return {kZRead, kZWrite};
    case kColor: return {kColorRead, kColorWrite};
    default: return {};
  }
}

FifoLevels levels(const FifoOccupancy& o, uint32_t capacity) {
  return {o.level(), o.max(), o.window_max(), capacity, o.area(), o.average()};
}
}  // namespace

ApproxChip::ApproxChip(sc_core::sc_module_name name, const TimingConfig& cfg, const chip::ChipConfig& chip_cfg)
    : sc_core::sc_module(name), st_(cfg, chip_cfg, *this), target_("host_if", st_), cp_("cp", st_),
      scanout_("scanout", st_), sampler_("sampler", st_, [this] { return snapshot(); }) {
  BatchSink* const sink = this;
  for (int s = 0; s < kStageCount; ++s) {
    const Unit u = static_cast<Unit>(kFirstStage + s);
    BatchFifo* out = s + 1 < kStageCount ? st_.into[static_cast<size_t>(s + 1)].get() : nullptr;
    stages_[static_cast<size_t>(s)] = std::make_unique<PipelineStage>(
        unit_name(u), u, st_.cycle_ps, *st_.into[static_cast<size_t>(s)], out, st_.mem, clients_of(u),
        out ? nullptr : sink, st_.regions);
  }
  st_.snapshot = [this] { return snapshot(); };
}

void ApproxChip::use_units(const std::vector<TimedUnit*>& units) {
  core::PixelUnits slots;
  for (TimedUnit* t : units) {
    t->install(slots);
    if (t->beside()) {
      cp_.recorder().use_fog_clocks(t);
    } else if (t->resolves()) {
      cp_.recorder().use_resolve_clocks(t);
    } else {
      cp_.recorder().use_unit_clocks(t->unit(), t);
    }
  }
  st_.cp.set_units(slots);
}

void ApproxChip::use_memory(mem::MemCtlModel* model) {
  st_.mem.use_model(model);
  cp_.recorder().record_bursts(model ? &model->config() : nullptr);
}

void ApproxChip::record_vcd(const std::string& path) {
  for (auto& s : stages_) s->wake_at_compute_end(true);
  vcd_ = std::make_unique<VcdTrace>("vcd", path, st_.cycle_ps, [this](VcdProbe& p) {
    p.state[kCp] = cp_.stats().state();
    for (int i = 0; i < kStageCount; ++i) p.state[kFirstStage + i] = stages_[static_cast<size_t>(i)]->stats().state();
    p.fifo[0] = st_.cmd.size();
    for (int i = 0; i < kStageCount; ++i) p.fifo[1 + i] = st_.into[static_cast<size_t>(i)]->size();
    p.mem_busy_ps = st_.mem.busy_ps();
  });
}

// Observers and history are settled now: the recorder keeps its draw-order page model only for
// a run whose regions somebody reads (or whose memory controller needs it).
void ApproxChip::start_of_simulation() {
  bool regions_read = st_.regions.keeps_all();
  for (const TimingObserver* o : st_.observers) regions_read = regions_read || o->wants_regions();
  cp_.recorder().count_region_memory(regions_read);
}

void ApproxChip::batch_done(const WorkBatch& b) {
  if (b.last) {
    const RegionRecord& r = st_.regions.close(b.region, now_ps(), st_.cycle_ps);
    for (TimingObserver* o : st_.observers) o->on_region(r);
  }
  if (--st_.in_flight == 0) {
    st_.drained.notify();
    if (st_.quiet()) st_.quieted.notify();
  }
}

bool ApproxChip::read_is_state(uint32_t addr) {
  const bool memory = addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE;
  const bool counter = addr >= COUNTER_BASE && addr < COUNTER_BASE + 4 * COUNTER_COUNT;
  return !memory && !counter;
}

uint32_t ApproxChip::status() {
  bool raster = false;
  for (int s = kSetup - kFirstStage; s < kStageCount; ++s) raster = raster || stages_[static_cast<size_t>(s)]->has_work();
  const bool tnl = stages_[0]->has_work();
  const bool busy = !st_.cmd.empty() || !st_.cp_idle || st_.in_flight > 0;
  const uint32_t pending = st_.swaps_pending > 7 ? 7 : st_.swaps_pending;
  return status::FIFO_FREE.put(st_.cmd.free()) | status::BUSY.put(busy) | status::TNL_BUSY.put(tnl) |
         status::RASTER_BUSY.put(raster) | status::SWAPS_PENDING.put(pending) | status::FRONT.put(st_.displayed);
}

TimingSnapshot ApproxChip::snapshot() const {
  TimingSnapshot s;
  s.time_ps = now_ps();
  s.elapsed_ps = s.time_ps - st_.reset_ps;
  s.cycles = st_.cycles(s.elapsed_ps);
  auto times = [this](const UnitStats& u) {
    return UnitTimes{st_.cycles(u.ps(kBusy)), st_.cycles(u.ps(kStarved)), st_.cycles(u.ps(kBlocked)),
                     st_.cycles(u.ps(kMemWait))};
  };
  s.unit[kCp] = times(cp_.stats());
  for (int i = 0; i < kStageCount; ++i) s.unit[kFirstStage + i] = times(stages_[static_cast<size_t>(i)]->stats());
  s.fifo[0] = levels(st_.cmd.occupancy(), st_.cmd.capacity());
  for (int i = 0; i < kStageCount; ++i) {
    const BatchFifo& f = *st_.into[static_cast<size_t>(i)];
    s.fifo[1 + i] = levels(f.occupancy(), f.capacity());
  }
  s.mem_busy_cycles = st_.cycles(st_.mem.busy_ps());
  s.row_misses = st_.mem.row_misses();
  for (int c = 0; c < kClientCount; ++c) {
    s.mem_bytes[c] = st_.mem.bytes(c);
    s.mem_row_misses[c] = st_.mem.row_misses(c);
  }
  s.mem_busy_estimate_cycles = st_.cycles(st_.mem.estimate_busy_ps());
  s.row_misses_estimate = st_.mem.estimate_row_misses();
  s.vsyncs = st_.vsyncs - st_.vsyncs_at_reset;
  s.frames = st_.flips.count() - st_.flips_at_reset;
  s.swaps = st_.cp.counters().get(Counter::SWAPS);
  s.work = st_.cp.counters().v;
  s.vsync_waits = st_.vsync_waits;
  s.tearing_flips = st_.tearing_flips;
  s.vsync_wait_cycles = st_.cycles(st_.vsync_wait_ps);
  s.fifo_stalls = st_.host.fifo_stalls;
  s.host_stall_cycles = st_.cycles(st_.host_stall_ps);
  return s;
}

uint32_t ApproxChip::counter(uint32_t index) {
  uint32_t v = 0;
  if (timing_counter(snapshot(), index, v)) return v;
  return st_.cp.counters().v[index];
}

void ApproxChip::reset_counters() {
  st_.cp.counters().reset();
  cp_.stats().reset();
  for (auto& s : stages_) s->stats().reset();
  st_.cmd.occupancy().reset();
  for (auto& f : st_.into) f->occupancy().reset();
  st_.mem.reset();
  st_.reset_ps = now_ps();
  st_.vsyncs_at_reset = st_.vsyncs;
  st_.flips_at_reset = st_.flips.count();
  st_.vsync_waits = st_.tearing_flips = 0;
  st_.vsync_wait_ps = st_.host_stall_ps = 0;
}

}  // namespace rg1::sc
