// Turns what the command processor reports while it executes a command into costed work
// batches for the pipeline units: the bridge between the functional result (exact, in memory)
// and the timing (cycles per unit and bytes per memory client).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rtl_model/chip/command_processor.h"
#include "rtl_model/mem/memctl_if.h"
#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/dram_pages.h"
#include "rtl_model/sc/timed_unit.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

class WorkRecorder final : public chip::WorkObserver {
 public:
  WorkRecorder(const TimingConfig& cfg, const chip::CommandProcessor& cp);

  // Batches of the draw the processor just executed, in order; the last one has `last` set.
  std::vector<WorkBatch>& batches() { return out_; }
  // `indices`: the draw's index count (CMD_DRAW.COUNT), which bounds its batches, so the list
  // of them is allocated once instead of growing (and moving every batch) as the draw runs.
  void start_draw(uint32_t draw_number, uint32_t indices = 0);

  // One batch for CMD_CLEAR, from the framebuffer state it clears.
  WorkBatch clear_batch(uint32_t what);
  // One batch for the AA resolve a SWAP performed, or none (false) without AA.
  bool resolve_batch(const chip::WorkItem& w, WorkBatch& b);
  // Traffic of one host write through the memory aperture.
  MemTraffic host_write(uint32_t offset, uint32_t bytes);
  // A unit that keeps its own time (the verilated RTL): its clock count, read around each span
  // (the interpolator's around each input triangle), replaces that unit's cost model. Clears stay on the cost model (resolves: use_resolve_clocks). Not owned;
  // nullptr returns the unit to the cost model.
  void use_unit_clocks(Unit u, const TimedUnit* t) { timed_[u] = t; }
  // The fog unit's, which works beside the Z unit (TimedUnit::beside()); nullptr: its cost model.
  void use_fog_clocks(const TimedUnit* t) { fog_timed_ = t; }
  // Cycles the fog unit was busy (its clocks or its cost model), summed over every fogged span.
  uint64_t fog_busy() const { return fog_busy_; }
  // The AA resolve's (TimedUnit::resolves()): its clocks, read around each resolve, replace the
  // resolve's cost model; nullptr: its cost model.
  void use_resolve_clocks(const TimedUnit* t) {
    resolve_timed_ = t;
    if (t) resolve_seen_ = t->clocks();
  }
  // Cycles the resolves took (their clocks or their cost model), summed over every SWAP.
  uint64_t resolve_busy() const { return resolve_busy_; }
  // With a pin-level memory model: every batch also carries its bursts (WorkBatch::bursts), cut
  // for `mc` (copied; nullptr: none, the arithmetic path's default).
  void record_bursts(const mem::MemCtlConfig* mc);
  // Whether batches carry row misses from the recorder's own page model, which sees the accesses
  // in draw order. The memory controller times requests with them only without
  // MemoryParams::request_order (with it, it replays WorkBatch::ranges on its own open rows), and
  // otherwise only the regions' memory figures come from them. Off: every row-miss count the
  // recorder hands out is 0, and the page model is not kept. Before the run (the default: on).
  void count_region_memory(bool on) { draw_order_pages_ = on || cfg_.memory.request_order == 0; }
  bool counts_region_memory() const { return draw_order_pages_; }

  // Tests: every span through the general path (any_span()), the one span()'s default-board path
  // must equal.
  void use_any_span(bool on) { any_span_only_ = on; }

  void draw_begin(const chip::DrawState& ds) override;
  void span(const core::Span& s, const core::PixelState& ps, const chip::SpanWork& w) override;
  void triangle(const chip::TriangleWork& t) override;
  void draw_end() override;

 private:
  void close_batch(bool last);
  void bursts(Client c, bool write, uint32_t addr, uint64_t bytes);
  // Row misses of an access in the draw-order page model, when it is kept.
  uint32_t touch(uint32_t addr, uint32_t bytes) { return draw_order_pages_ ? pages_.touch(addr, bytes) : 0; }
  // Bus words an access covers when they are counted (MemoryParams::span_words), else 0.
  uint64_t words_of(uint32_t addr, uint32_t bytes) const {
    return cfg_.memory.span_words ? bus_words(cfg_.memory, addr, bytes) : 0;
  }
  // An access for the request-order page model (MemoryParams::request_order), else nothing: in
  // the tracer (WorkBatch::bank_rows, once the batch ends), or with more banks than it follows
  // as a range of its own.
  void range(WorkBatch& b, Client c, uint32_t addr, uint64_t bytes) {
    if (cfg_.memory.request_order == 0 || bytes == 0) return;
    if (traces_)
      tracer_.access(c, addr, static_cast<uint32_t>(bytes));
    else
      b.ranges.push_back({addr, static_cast<uint32_t>(bytes), c});
  }
  // range() of a span's access, for cur_; u = row_trace_of(c).
  __attribute__((always_inline)) void span_range(int u, Client c, uint32_t addr, uint32_t bytes) {
    if (trace_spans_)
      tracer_.access(u, c, addr, bytes);
    else
      range(cur_, c, addr, bytes);
  }
  // The end of batch b's accesses: what the tracer followed goes into b.
  void end_ranges(WorkBatch& b) {
    if (traces_ && cfg_.memory.request_order != 0) tracer_.finish(b);
  }

  const TimingConfig& cfg_;
  const chip::CommandProcessor& cp_;
  DramPages pages_;
  bool draw_order_pages_ = true;
  RowTracer tracer_;
  const bool traces_;  // tracer_.usable()
  std::vector<WorkBatch> out_;
  WorkBatch cur_;
  uint32_t draw_ = 0;
  uint32_t per_vertex_ = 0;
  int planes_ = 0;
  uint32_t index_bytes_ = 2;
  bool depth_read_ = true;
  uint32_t zb_ = 2, cb_ = 4;
  uint32_t walks_ = 1;  // interpolator walks per piece: the sample offsets under AA
  // The draw's divisors and whether a span reads any unit's clocks (span()).
  WidthDivider pipes_, bus_;
  bool timed_span_units_ = false;
  bool trace_spans_ = false;  // request_order with the tracer
  // span() on the default board: powers of two, no unit's clocks, no bursts, request order with
  // the tracer, words counted; any_span() for everything else.
  bool fast_span_ = false, any_span_only_ = false;
  int pipe_shift_ = 0, bus_shift_ = 0;
  __attribute__((noinline)) void any_span(const core::Span& s, const core::PixelState& ps, const chip::SpanWork& w);
  // The clocks unit u counted since they were last read.
  uint64_t clocks_since(int u) {
    const uint64_t now = timed_[u]->clocks();
    const uint64_t d = now - clocks_seen_[u];
    clocks_seen_[u] = now;
    return d;
  }
  std::array<const TimedUnit*, kUnitCount> timed_{};
  std::array<uint64_t, kUnitCount> clocks_seen_{};
  const TimedUnit* fog_timed_ = nullptr;
  uint64_t fog_seen_ = 0, fog_busy_ = 0;
  const TimedUnit* resolve_timed_ = nullptr;
  uint64_t resolve_seen_ = 0, resolve_busy_ = 0;
  // Bursts (record_bursts): the controller's geometry. For bursts and ranges: where the draw's
  // index and vertex streams have got to (the recorder sees fetch counts, not addresses).
  bool bursts_ = false;
  mem::MemCtlConfig mc_;
  uint32_t index_at_ = 0, vertex_at_ = 0;
  uint64_t batch_index_bytes_ = 0;
};

}  // namespace rg1::sc
