#include "rtl_model/sc/work_recorder.h"

#include <algorithm>
#include <utility>

#include "rtl_model/sc/cost_model.h"

namespace rg1::sc {

using namespace rg1::regs;

namespace {
constexpr uint32_t kVertexBytes = 24;  // position and normal, float32 each
uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }
}  // namespace

WorkRecorder::WorkRecorder(const TimingConfig& cfg, const chip::CommandProcessor& cp)
    : cfg_(cfg), cp_(cp), pages_(cfg.memory), tracer_(cfg.memory), traces_(tracer_.usable()) {}

void WorkRecorder::record_bursts(const mem::MemCtlConfig* mc) {
  bursts_ = mc != nullptr;
  if (mc) mc_ = *mc;
}

void WorkRecorder::bursts(Client c, bool write, uint32_t addr, uint64_t bytes) {
  mem::split_bursts(port_of(c), write, addr, static_cast<uint32_t>(bytes), mc_, cur_.bursts);
}

void WorkRecorder::start_draw(uint32_t draw_number, uint32_t indices) {
  draw_ = draw_number;
  out_.clear();
  // A batch closes every batch_triangles input triangles and at the draw's end; a draw larger
  // than the cap grows the list from there as before.
  constexpr size_t kMaxReserved = 4096;
  const size_t batches = indices / 3 / (cfg_.batch_triangles ? cfg_.batch_triangles : 1) + 1;
  out_.reserve(std::min(batches, kMaxReserved));
  cur_ = WorkBatch{};
  cur_.draw = draw_;
  tracer_.discard();
}

void WorkRecorder::draw_begin(const chip::DrawState& ds) {
  per_vertex_ = vertex_cycles(cfg_.cost, ds.tnl);
  // The planes setup computes, as the core's plane_count: colour and Z; the fog amount with
  // per-vertex fog; the eye-distance planes (Q, DQ) with per-pixel fog.
  planes_ = ds.setup.fog_per_pixel ? core::kPlaneCount : ds.setup.fog_per_vertex ? core::kPlaneFog + 1 : core::kPlaneZ + 1;
  index_bytes_ = ib_format::WIDTH.get(cp_.reg(IB_FORMAT)) == static_cast<uint32_t>(ib_format::Width::U32) ? 4 : 2;
  // NEVER and ALWAYS decide without the stored depth, so the Z unit does not read it.
  depth_read_ = ds.pixel.depth_test && ds.pixel.depth_func != core::DepthFunc::Never &&
                ds.pixel.depth_func != core::DepthFunc::Always;
  // The interpolator walks each piece once per sample offset, each walk with its own set-up.
  walks_ = ds.aa ? static_cast<uint32_t>(ds.pattern.count) : 1;
  zb_ = core::depth_bytes(ds.pixel.z24);
  cb_ = core::color_bytes(ds.pixel.rgb565);
  pipes_ = WidthDivider(cfg_.pixel_pipes);
  bus_ = WidthDivider(cfg_.memory.bus_bytes);
  timed_span_units_ = timed_[kZunit] || timed_[kColor];
  trace_spans_ = traces_ && cfg_.memory.request_order != 0;
  auto pow2 = [](uint32_t v) { return v != 0 && (v & (v - 1)) == 0; };
  fast_span_ = !any_span_only_ && pow2(cfg_.pixel_pipes) && pow2(cfg_.memory.bus_bytes) && !timed_[kRaster] && !timed_span_units_ &&
               !fog_timed_ && !bursts_ && trace_spans_ && cfg_.memory.span_words != 0;
  pipe_shift_ = pow2(cfg_.pixel_pipes) ? __builtin_ctz(cfg_.pixel_pipes) : 0;
  bus_shift_ = pow2(cfg_.memory.bus_bytes) ? __builtin_ctz(cfg_.memory.bus_bytes) : 0;
  for (int u = 0; u < kUnitCount; ++u)
    if (timed_[u]) clocks_seen_[u] = timed_[u]->clocks();
  index_at_ = cp_.reg(IB_BASE);
  vertex_at_ = cp_.reg(VB_BASE);
  if (fog_timed_) fog_seen_ = fog_timed_->clocks();
}

void WorkRecorder::span(const core::Span& s, const core::PixelState& ps, const chip::SpanWork& w) {
  if (!fast_span_) return any_span(s, ps, w);
  // any_span() on the default board's path (draw_begin()): the cost models' cycles, shifts for
  // the divisions, no unit with its own clocks, the words counted, the accesses followed by the
  // tracer, no bursts. (The rtl fidelity's units with clocks take any_span().)
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const CostParams& p = cfg_.cost;
  const int pipe_shift = pipe_shift_;
  const uint64_t up = cfg_.pixel_pipes - 1;  // rounds up to whole cycles
  cur_.cycles[kRaster] += p.raster_per_span + ((n + up) >> pipe_shift);
  uint64_t z = p.z_per_span + ((uint64_t{p.z_per_sample} * n + up) >> pipe_shift);
  if (w.written) cur_.cycles[kColor] += p.color_per_span + ((uint64_t{p.color_per_sample} * w.written + up) >> pipe_shift);
  if (ps.fog) {
    const uint64_t fog = p.fog_per_span + ((uint64_t{p.fog_per_sample} * n + up) >> pipe_shift);
    fog_busy_ += fog;
    if (fog > z) z = fog;
  }
  cur_.cycles[kZunit] += z;
  const uint32_t y = static_cast<uint32_t>(s.y), x0 = static_cast<uint32_t>(s.x0);
  const int bus_shift = bus_shift_;
  if (depth_read_ || w.z_writes) {
    const uint32_t zaddr = ps.depth_base + y * ps.depth_pitch + x0 * zb_, zlen = n * zb_;
    const uint64_t zwords = zlen ? ((uint64_t{zaddr} + zlen - 1) >> bus_shift) - (zaddr >> bus_shift) + 1 : 0;
    if (depth_read_) {
      cur_.mem[kZRead].bytes += zlen;
      if (draw_order_pages_) cur_.mem[kZRead].row_misses += pages_.touch(zaddr, zlen);
      cur_.mem[kZRead].words += zwords;
      tracer_.access(1, kZRead, zaddr, zlen);
    }
    if (w.z_writes) {
      cur_.mem[kZWrite].bytes += uint64_t{w.z_writes} * zb_;
      if (draw_order_pages_) cur_.mem[kZWrite].row_misses += pages_.touch(zaddr, zlen);
      cur_.mem[kZWrite].words += zwords;
      tracer_.access(1, kZWrite, zaddr, zlen);
    }
  }
  if (w.written) {
    const uint32_t caddr = ps.color_base + y * ps.color_pitch + x0 * cb_, clen = n * cb_;
    cur_.mem[kColorWrite].bytes += uint64_t{w.written} * cb_;
    if (draw_order_pages_) cur_.mem[kColorWrite].row_misses += pages_.touch(caddr, clen);
    if (clen) cur_.mem[kColorWrite].words += ((uint64_t{caddr} + clen - 1) >> bus_shift) - (caddr >> bus_shift) + 1;
    tracer_.access(2, kColorWrite, caddr, clen);
  }
}

void WorkRecorder::any_span(const core::Span& s, const core::PixelState& ps, const chip::SpanWork& w) {
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const CostParams& p = cfg_.cost;
  // The cost model's cycles for the span's units, each replaced by the clocks of a unit that
  // keeps its own time. An interpolator that keeps its own time walks the whole triangle before
  // its first span is shaded: its clocks are read per triangle (triangle()), none here.
  if (!timed_[kRaster]) cur_.cycles[kRaster] += p.raster_per_span + pipe_cycles(pipes_, 1, n);
  uint64_t z = p.z_per_span + pipe_cycles(pipes_, p.z_per_sample, n);
  uint64_t color = w.written ? p.color_per_span + pipe_cycles(pipes_, p.color_per_sample, w.written) : 0;
  if (timed_span_units_) {
    if (timed_[kZunit]) z = clocks_since(kZunit);
    if (timed_[kColor]) color = clocks_since(kColor);
  }
  // The fog unit computes every sample's amount beside the Z unit, in its stage, which takes the
  // longer of the two.
  if (ps.fog) {
    uint64_t fog = p.fog_per_span + pipe_cycles(pipes_, p.fog_per_sample, n);
    if (fog_timed_) {
      const uint64_t now = fog_timed_->clocks();
      fog = now - fog_seen_;
      fog_seen_ = now;
    }
    fog_busy_ += fog;
    if (fog > z) z = fog;
  }
  cur_.cycles[kZunit] += z;
  cur_.cycles[kColor] += color;
  // The span's bursts in the order the back end issues them: read the Z run, write it back,
  // write the colour run. Writes of a partly failing span still open the span's rows.
  const uint32_t y = static_cast<uint32_t>(s.y), x0 = static_cast<uint32_t>(s.x0);
  // With span_words each burst costs the bus words it covers (a write: the span's whole run);
  // the Z read and the Z write cover the same run.
  const bool words = cfg_.memory.span_words != 0;
  if (depth_read_ || w.z_writes) {
    const uint32_t zaddr = ps.depth_base + y * ps.depth_pitch + x0 * zb_, zlen = n * zb_;
    const uint64_t zwords = words ? bus_words(bus_, zaddr, zlen) : 0;
    if (depth_read_) {
      cur_.mem[kZRead].bytes += zlen;
      cur_.mem[kZRead].row_misses += touch(zaddr, zlen);
      cur_.mem[kZRead].words += zwords;
      if (bursts_) bursts(kZRead, false, zaddr, zlen);
      span_range(1, kZRead, zaddr, zlen);
    }
    if (w.z_writes) {
      cur_.mem[kZWrite].bytes += uint64_t{w.z_writes} * zb_;
      cur_.mem[kZWrite].row_misses += touch(zaddr, zlen);
      cur_.mem[kZWrite].words += zwords;
      if (bursts_) bursts(kZWrite, true, zaddr, zlen);
      span_range(1, kZWrite, zaddr, zlen);
    }
  }
  if (w.written) {
    const uint32_t caddr = ps.color_base + y * ps.color_pitch + x0 * cb_, clen = n * cb_;
    cur_.mem[kColorWrite].bytes += uint64_t{w.written} * cb_;
    cur_.mem[kColorWrite].row_misses += touch(caddr, clen);
    if (words) cur_.mem[kColorWrite].words += bus_words(bus_, caddr, clen);
    if (bursts_) bursts(kColorWrite, true, caddr, clen);
    span_range(2, kColorWrite, caddr, clen);
  }
}

void WorkRecorder::triangle(const chip::TriangleWork& t) {
  cur_.cycles[kTnl] += tnl_cycles(cfg_.cost, t, per_vertex_);
  if (const TimedUnit* su = timed_[kSetup]) {
    // The clipper stays C++ and keeps its cost model's share; the pieces take the RTL's clocks.
    const uint64_t now = su->clocks();
    cur_.cycles[kSetup] += clip_cycles(cfg_.cost, t) + (now - clocks_seen_[kSetup]);
    clocks_seen_[kSetup] = now;
  } else {
    cur_.cycles[kSetup] += setup_cycles(cfg_.cost, t, planes_);
  }
  if (const TimedUnit* r = timed_[kRaster]) {
    // The RTL's clocks for every piece's walks, covered samples or not.
    const uint64_t now = r->clocks();
    cur_.cycles[kRaster] += now - clocks_seen_[kRaster];
    clocks_seen_[kRaster] = now;
  } else {
    cur_.cycles[kRaster] += raster_walk_cycles(cfg_.cost, t, walks_);
  }
  cur_.mem[kVertex].bytes += uint64_t{t.indices} * index_bytes_ + uint64_t{t.shaded} * kVertexBytes;
  batch_index_bytes_ += uint64_t{t.indices} * index_bytes_;
  if (++cur_.triangles >= cfg_.batch_triangles) close_batch(false);
}

void WorkRecorder::draw_end() { close_batch(true); }

void WorkRecorder::close_batch(bool last) {
  // Index and vertex fetches stream through the buffers: one row opening per row's worth.
  MemTraffic& v = cur_.mem[kVertex];
  v.row_misses = ceil_div(v.bytes, cfg_.memory.row_bytes);
  // The batch's fetches as the two streams they come from, indices then vertices, each going on
  // where the previous batch of the draw stopped.
  const MemoryParams& m = cfg_.memory;
  const uint64_t vertex_bytes = v.bytes - batch_index_bytes_;
  const uint32_t ib = static_cast<uint32_t>(batch_index_bytes_), vb = static_cast<uint32_t>(vertex_bytes);
  if (bursts_) {
    bursts(kVertex, false, index_at_, ib);
    bursts(kVertex, false, vertex_at_, vb);
  }
  range(cur_, kVertex, index_at_, ib);
  range(cur_, kVertex, vertex_at_, vb);
  end_ranges(cur_);
  if (m.span_words) v.words = bus_words(m, index_at_, ib) + bus_words(m, vertex_at_, vb);
  index_at_ += ib;
  vertex_at_ += vb;
  batch_index_bytes_ = 0;
  cur_.last = last;
  // The next batch of the draw is likely as long as this one: its vectors start at this size
  // instead of growing from empty span by span.
  const size_t n_ranges = cur_.ranges.size(), n_bursts = cur_.bursts.size();
  out_.push_back(std::move(cur_));
  cur_ = WorkBatch{};
  cur_.draw = draw_;
  if (!last) {
    cur_.ranges.reserve(n_ranges);
    cur_.bursts.reserve(n_bursts);
  }
}

WorkBatch WorkRecorder::clear_batch(uint32_t what) {
  const chip::DrawState ds = cp_.decode_draw_state();
  WorkBatch b;
  b.last = true;
  tracer_.discard();  // a clear comes between draws: nothing is under way
  const uint32_t w = static_cast<uint32_t>(ds.setup.width), h = static_cast<uint32_t>(ds.setup.height);
  const uint32_t planes = static_cast<uint32_t>(ds.pattern.count);
  // A clear fills whole memory words, one per cycle: the fill rate is the memory's.
  if (cmd_clear::COLOR.get(what)) {
    const uint32_t bytes = w * core::color_bytes(ds.pixel.rgb565) * (ds.aa ? h * planes : h);
    b.mem[kColorWrite] = {bytes, touch(ds.pixel.color_base, bytes), words_of(ds.pixel.color_base, bytes)};
    b.cycles[kColor] = ceil_div(bytes, cfg_.memory.bus_bytes);
    if (bursts_) mem::split_bursts(mem::kPortColorWrite, true, ds.pixel.color_base, bytes, mc_, b.bursts);
    range(b, kColorWrite, ds.pixel.color_base, bytes);
  }
  if (cmd_clear::DEPTH.get(what)) {
    const uint32_t bytes = w * core::depth_bytes(ds.pixel.z24) * h * planes;
    b.mem[kZWrite] = {bytes, touch(ds.pixel.depth_base, bytes), words_of(ds.pixel.depth_base, bytes)};
    b.cycles[kZunit] = ceil_div(bytes, cfg_.memory.bus_bytes);
    if (bursts_) mem::split_bursts(mem::kPortZWrite, true, ds.pixel.depth_base, bytes, mc_, b.bursts);
    range(b, kZWrite, ds.pixel.depth_base, bytes);
  }
  end_ranges(b);
  return b;
}

bool WorkRecorder::resolve_batch(const chip::WorkItem& w, WorkBatch& b) {
  if (w.resolved_pixels == 0) return false;
  const chip::DrawState ds = cp_.decode_draw_state();
  const uint32_t cb = core::color_bytes(ds.pixel.rgb565);
  const uint64_t samples = uint64_t{w.resolved_pixels} * static_cast<uint64_t>(ds.pattern.count);
  b = WorkBatch{};
  b.last = true;
  tracer_.discard();  // a resolve comes between draws: nothing is under way
  // Colour write reads one sample a cycle per pipe and writes the pixel; sample planes and the
  // output stream through memory a row at a time. A box filter reads every sample; quincunx
  // reads the centre and two corners a pixel, sharing the other corner pair with the pixel
  // before it, so a row start reads two more (rg1_resolve.sv, docs/rtl.md).
  const bool quincunx =
      static_cast<core::AaMode>(fb_format::AA.get(cp_.reg(FB_FORMAT))) == core::AaMode::Quincunx;
  const uint64_t reads = quincunx ? 3 * uint64_t{w.resolved_pixels} + 2 * static_cast<uint64_t>(ds.setup.height)
                                  : samples;
  uint64_t cycles = pipe_cycles(1, reads, cfg_.pixel_pipes) + cfg_.cost.resolve_per_frame;
  if (resolve_timed_) {
    // The processor has just resolved through the unit: its clocks since the last resolve.
    const uint64_t now = resolve_timed_->clocks();
    cycles = now - resolve_seen_;
    resolve_seen_ = now;
  }
  resolve_busy_ += cycles;
  b.cycles[kColor] = cycles;
  b.mem[kColorRead] = {samples * cb, ceil_div(samples * cb, cfg_.memory.row_bytes)};
  const uint64_t out = uint64_t{w.resolved_pixels} * cb;
  b.mem[kColorWrite] = {out, ceil_div(out, cfg_.memory.row_bytes)};
  const bool ranges = cfg_.memory.request_order != 0;
  if (bursts_ || ranges || cfg_.memory.span_words) {
    // Row by row: each sample plane's run of the row, then the resolved row, written to the
    // buffer the swap shows (the one the processor resolved into).
    const uint32_t w_px = static_cast<uint32_t>(ds.setup.width), h = static_cast<uint32_t>(ds.setup.height);
    const uint32_t out_base = cp_.reg(COLOR_BASE + 4 * cp_.front_buffer()), out_pitch = cp_.reg(COLOR_STRIDE);
    for (uint32_t y = 0; y < h; ++y) {
      for (int s = 0; s < ds.pattern.count; ++s) {
        const uint32_t at = ds.pixel.color_base + static_cast<uint32_t>(s) * ds.color_plane_bytes + y * ds.pixel.color_pitch;
        if (bursts_) mem::split_bursts(mem::kPortColorRead, false, at, w_px * cb, mc_, b.bursts);
        range(b, kColorRead, at, w_px * cb);
        b.mem[kColorRead].words += words_of(at, w_px * cb);
      }
      if (bursts_) mem::split_bursts(mem::kPortColorWrite, true, out_base + y * out_pitch, w_px * cb, mc_, b.bursts);
      range(b, kColorWrite, out_base + y * out_pitch, w_px * cb);
      b.mem[kColorWrite].words += words_of(out_base + y * out_pitch, w_px * cb);
    }
  }
  end_ranges(b);
  return true;
}

MemTraffic WorkRecorder::host_write(uint32_t offset, uint32_t bytes) {
  return {bytes, touch(offset, bytes), words_of(offset, bytes)};
}

}  // namespace rg1::sc
