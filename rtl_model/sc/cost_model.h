// The cost models: how many core cycles each unit spends on the work the command processor
// reported, and how long the SDRAM takes to move a client's traffic. Plain C++, no kernel, so
// the arithmetic is tested on its own (docs/timing.md explains every term).
#pragma once

#include <cstdint>

#include "rtl_model/chip/work_observer.h"
#include "rtl_model/core/tnl.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/work_batch.h"

namespace rg1::sc {

// T&L cycles for one vertex under the draw's state: fixed transform work plus each enabled
// light by kind, the specular term only when the material has one, and per-vertex fog.
uint32_t vertex_cycles(const CostParams& p, const core::TnlState& s);

uint64_t tnl_cycles(const CostParams& p, const chip::TriangleWork& t, uint32_t per_vertex);
// The clipper's share of setup_cycles(): the clip test and, for a cut triangle, clipping. With
// an RTL setup unit the pieces' work is its clocks and only this stays a cost model.
uint64_t clip_cycles(const CostParams& p, const chip::TriangleWork& t);
uint64_t setup_cycles(const CostParams& p, const chip::TriangleWork& t, int planes);

// a / d for the memory's widths and burst lengths and the pixel pipes, which are powers of two
// on every board the tunables allow: a shift then (these run several times a span), a division
// otherwise.
inline uint64_t div_width(uint64_t a, uint32_t d) {
  return d != 0 && (d & (d - 1)) == 0 ? a >> __builtin_ctz(d) : a / d;
}

// div_width() by one divisor, its shift found once: for the per-span terms, whose divisors (the
// pixel pipes, the bus width) stay put for a draw.
class WidthDivider {
 public:
  explicit WidthDivider(uint32_t d = 1)
      : d_(d), shift_(d != 0 && (d & (d - 1)) == 0 ? __builtin_ctz(d) : -1) {}
  uint64_t operator()(uint64_t a) const { return shift_ >= 0 ? a >> shift_ : a / d_; }
  uint32_t divisor() const { return d_; }

 private:
  uint32_t d_;
  int shift_;
};

// Samples spread over the pixel pipes: the busiest pipe sets the time.
inline uint64_t pipe_cycles(uint64_t per_sample, uint64_t samples, uint32_t pipes) {
  return div_width(per_sample * samples + pipes - 1, pipes);
}
inline uint64_t raster_span_cycles(const CostParams& p, uint32_t samples, uint32_t pipes) {
  return p.raster_per_span + pipe_cycles(1, samples, pipes);
}

// The interpolator's cycles for one input triangle beyond its spans' samples: each walk's set-up
// and the rows walked with the sample stepper idle, less the set-up that does not show
// (chip::WalkClock; never more than all of it).
inline uint64_t raster_walk_cycles(const CostParams& p, const chip::TriangleWork& t, uint32_t walks) {
  const uint64_t all = uint64_t{p.raster_per_triangle} * t.rasterized * walks + uint64_t{p.raster_per_row} * t.idle_rows;
  return all - (t.hidden_setup < all ? t.hidden_setup : all);
}

// Cycles (of the memory clock) the SDRAM is occupied by some traffic: its bus words (counted per
// burst, or else its bytes at the bus width), rounded up to whole bursts, plus row openings.
inline uint64_t memory_cycles(const MemoryParams& m, const MemTraffic& t) {
  const uint64_t beats = t.words ? t.words : div_width(t.bytes + m.bus_bytes - 1, m.bus_bytes);
  const uint32_t burst = m.burst_length ? m.burst_length : 1;
  return div_width(beats + burst - 1, burst) * burst + t.row_misses * m.row_miss_cycles;
}
// pipe_cycles() and bus_words() with their divisions found once.
inline uint64_t pipe_cycles(const WidthDivider& pipes, uint64_t per_sample, uint64_t samples) {
  return pipes(per_sample * samples + pipes.divisor() - 1);
}
inline uint64_t bus_words(const WidthDivider& bus, uint32_t addr, uint32_t len) {
  return len == 0 ? 0 : bus(uint64_t{addr} + len - 1) - bus(addr) + 1;
}
// Bus words a burst over bytes [addr, addr + len) occupies.
inline uint64_t bus_words(const MemoryParams& m, uint32_t addr, uint32_t len) {
  if (len == 0) return 0;
  return div_width(uint64_t{addr} + len - 1, m.bus_bytes) - div_width(addr, m.bus_bytes) + 1;
}

}  // namespace rg1::sc
