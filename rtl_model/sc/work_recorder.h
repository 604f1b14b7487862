// Turns what the command processor reports while it executes a command into costed work
// batches for the pipeline units: the bridge between the functional result (exact, in memory)
// and the timing (cycles per unit and bytes per memory client).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rtl_model/chip/command_processor.h"
#include "rtl_model/mem/memctl_if.h"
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
  void start_draw(uint32_t draw_number);

  // One batch for CMD_CLEAR, from the framebuffer state it clears.
  WorkBatch clear_batch(uint32_t what);
  // One batch for the AA resolve a SWAP performed, or none (false) without AA.
  bool resolve_batch(const chip::WorkItem& w, WorkBatch& b);
  // Traffic of one host write through the memory aperture.
  MemTraffic host_write(uint32_t offset, uint32_t bytes);
  // A unit that keeps its own time (the verilated RTL): its clock count, read around each span
  // (the interpolator's around each input triangle), replaces that unit's cost model. Clears and resolves stay on the cost model. Not owned;
  // nullptr returns the unit to the cost model.
  void use_unit_clocks(Unit u, const TimedUnit* t) { timed_[u] = t; }
  // With a pin-level memory model: every batch also carries its bursts (WorkBatch::bursts), cut
  // for `mc` (copied; nullptr: none, the arithmetic path's default).
  void record_bursts(const mem::MemCtlConfig* mc);

  void draw_begin(const chip::DrawState& ds) override;
  void span(const core::Span& s, const core::PixelState& ps, const chip::SpanWork& w) override;
  void triangle(const chip::TriangleWork& t) override;
  void draw_end() override;

 private:
  void close_batch(bool last);
  void bursts(Client c, bool write, uint32_t addr, uint64_t bytes);

  const TimingConfig& cfg_;
  const chip::CommandProcessor& cp_;
  DramPages pages_;
  std::vector<WorkBatch> out_;
  WorkBatch cur_;
  uint32_t draw_ = 0;
  uint32_t per_vertex_ = 0;
  int planes_ = 0;
  uint32_t index_bytes_ = 2;
  bool depth_read_ = true;
  uint32_t zb_ = 2, cb_ = 4;
  std::array<const TimedUnit*, kUnitCount> timed_{};
  std::array<uint64_t, kUnitCount> clocks_seen_{};
  // Bursts (record_bursts): the controller's geometry, and where the draw's index and vertex
  // streams have got to (the recorder sees fetch counts, not addresses).
  bool bursts_ = false;
  mem::MemCtlConfig mc_;
  uint32_t index_at_ = 0, vertex_at_ = 0;
  uint64_t batch_index_bytes_ = 0;
};

}  // namespace rg1::sc
