#include "rtl_model/chip/command_processor.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "rtl_model/chip/walk_clock.h"
#include "rtl_model/core/clip.h"
#include "rtl_model/core/color.h"
#include "rtl_model/core/features.h"
#include "rtl_model/core/raster.h"
#include "rtl_model/core/resolve_unit.h"
#include "rtl_model/core/setup_if.h"
#include "rtl_model/core/span_kernel.h"

namespace rg1::chip {

using namespace rg1::regs;
using core::ClipVertex;

namespace {

// Reports an input triangle to the observer on every way out of the draw loop's body.
class TriangleReport {
 public:
  TriangleReport(WorkObserver* o, const TriangleWork& t) : o_(o), t_(t) {}
  TriangleReport(const TriangleReport&) = delete;
  TriangleReport& operator=(const TriangleReport&) = delete;
  ~TriangleReport() {
    if (o_) o_->triangle(t_);
  }

 private:
  WorkObserver* o_;
  const TriangleWork& t_;
};

core::V3 v3(const CommandProcessor& cp, uint32_t addr) {
  return {cp.reg_f(addr), cp.reg_f(addr + 4), cp.reg_f(addr + 8)};
}

}  // namespace

CommandProcessor::CommandProcessor(uint32_t memory_bytes, int color_bias_lsb, uint32_t vertex_cache_entries)
    // Up to the last register (the table is sorted by address), not the whole 64 KiB window:
    // the host interface passes only mapped addresses on.
    : state_(kRegTable[kRegTableSize - 1].addr / 4 + 1, 0), mem_(memory_bytes), color_bias_lsb_(color_bias_lsb), vertex_cache_(vertex_cache_entries) {
  for (uint32_t i = 0; i < kRegTableSize; ++i) state_[kRegTable[i].addr / 4] = kRegTable[i].reset;
}

VertexCache::VertexCache(uint32_t entries) : tag_(entries), data_(entries), win_(entries) {
  if (entries == 0) throw std::invalid_argument("vertex cache needs at least one entry");
}

const ClipVertex* VertexCache::find(uint32_t index) const {
  for (size_t i = 0; i < used_; ++i)
    if (tag_[i] == index) return &data_[i];
  return nullptr;
}

const ClipVertex& VertexCache::insert(uint32_t index, const ClipVertex& v, const core::WindowVertex& w) {
  const size_t slot = next_;
  tag_[slot] = index;
  data_[slot] = v;
  win_[slot] = w;
  next_ = (next_ + 1) % tag_.size();
  if (used_ < tag_.size()) ++used_;
  return data_[slot];
}

void ShadedVertexMemo::begin_draw(bool enabled) {
  on_ = enabled;
  if (++draw_ == 0) {  // the stamps wrapped: forget them all
    for (Entry& e : e_) e.draw = e.ahead = 0;
    std::fill(seen_.begin(), seen_.end(), 0u);
    draw_ = 1;
  }
}

void VertexCache::insert_tag(uint32_t index) {
  tag_[next_] = index;
  next_ = (next_ + 1) % tag_.size();
  if (used_ < tag_.size()) ++used_;
}

const ClipVertex* ShadedVertexMemo::insert(uint32_t index, const ClipVertex& v, uint32_t cache_slot,
                                           const core::WindowVertex& w, uint32_t code) {
  if (!on_ || index >= kMaxIndex) return nullptr;
  if (index >= e_.size()) grow(index);
  seen_[index] = draw_;
  Entry& e = e_[index];
  e.v = v;
  e.w = w;
  e.draw = draw_;
  e.slot = cache_slot;
  e.code = code;
  return &e.v;
}

void ShadedVertexMemo::grow(uint32_t index) {
  const size_t n = std::min<size_t>(std::max<size_t>(size_t{index} + 1, e_.size() * 2), kMaxIndex);
  e_.resize(n);
  seen_.resize(n);
}

void ShadedVertexMemo::mark_ahead(uint32_t index) {
  if (index >= e_.size()) grow(index);
  e_[index].ahead = seen_[index] = draw_;
}

const ClipVertex* ShadedVertexMemo::commit(uint32_t index, uint32_t cache_slot, const core::WindowVertex& w,
                                           uint32_t code) {
  Entry& e = e_[index];
  e.w = w;
  e.draw = draw_;
  e.slot = cache_slot;
  e.code = code;
  return &e.v;
}

float CommandProcessor::reg_f(uint32_t addr) const { return core::u2f(state_[addr / 4]); }

WorkItem CommandProcessor::execute(const RegInfo* r, const Command& c) {
  WorkItem w;
  if (c.addr >= MEMORY_BASE) {
    w.kind = WorkItem::kMemWrite;
    write_memory(c.addr - MEMORY_BASE, c.data);
    return w;
  }
  (void)r;
  switch (c.addr) {
    case CMD_CLEAR: w.kind = WorkItem::kClear; clear(c.data, w); break;
    case CMD_DRAW: w.kind = WorkItem::kDraw; draw(cmd_draw::COUNT.get(c.data), w); break;
    case CMD_SWAP: w.kind = WorkItem::kSwap; swap(cmd_swap::INTERVAL.get(c.data), w); break;
    case CMD_FENCE: w.kind = WorkItem::kFence; fence_done_ = c.data; break;
    case BUFFER_COUNT: state_[c.addr / 4] = c.data; restart_flip_chain(c.data); break;
    default: state_[c.addr / 4] = c.data; break;
  }
  return w;
}

DrawState CommandProcessor::decode_draw_state() const {
  DrawState d;
  core::TnlState& t = d.tnl;
  for (int i = 0; i < 16; ++i) {
    t.modelview.m[i] = reg_f(MODELVIEW + 4 * i);
    t.projection.m[i] = reg_f(PROJECTION + 4 * i);
  }
  for (int i = 0; i < 9; ++i) t.normal_matrix.m[i] = reg_f(NORMAL_MATRIX + 4 * i);
  t.global_ambient = v3(*this, GLOBAL_AMBIENT);
  t.emissive = v3(*this, MAT_EMISSIVE);
  t.ambient = v3(*this, MAT_AMBIENT);
  t.diffuse = v3(*this, MAT_DIFFUSE);
  t.specular = v3(*this, MAT_SPECULAR);
  t.shininess = reg_f(MAT_SHININESS);
  const uint32_t tc = reg(TNL_CTRL);
  t.lighting = tnl_ctrl::LIGHTING.get(tc);
  t.spec_needs_ndotl = tnl_ctrl::SPEC_NEEDS_NDOTL.get(tc);
  t.local_viewer = tnl_ctrl::LOCAL_VIEWER.get(tc);
  t.light_mask = tnl_ctrl::LIGHT_ENABLE.get(tc);
  for (uint32_t n = 0; n < 8; ++n) {
    core::LightState& l = t.lights[n];
    l.kind = static_cast<core::LightKind>(light_ctrl::TYPE.get(reg(light(n, LIGHT_CTRL))));
    l.position = v3(*this, light(n, LIGHT_POSITION));
    l.direction = v3(*this, light(n, LIGHT_DIRECTION));
    l.diffuse = v3(*this, light(n, LIGHT_DIFFUSE));
    l.specular = v3(*this, light(n, LIGHT_SPECULAR));
    l.att0 = reg_f(light(n, LIGHT_ATTEN));
    l.att1 = reg_f(light(n, LIGHT_ATTEN) + 4);
    l.att2 = reg_f(light(n, LIGHT_ATTEN) + 8);
    l.range = reg_f(light(n, LIGHT_RANGE));
    l.falloff = reg_f(light(n, LIGHT_FALLOFF));
  }
  const uint32_t fc = reg(FOG_CTRL);
  t.fog = static_cast<core::FogKind>(fog_ctrl::MODE.get(fc));
  t.fog_radial = fog_ctrl::RADIAL.get(fc);
  t.fog_start = reg_f(FOG_START);
  t.fog_end = reg_f(FOG_END);
  t.fog_density = reg_f(FOG_DENSITY);
  d.fog = t.fog != core::FogKind::Off;

  const uint32_t size = reg(FB_SIZE), fmt = reg(FB_FORMAT), rc = reg(RENDER_CTRL);
  core::SetupState& s = d.setup;
  s.width = static_cast<int>(fb_size::WIDTH.get(size));
  s.height = static_cast<int>(fb_size::HEIGHT.get(size));
  s.scissor = {static_cast<int>(scissor_min::X.get(reg(SCISSOR_MIN))), static_cast<int>(scissor_min::Y.get(reg(SCISSOR_MIN))),
               static_cast<int>(scissor_max::X.get(reg(SCISSOR_MAX))), static_cast<int>(scissor_max::Y.get(reg(SCISSOR_MAX)))};
  s.cull = static_cast<core::CullFace>(render_ctrl::CULL.get(rc));
  s.flat = render_ctrl::FLAT.get(rc);
  s.z24 = fb_format::DEPTH.get(fmt) != static_cast<uint32_t>(fb_format::Depth::Z16);
  const bool per_pixel = d.fog && fog_ctrl::PER_PIXEL.get(fc);
  s.fog_per_vertex = d.fog && !per_pixel;
  s.fog_per_pixel = per_pixel;

  core::PixelState& p = d.pixel;
  p.depth_test = render_ctrl::DEPTH_TEST.get(rc);
  p.depth_write = render_ctrl::DEPTH_WRITE.get(rc);
  p.depth_func = static_cast<core::DepthFunc>(render_ctrl::DEPTH_FUNC.get(rc));
  p.z24 = s.z24;
  p.rgb565 = fb_format::COLOR.get(fmt) == static_cast<uint32_t>(fb_format::Color::RGB565);
  p.dither = fb_format::DITHER.get(fmt);
  p.fog = d.fog;
  p.fog_per_pixel = per_pixel;
  p.fog_kind = t.fog;
  p.fog_start = t.fog_start;
  p.fog_end = t.fog_end;
  p.fog_density = t.fog_density;
  p.color_bias_lsb = color_bias_lsb_;
  p.units = units_;
  const uint32_t fog_rgb = reg(FOG_COLOR);
  for (int k = 0; k < 3; ++k) p.fog_rgb[k] = static_cast<uint8_t>(fog_rgb >> (8 * k));

  const auto aa = static_cast<core::AaMode>(fb_format::AA.get(fmt));
  core::SampleOffset jitter[16];
  for (int i = 0; i < 16; ++i) {
    const uint32_t j = reg(JITTER + 4 * static_cast<uint32_t>(i));
    jitter[i] = {static_cast<uint8_t>(jitter::X.get(j)), static_cast<uint8_t>(jitter::Y.get(j))};
  }
  d.pattern = core::sample_pattern(aa, jitter, static_cast<int>(reg(JITTER_SAMPLES)));
  d.aa = aa != core::AaMode::None;
  const uint32_t w = static_cast<uint32_t>(s.width), h = static_cast<uint32_t>(s.height);
  p.depth_pitch = w * core::depth_bytes(p.z24);
  p.depth_base = reg(DEPTH_BASE);
  d.depth_plane_bytes = p.depth_pitch * h;
  if (d.aa) {
    p.color_pitch = w * core::color_bytes(p.rgb565);
    p.color_base = reg(SAMPLE_BASE);
  } else {
    p.color_pitch = reg(COLOR_STRIDE);
    p.color_base = reg(COLOR_BASE + 4 * back_);
  }
  d.color_plane_bytes = p.color_pitch * h;
  return d;
}

bool CommandProcessor::fetch_vertex(uint32_t index, core::VertexIn& v) {
  const uint64_t addr = uint64_t{reg(VB_BASE)} + uint64_t{index} * reg(VB_STRIDE);
  if (addr + 24 > mem_.size()) return false;
  float f[6];
  std::memcpy(f, mem_.raw(static_cast<uint32_t>(addr)), sizeof f);
  v.position = {f[0], f[1], f[2]};
  v.normal = {f[3], f[4], f[5]};
  return true;
}

uint32_t CommandProcessor::shade_ahead(const DrawState& ds, const core::TnlLighting& lit, uint32_t from, uint32_t end) {
  // A window of vertices, not the whole draw: their memo entries are still in the cache when the
  // triangle loop reaches them.
  constexpr int kWindow = 64;
  const bool u32 = ib_format::WIDTH.get(reg(IB_FORMAT)) == static_cast<uint32_t>(ib_format::Width::U32);
  const uint32_t ib = reg(IB_BASE), isize = u32 ? 4 : 2;
  // The loop reads index i at the 32-bit address ib + i * isize; where the positions from..end
  // lie in memory without that sum wrapping, they are read in place, else one by one as the
  // loop does. An index that fails to read, lies past the memo, or whose vertex does not fetch
  // is left to the loop, which faults or shades it as before.
  const uint64_t lo = uint64_t{ib} + uint64_t{from} * isize, bytes = uint64_t{end - from} * isize;
  const uint8_t* in_place = lo + bytes <= mem_.size() ? mem_.raw(static_cast<uint32_t>(lo)) : nullptr;  // position `from`
  core::VertexIn vin[4];
  uint32_t idx[4] = {};
  core::ClipVertex out[4];
  int n = 0, done = 0;
  auto flush = [&] {
    for (int i = n; i < 4; ++i) vin[i] = vin[0];  // padding: results unused
    core::transform_and_light4(ds.tnl, lit, vin, out);
    for (int i = 0; i < n; ++i) shaded_.ahead_vertex(idx[i]) = out[i];
    done += n;
    n = 0;
  };
  // Every index read goes through `take`; the common case, indices in place, reads them in a
  // loop of its own per width.
  auto take = [&](uint32_t index) {
    if (!shaded_.keeps(index) || !shaded_.unseen(index) || !fetch_vertex(index, vin[n])) return;
    shaded_.mark_ahead(index);
    idx[n++] = index;
    if (n == 4) flush();
  };
  uint32_t pos = from;
  if (in_place && u32) {
    for (; pos < end && done + n < kWindow; ++pos) {
      uint32_t index;
      std::memcpy(&index, in_place + size_t{pos - from} * 4, 4);
      take(index);
    }
  } else if (in_place) {
    for (; pos < end && done + n < kWindow; ++pos) {
      uint16_t index;
      std::memcpy(&index, in_place + size_t{pos - from} * 2, 2);
      take(index);
    }
  } else {
    for (; pos < end && done + n < kWindow; ++pos) {
      uint32_t index = 0;
      bool ok;
      if (u32) {
        ok = mem_.read32(ib + pos * isize, index);
      } else {
        uint16_t i16 = 0;
        ok = mem_.read16(ib + pos * isize, i16);
        index = i16;
      }
      if (ok) take(index);
    }
  }
  if (n > 0) flush();
  return pos;
}

void CommandProcessor::draw(uint32_t count, WorkItem& w) {
  const DrawState ds = decode_draw_state();
  const core::Clipper clipper(ds.setup.width, ds.setup.height);
  const bool u32 = ib_format::WIDTH.get(reg(IB_FORMAT)) == static_cast<uint32_t>(ib_format::Width::U32);
  const uint32_t ib = reg(IB_BASE), isize = u32 ? 4 : 2;
  const core::TnlLighting lighting = core::prepare_lighting(ds.tnl);
  VertexCache& cache = vertex_cache_;
  cache.clear();  // a draw starts cold: the index buffer may have changed since the last one
  {
    // The memo holds while every sample plane the draw writes ends below the vertex buffer (the
    // driver's layout: render targets first, meshes after them).
    const uint64_t wpx = static_cast<uint64_t>(ds.setup.width), h = static_cast<uint64_t>(ds.setup.height);
    const uint64_t planes = static_cast<uint64_t>(ds.pattern.count);
    auto end = [&](uint64_t base, uint64_t pitch, uint64_t plane_bytes, uint64_t n, uint64_t bpp) {
      return base + (n - 1) * plane_bytes + std::max(pitch * h, pitch * (h - 1) + wpx * bpp);
    };
    const uint64_t color_end = end(ds.pixel.color_base, ds.pixel.color_pitch, ds.color_plane_bytes, ds.aa ? planes : 1,
                                   core::color_bytes(ds.pixel.rgb565));
    const uint64_t depth_end = end(ds.pixel.depth_base, ds.pixel.depth_pitch, ds.depth_plane_bytes, planes,
                                   core::depth_bytes(ds.pixel.z24));
    const uint64_t vb = reg(VB_BASE);
    shaded_.begin_draw(planes >= 1 && h >= 1 && color_end <= vb && depth_end <= vb);
  }
  if (observer_) observer_->draw_begin(ds);
  // A corner the memo keeps is read there (a pointer, resolved once the three are in, since an
  // insert may move the memo); any other is copied here. Out of the loop: a fresh array would
  // zero 216 bytes per triangle.
  ClipVertex copy[3];
  core::WindowVertex win[3];  // the corners' window transforms, kept by the cache or the memo
  // Index positions below `ahead` have been read by shade_ahead(); at a miss from there on, the
  // next window of vertices is shaded in lanes.
  const uint32_t end = count - count % 3;
  uint32_t ahead = 0;
  for (uint32_t first = 0; first + 3 <= count; first += 3) {
    TriangleWork tw;
    const TriangleReport report(observer_, tw);
    bool ok = true;
    uint32_t idx[3] = {};
    bool in_memo[3] = {};
    for (uint32_t k = 0; k < 3 && ok; ++k) {
      uint32_t index = 0;
      const uint32_t at = ib + (first + k) * isize;
      if (u32) {
        ok = mem_.read32(at, index);
      } else {
        uint16_t i16 = 0;
        ok = mem_.read16(at, i16);
        index = i16;
      }
      cnt_.add(Counter::VERTICES_IN);
      ++tw.indices;
      if (!ok) break;
      idx[k] = index;
      // A vertex the memo holds was fetched and shaded by an earlier miss of this draw; the
      // memo also knows its cache slot, which spares the search of the FIFO's tags. The cache
      // then keeps only its tag.
      if (shaded_.find(index)) {
        in_memo[k] = true;
        win[k] = shaded_.window(index);
        if (cache.holds_at(shaded_.cache_slot(index), index)) {
          cnt_.add(Counter::VERTEX_CACHE_HITS);
          ++w.cache_hits;
          continue;
        }
        shaded_.set_cache_slot(index, cache.next_slot());
        cache.insert_tag(index);
      } else if (const ClipVertex* hit = shaded_.keeps(index) ? nullptr : cache.find(index)) {
        copy[k] = *hit;
        win[k] = cache.window(hit);
        cnt_.add(Counter::VERTEX_CACHE_HITS);
        ++w.cache_hits;
        continue;
      } else {
        // From `ahead` on, no position has been read ahead: shade the next window from here.
        if (first + k >= ahead && shade_ahead_on_ && shaded_.keeps(index)) ahead = shade_ahead(ds, lighting, first + k, end);
        if (shaded_.ahead(index)) {  // what the scalar T&L below would give, shaded in lanes
          const ClipVertex& v = shaded_.vertex(index);
          win[k] = core::to_window(v, ds.setup.width, ds.setup.height);
          shaded_.commit(index, cache.next_slot(), win[k], clipper.outcode(v));
          in_memo[k] = true;
          cache.insert_tag(index);
        } else {
          core::VertexIn vin;
          ok = fetch_vertex(index, vin);
          if (!ok) break;
          const ClipVertex v = core::transform_and_light(ds.tnl, lighting, vin);
          win[k] = core::to_window(v, ds.setup.width, ds.setup.height);
          const uint32_t slot = cache.next_slot();
          if (shaded_.insert(index, v, slot, win[k], clipper.outcode(v))) {
            in_memo[k] = true;
            cache.insert_tag(index);
          } else {
            copy[k] = cache.insert(index, v, win[k]);
          }
        }
      }
      cnt_.add(Counter::VERTICES_SHADED);
      ++w.vertices_shaded;
      ++tw.shaded;
    }
    if (!ok) {
      ++memory_faults_;
      continue;
    }
    const ClipVertex* tri[3];
    uint32_t code[3];
    for (int k = 0; k < 3; ++k) {
      tri[k] = in_memo[k] ? &shaded_.vertex(idx[k]) : &copy[k];
      code[k] = in_memo[k] ? shaded_.clip_code(idx[k]) : clipper.outcode(copy[k]);
    }
    cnt_.add(Counter::TRIANGLES_IN);
    ++w.triangles;
    tw.assembled = true;
    const float* flat = &tri[0]->a[core::kR];
    // An accepted triangle (most of them) is its own polygon: no copy into one.
    core::ClipOutcome outcome = core::Clipper::classify_codes(code[0], code[1], code[2]);
    if (outcome == core::ClipOutcome::Accepted) {
      raster_triangle(ds, *tri[0], *tri[1], *tri[2], flat, w, tw, win);
      continue;
    }
    core::ClipPolygon& poly = clip_poly_;  // kept: a fresh one would zero 720 bytes per triangle
    if (outcome == core::ClipOutcome::Clipped) outcome = clipper.clip(*tri[0], *tri[1], *tri[2], poly);
    switch (outcome) {
      case core::ClipOutcome::NonFinite: cnt_.add(Counter::TRI_NONFINITE); continue;
      case core::ClipOutcome::Rejected: cnt_.add(Counter::TRI_CLIP_REJECTED); continue;
      case core::ClipOutcome::Clipped: cnt_.add(Counter::TRI_CLIPPED); tw.clipped = true; break;
      case core::ClipOutcome::Accepted: break;
    }
    for (int i = 1; i + 1 < poly.count; ++i) raster_triangle(ds, poly.v[0], poly.v[i], poly.v[i + 1], flat, w, tw);
  }
  if (observer_) observer_->draw_end();
}

SpanWork CommandProcessor::span_counts() const {
  return {cnt_.get(Counter::Z_FAILED), cnt_.get(Counter::Z_WRITES), cnt_.get(Counter::SAMPLES_WRITTEN)};
}

namespace {
// The pixel state of sample plane `si`: plane 0's bases moved to that plane.
core::PixelState sample_state(const DrawState& ds, int si) {
  core::PixelState ps = ds.pixel;
  ps.depth_base += static_cast<uint32_t>(si) * ds.depth_plane_bytes;
  if (ds.aa) ps.color_base += static_cast<uint32_t>(si) * ds.color_plane_bytes;
  return ps;
}
}  // namespace

void CommandProcessor::raster_triangle(const DrawState& ds, const ClipVertex& a, const ClipVertex& b,
                                       const ClipVertex& c, const float* flat, WorkItem& w, TriangleWork& tw,
                                       const core::WindowVertex* win) {
  cnt_.add(Counter::TRI_SETUP_IN);
  ++tw.pieces;
  core::Triangle& t = tri_;  // setup writes every field a later stage reads
  core::SetupOutcome outcome;
  if (units_.setup) {
    // The binary32 front (window transform, snap, quantisation) stays C++; the integer half
    // goes through the installed unit (setup_if.h), which computes setup_fixed()'s result.
    core::SetupInput in;
    core::setup_input(ds.setup, a, b, c, flat, in);
    outcome = units_.setup->setup(ds.setup, in, t);
  } else {
    outcome = win ? core::setup_triangle(ds.setup, a, b, c, win, flat, t, setup_in_)
                  : core::setup_triangle(ds.setup, a, b, c, flat, t, setup_in_);
  }
  switch (outcome) {
    case core::SetupOutcome::CulledBack: cnt_.add(Counter::TRI_CULLED_BACK); return;
    case core::SetupOutcome::ZeroArea: cnt_.add(Counter::TRI_CULLED_ZERO_AREA); return;
    case core::SetupOutcome::Offscreen: cnt_.add(Counter::TRI_CULLED_OFFSCREEN); return;
    case core::SetupOutcome::Ok: break;
  }
  cnt_.add(Counter::TRI_RASTERIZED);
  ++tw.rasterized;
  // One lambda for both paths, so the C++ path's per-span work is what it was (inlined).
  auto shade = [&](const core::Span& span, const core::SpanShader& shader, const core::PixelState& ps) {
    const SpanWork before = observer_ ? span_counts() : SpanWork{};
    if (!shader.shade(span, mem_, cnt_)) {
      ++memory_faults_;
      return;
    }
    ++w.spans;
    w.samples += static_cast<uint32_t>(span.x1 - span.x0);
    if (observer_) {
      const SpanWork after = span_counts();
      observer_->span(span, ps, {after.z_failed - before.z_failed, after.z_writes - before.z_writes,
                                 after.written - before.written});
    }
  };
  const int n = core::kBuildAa ? ds.pattern.count : 1;
  if (units_.raster) {
    // Every sample offset in one walk, so an RTL interpolator streams them back to back; its
    // spans are SpanWalker's in SpanWalker's order (raster_if.h), so memory sees the same writes.
    core::RasterJob jobs[std::size(core::SamplePattern{}.s)];
    core::PixelState ps[std::size(jobs)];
    for (int si = 0; si < n; ++si) {
      jobs[si] = {&t, ds.pattern.s[si].x, ds.pattern.s[si].y};
      ps[si] = sample_state(ds, si);
    }
    raster_spans_.clear();  // kept across triangles: no allocation once it has grown
    core::RasterResult r;
    units_.raster->walk(jobs, static_cast<size_t>(n), raster_spans_, r);
    for (const core::RasterSpan& s : raster_spans_) shade(s.span, core::SpanShader(t, ps[s.job], mem_), ps[s.job]);
    return;
  }
  WalkClock clock(t.bbox);  // only an observer reads what it counts
  // With an observer, the shader still walks the triangle itself and tells this sink of each span:
  // its clock, and the observer's span with the counter increments run() adds for it.
  struct ObserverSink final : core::SpanSink {
    ObserverSink(WorkObserver& o, WalkClock& c, const core::PixelState& p, bool z, bool zw)
        : observer(o), clock(c), ps(p), need_z(z), z_write(zw) {}
    void span(const core::Span& s, uint32_t passed) override {
      clock.span(s);
      const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
      observer.span(s, ps, {need_z ? n - passed : 0, need_z && z_write ? passed : 0, passed});
    }
    WorkObserver& observer;
    WalkClock& clock;
    const core::PixelState& ps;
    bool need_z, z_write;
  };
  for (int si = 0; si < n; ++si) {
    const core::PixelState ps = sample_state(ds, si);
    const core::SpanShader shader(t, ps, mem_);
    uint32_t spans = 0, samples = 0;
    clock.begin();
    std::optional<ObserverSink> sink;
    if (observer_) sink.emplace(*observer_, clock, ps, shader.needs_z(), ps.depth_write);
    if (shader.shade_triangle(ds.pattern.s[si].x, ds.pattern.s[si].y, mem_, cnt_, spans, samples, sink ? &*sink : nullptr)) {
      w.spans += spans;
      w.samples += samples;
      if (observer_) clock.end(tw);
      continue;
    }
    // for_each gives next()'s spans in next()'s order (Setup.WalkOfTheShapeMatchesNext*), with the loop
    // specialised on the triangle's edge shape.
    core::SpanWalker walker(t, ds.pattern.s[si].x, ds.pattern.s[si].y);
    walker.for_each([&](const core::Span& span) {
      clock.span(span);
      shade(span, shader, ps);
    });
    clock.end(tw);
  }
}

void CommandProcessor::clear(uint32_t what, WorkItem& w) {
  const DrawState ds = decode_draw_state();
  const uint32_t h = static_cast<uint32_t>(ds.setup.height), wpx = static_cast<uint32_t>(ds.setup.width);
  const uint32_t planes = static_cast<uint32_t>(ds.pattern.count);
  auto fill = [&](uint32_t base, uint32_t pitch, uint32_t bpp, uint32_t value, uint32_t rows) {
    // One row of the value, copied row by row: a clear is a fifth of a simple frame's work.
    std::vector<uint8_t> pattern(size_t{wpx} * bpp);
    for (uint32_t x = 0; x < wpx; ++x) std::memcpy(&pattern[size_t{x} * bpp], &value, bpp);
    for (uint32_t y = 0; y < rows; ++y) {
      const uint32_t row = base + y * pitch;
      if (!mem_.contains(row, wpx * bpp)) {
        ++memory_faults_;
        return;
      }
      std::memcpy(mem_.raw(row), pattern.data(), pattern.size());
      w.bytes_cleared += wpx * bpp;
    }
  };
  if (cmd_clear::COLOR.get(what)) {
    const uint32_t c = reg(CLEAR_COLOR);
    uint32_t value = c | 0xFF000000u;
    if (ds.pixel.rgb565) value = core::pack565(c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF, false, 0, 0);
    const uint32_t bpp = core::color_bytes(ds.pixel.rgb565);
    const uint32_t rows = ds.aa ? h * planes : h;  // sample planes are contiguous
    fill(ds.pixel.color_base, ds.pixel.color_pitch, bpp, value, rows);
    cnt_.add(Counter::SAMPLES_CLEARED, wpx * rows);
  }
  if (cmd_clear::DEPTH.get(what)) {
    const uint32_t bpp = core::depth_bytes(ds.pixel.z24);
    fill(ds.pixel.depth_base, ds.pixel.depth_pitch, bpp, reg(CLEAR_DEPTH), h * planes);
    cnt_.add(Counter::Z_CLEARED, wpx * h * planes);
  }
}

void CommandProcessor::resolve(WorkItem& w) {
  const DrawState ds = decode_draw_state();
  core::ResolveJob j;
  j.sample_base = ds.pixel.color_base;
  j.plane_bytes = ds.color_plane_bytes;
  j.sample_pitch = ds.pixel.color_pitch;
  j.out_base = reg(COLOR_BASE + 4 * back_);
  j.out_pitch = reg(COLOR_STRIDE);
  j.width = static_cast<uint32_t>(ds.setup.width);
  j.height = static_cast<uint32_t>(ds.setup.height);
  j.mode = static_cast<core::AaMode>(fb_format::AA.get(reg(FB_FORMAT)));
  j.count = static_cast<uint32_t>(ds.pattern.count);
  j.rgb565 = ds.pixel.rgb565;
  j.dither = ds.pixel.dither;
  core::ResolveUnitCore core;
  core::ResolveUnit& unit = units_.resolve ? *units_.resolve : static_cast<core::ResolveUnit&>(core);
  core::ResolveResult r;
  if (!unit.resolve(j, mem_, r)) {
    ++memory_faults_;
    return;
  }
  cnt_.add(Counter::RESOLVED_PIXELS, r.pixels);
  w.resolved_pixels = r.pixels;
}

void CommandProcessor::restart_flip_chain(uint32_t buffers) {
  // The host interface lets only 2 and 3 through (BUFFER_COUNT min:2 max:3). The chain always
  // holds back = (front + 1) % buffers, so a write of the count in force changes nothing; a new
  // count would otherwise leave an index the new layout has not set (front or back 2 after a
  // change from 3 to 2), and the chip would draw into and show a stale COLOR_BASE[2].
  if (buffers < 2) return;
  if (front_ >= buffers) front_ = 0;
  back_ = (front_ + 1) % buffers;
}

void CommandProcessor::swap(uint32_t interval, WorkItem& w) {
  if (core::kBuildAa && decode_draw_state().aa) resolve(w);
  w.swap_interval = interval;
  const uint32_t buffers = reg(BUFFER_COUNT);
  front_ = back_;
  back_ = (back_ + 1) % buffers;
  // Without time the flip is the swap; the approx chip counts FRAMES at its flip instead.
  cnt_.add(Counter::SWAPS);
  cnt_.add(Counter::FRAMES);
}

}  // namespace rg1::chip
