// The command processor: executes command-FIFO entries in order against the chip's state
// registers, video memory and the functional cores. It has no notion of time; the functional
// chip calls it directly and the timing model (rtl_model/sc) charges cycles around it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rtl_model/chip/host_if.h"
#include "rtl_model/chip/work_observer.h"
#include "rtl_model/core/clip.h"
#include "rtl_model/core/counters.h"
#include "rtl_model/core/memory.h"
#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster_if.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/core/samples.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/core/tnl.h"

namespace rg1::chip {

// Work a command caused, for cost models and traces (the functional result is in memory).
struct WorkItem {
  enum Kind : uint8_t { kState, kMemWrite, kClear, kDraw, kSwap, kFence } kind = kState;
  uint32_t vertices_shaded = 0, cache_hits = 0, triangles = 0, spans = 0, samples = 0;
  uint32_t bytes_cleared = 0, resolved_pixels = 0, swap_interval = 0;
};

// The render state a draw snapshots from the registers, decoded once per draw so later
// register writes cannot change work in flight.
struct DrawState {
  core::TnlState tnl;
  core::SetupState setup;
  core::PixelState pixel;  // bases of sample plane 0
  core::SamplePattern pattern;
  bool aa = false;
  uint32_t depth_plane_bytes = 0, color_plane_bytes = 0;
  bool fog = false;
};

// Post-T&L vertex cache: a small FIFO of recently shaded indices, as T&L chips of the period
// kept, so shared vertices of an indexed mesh are transformed and lit once. A hit returns the
// very vertex a miss would compute, so the size changes work and time, never the image.
class VertexCache {
 public:
  explicit VertexCache(uint32_t entries);  // entries >= 1
  const core::ClipVertex* find(uint32_t index) const;
  // find() when the slot `index` was last inserted at is known: the cache's tags are unique, so
  // the index is held at that slot or nowhere.
  const core::ClipVertex* find_at(uint32_t slot, uint32_t index) const {
    return slot < used_ && tag_[slot] == index ? &data_[slot] : nullptr;
  }
  uint32_t next_slot() const { return static_cast<uint32_t>(next_); }  // where insert() puts the next one
  // `w` is the vertex's window transform (core::to_window on the draw's target), which window()
  // returns for a vertex find() or insert() gave: setup then transforms a shared vertex once, not
  // once per triangle corner.
  const core::ClipVertex& insert(uint32_t index, const core::ClipVertex& v, const core::WindowVertex& w);
  // insert() of a vertex someone else keeps (the ShadedVertexMemo): only its tag moves, so the
  // hits and the evictions are insert()'s, and find_at() or find() must not be asked for its data.
  void insert_tag(uint32_t index);
  bool holds_at(uint32_t slot, uint32_t index) const { return slot < used_ && tag_[slot] == index; }
  void clear() { used_ = next_ = 0; }
  const core::WindowVertex& window(const core::ClipVertex* held) const { return win_[static_cast<size_t>(held - data_.data())]; }

 private:
  std::vector<uint32_t> tag_;
  std::vector<core::ClipVertex> data_;
  std::vector<core::WindowVertex> win_;
  size_t used_ = 0, next_ = 0;
};

// Every vertex one draw has shaded, by index. T&L is a pure function of the draw's state and
// the vertex, so a vertex the FIFO cache above has evicted comes out the same when it misses
// again: the simulator shades it once and the cache's tags still decide what counts (and what
// the timing models charge) as shaded. Only valid while the draw cannot write its own vertex
// buffer, which the command processor checks per draw.
class ShadedVertexMemo {
 public:
  static constexpr uint32_t kMaxIndex = 1u << 21;  // larger indices are shaded at every miss
  void begin_draw(bool enabled);
  const core::ClipVertex* find(uint32_t index) const {
    return on_ && index < e_.size() && e_[index].draw == draw_ ? &e_[index].v : nullptr;
  }
  // Whether insert() keeps this index: then a vertex find() does not know is not in the FIFO
  // cache either (the cache starts each draw empty, and every vertex it takes the memo keeps).
  bool keeps(uint32_t index) const { return on_ && index < kMaxIndex; }
  // `cache_slot` is where the FIFO cache put it; `w` is its window transform, which window()
  // returns (the caller's business, kept alongside).
  // Keeps `v` and returns the memo's copy, or nullptr when the memo does not keep it (memo off,
  // index too large). The copy stays where it is until the next insert(), which may move it.
  // `code` is its clip outcode (core::Clipper::outcode), which clip_code() returns.
  const core::ClipVertex* insert(uint32_t index, const core::ClipVertex& v, uint32_t cache_slot,
                                 const core::WindowVertex& w = {}, uint32_t code = 0);
  uint32_t clip_code(uint32_t index) const { return e_[index].code; }

  // Shading ahead of the triangle loop (CommandProcessor::shade_ahead): a vertex T&L'd in lanes
  // before the loop's first miss of its index, held apart from what find() knows until the miss
  // commits it, so find(), the cache's tags and every counter move as without it. T&L is a
  // pure function of the draw's state and the vertex, so a vertex shaded ahead and never
  // committed (its triangle faulted first) changes nothing either.
  bool ahead(uint32_t index) const { return on_ && index < e_.size() && e_[index].ahead == draw_; }
  // Neither find() nor ahead() knows it (for an index keeps() takes): one look in a dense array
  // of stamps, since shade_ahead() asks it of every index it reads.
  bool unseen(uint32_t index) const { return index >= seen_.size() || seen_[index] != draw_; }
  // Marks `index` as shaded ahead (keeps(index) must hold); its vertex is written through
  // ahead_vertex(), which, like vertex(), a later mark_ahead() or insert() may move.
  void mark_ahead(uint32_t index);
  core::ClipVertex& ahead_vertex(uint32_t index) { return e_[index].v; }
  // insert() of the vertex shaded ahead.
  const core::ClipVertex* commit(uint32_t index, uint32_t cache_slot, const core::WindowVertex& w, uint32_t code);
  // The vertex find() returned, again (after an insert() that may have moved it).
  const core::ClipVertex& vertex(uint32_t index) const { return e_[index].v; }
  const core::WindowVertex& window(uint32_t index) const { return e_[index].w; }
  // The cache slot of a vertex find() returned.
  uint32_t cache_slot(uint32_t index) const { return e_[index].slot; }
  void set_cache_slot(uint32_t index, uint32_t slot) { e_[index].slot = slot; }

 private:
  struct Entry {
    core::ClipVertex v;
    core::WindowVertex w;
    uint32_t draw = 0;  // the draw that shaded v
    uint32_t slot = 0;  // the FIFO cache's slot it was last inserted at
    uint32_t code = 0;  // its clip outcode
    uint32_t ahead = 0;  // the draw that shaded v ahead of its first miss
  };
  void grow(uint32_t index);  // to hold `index`
  std::vector<Entry> e_;
  std::vector<uint32_t> seen_;  // e_[i].draw or e_[i].ahead is draw_ iff seen_[i] is draw_
  uint32_t draw_ = 0;
  bool on_ = false;
};

class CommandProcessor {
 public:
  static constexpr uint32_t kDefaultVertexCacheEntries = 16;
  explicit CommandProcessor(uint32_t memory_bytes, int color_bias_lsb = 0,
                            uint32_t vertex_cache_entries = kDefaultVertexCacheEntries);

  WorkItem execute(const regs::RegInfo* reg, const Command& c);
  // execute() of a memory-aperture command (c.addr = MEMORY_BASE + offset), whose WorkItem is
  // always kMemWrite.
  void write_memory(uint32_t offset, uint32_t data) {
    if (!mem_.write32(offset, data)) ++memory_faults_;
  }

  uint32_t reg(uint32_t addr) const { return state_[addr / 4]; }
  float reg_f(uint32_t addr) const;
  core::VideoMemory& memory() { return mem_; }
  const core::VideoMemory& memory() const { return mem_; }
  core::Counters& counters() { return cnt_; }
  const core::Counters& counters() const { return cnt_; }
  uint32_t front_buffer() const { return front_; }
  uint32_t fence_done() const { return fence_done_; }
  uint32_t memory_faults() const { return memory_faults_; }
  DrawState decode_draw_state() const;
  // Replaces C++ cores with other implementations (the verilated RTL); a null slot is the core.
  // Not owned.
  void set_units(const core::PixelUnits& u) { units_ = u; }
  // Off: every vertex is shaded at its miss by the scalar transform_and_light(), the reference
  // the lanes of shade_ahead() are held to (ChipShadeAhead.*).
  void set_shade_ahead(bool on) { shade_ahead_on_ = on; }
  // Receives the per-triangle and per-span work of every later draw; nullptr to stop.
  void set_observer(WorkObserver* o) { observer_ = o; }

 private:
  void clear(uint32_t what, WorkItem& w);
  void draw(uint32_t count, WorkItem& w);
  void swap(uint32_t interval, WorkItem& w);
  // A BUFFER_COUNT write renumbers the flip chain from the buffer on display: it stays on
  // display if it is one of the new buffers (buffer 0 is shown otherwise) and drawing goes to
  // the next one.
  void restart_flip_chain(uint32_t buffers);
  void resolve(WorkItem& w);
  void raster_triangle(const DrawState& ds, const core::ClipVertex& a, const core::ClipVertex& b,
                       const core::ClipVertex& c, const float* flat, WorkItem& w, TriangleWork& tw,
                       const core::WindowVertex* win = nullptr);  // win: to_window() of a, b, c, if known
  SpanWork span_counts() const;
  bool fetch_vertex(uint32_t index, core::VertexIn& v);
  // Reads the draw's indices from position `from` (below `end`) on and T&Ls, four to a lane
  // group, the next vertices the memo keeps but has neither shaded nor shaded ahead; returns the
  // position after the last index read.
  uint32_t shade_ahead(const DrawState& ds, const core::TnlLighting& lit, uint32_t from, uint32_t end);

  std::vector<uint32_t> state_;  // FIFO register words, indexed by address / 4
  core::VideoMemory mem_;
  core::Counters cnt_;
  uint32_t front_ = 0, back_ = 1;
  uint32_t fence_done_ = 0;
  uint32_t memory_faults_ = 0;
  int color_bias_lsb_ = 0;  // fault injection (core::PixelState::color_bias_lsb)
  core::PixelUnits units_;
  std::vector<core::RasterSpan> raster_spans_;  // one triangle's spans from units_.raster (reused)
  WorkObserver* observer_ = nullptr;
  VertexCache vertex_cache_;
  ShadedVertexMemo shaded_;
  bool shade_ahead_on_ = true;
  // Scratch kept across triangles, since a fresh one is zeroed: the clipper's output (720
  // bytes) and the set-up triangle (about 600).
  core::ClipPolygon clip_poly_;
  core::Triangle tri_;
  core::SetupInput setup_in_;  // setup_triangle()'s scratch, kept: a fresh one is zeroed (200 bytes)
};

}  // namespace rg1::chip
