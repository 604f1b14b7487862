#include "driver/device.h"

#include <cmath>
#include <cstring>

#include "rg1/regs_limits.h"

namespace rg1::driver {

using namespace rg1::regs;

namespace {
uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
uint64_t align_up(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }
std::string str(uint64_t v) { return std::to_string(v); }
}  // namespace

void to_row_major(const double* cm, int n, float* out) {
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) out[r * n + c] = static_cast<float>(cm[c * n + r]);
}

Device::Device(Mmio& bus, uint32_t memory_bytes, const DeviceOptions& options)
    : regs_(bus, options.watchdog_ps), opt_(options), memory_bytes_(memory_bytes), shadow_(REGS_SIZE / 4, 0),
      shadow_valid_(REGS_SIZE / 4, false) {
  if (memory_bytes == 0 || memory_bytes > MEMORY_SIZE)
    throw DriverError("memory_bytes " + str(memory_bytes) + " is outside 1.." + str(MEMORY_SIZE) + " (the aperture)");
}

DriverStats Device::stats() const {
  const RegisterStats& r = regs_.stats();
  DriverStats s;
  s.writes = r.writes;
  s.reads = r.reads;
  s.fifo_polls = r.fifo_polls;
  s.writes_skipped = skipped_;
  s.state_writes = state_writes_;
  return s;
}

void Device::state(uint32_t addr, uint32_t value) {
  const uint32_t i = addr / 4;
  if (shadow_valid_[i] && shadow_[i] == value) {
    ++skipped_;
    return;
  }
  regs_.write(addr, value);
  shadow_[i] = value;
  shadow_valid_[i] = true;
  ++state_writes_;
}

void Device::state_f(uint32_t addr, float value) { state(addr, bits(value)); }

void Device::command(uint32_t addr, uint32_t value) { regs_.write(addr, value); }

void Device::require_configured(const char* call) const {
  if (!configured_) throw DriverError(std::string(call) + " before configure(): the chip has no render target yet");
}

void Device::check_finite(const char* what, const float* v, int n) const {
  if (opt_.allow_nonfinite) return;
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw DriverError(std::string(what) + "[" + std::to_string(i) + "] is " + (std::isnan(v[i]) ? "NaN" : "infinite") +
                        "; only finite values are sent unless DeviceOptions::allow_nonfinite is set");
}

OutOfMemory::OutOfMemory(const std::string& buffer_name, uint64_t buffer_bytes, uint64_t needed, uint64_t board)
    : DriverError("out of video memory: " + buffer_name + " needs " + std::to_string(buffer_bytes) +
                  " bytes, which makes " + std::to_string(needed) + " bytes of video memory in all; the board has " +
                  std::to_string(board)),
      buffer(buffer_name), bytes(buffer_bytes), needed_bytes(needed), board_bytes(board) {
}

void Device::configure(const FramebufferConfig& fb) {
  // FB_SIZE's own limit (regs_limits.h), so the driver refuses exactly what the chip would drop.
  const int max_w = static_cast<int>(fb_size::WIDTH_MAX), max_h = static_cast<int>(fb_size::HEIGHT_MAX);
  if (fb.width < 1 || fb.width > max_w || fb.height < 1 || fb.height > max_h)
    throw DriverError("framebuffer size " + std::to_string(fb.width) + "x" + std::to_string(fb.height) +
                      " is outside 1.." + std::to_string(max_w) + " x 1.." + std::to_string(max_h) + " (FB_SIZE)");
  // BUFFER_COUNT's own rules, as above.
  const int min_b = static_cast<int>(buffer_count::MIN), max_b = static_cast<int>(buffer_count::MAX);
  if (fb.buffers < min_b || fb.buffers > max_b)
    throw DriverError("buffers " + std::to_string(fb.buffers) + " is outside " + std::to_string(min_b) + ".." +
                      std::to_string(max_b) + " (BUFFER_COUNT)");
  if (static_cast<uint32_t>(fb.color) > 1) throw DriverError("color format " + str(static_cast<uint32_t>(fb.color)) + " is not RGBA8888 (0) or RGB565 (1)");
  if (static_cast<uint32_t>(fb.depth) > 2) throw DriverError("depth format " + str(static_cast<uint32_t>(fb.depth)) + " is not Z16, Z24 or Z32F");
  if (fb.depth == Depth::Z32F) throw DriverError("the chip has no Z32F depth unit yet (Z16 and Z24 only)");
  if (static_cast<uint32_t>(fb.aa) > 5) throw DriverError("aa " + str(static_cast<uint32_t>(fb.aa)) + " is not a FB_FORMAT.AA pattern (0..5)");
  if (fb.aa == Aa::RANDOM && (fb.jitter.empty() || fb.jitter.size() > 16))
    throw DriverError("RANDOM anti-aliasing needs 1..16 jitter offsets, " + str(fb.jitter.size()) + " given");
  for (size_t i = 0; i < fb.jitter.size() && fb.aa == Aa::RANDOM; ++i)
    if (fb.jitter[i].first > 15 || fb.jitter[i].second > 15)
      throw DriverError("jitter[" + str(i) + "] is outside 0..15 sixteenths of a pixel");
  const uint64_t w = static_cast<uint64_t>(fb.width), h = static_cast<uint64_t>(fb.height);
  const uint64_t cb = fb.color == Color::RGB565 ? 2 : 4, zb = fb.depth == Depth::Z16 ? 2 : 4;
  uint64_t samples = 1;
  switch (fb.aa) {
    case Aa::NONE: samples = 1; break;
    case Aa::GRID2X2: case Aa::ROTATED4: samples = 4; break;
    case Aa::GRID4X4: samples = 16; break;
    case Aa::QUINCUNX: samples = 2; break;
    case Aa::RANDOM: samples = fb.jitter.size(); break;
  }
  // Lay everything out first: a configuration that does not fit changes nothing. Rows start
  // on a word (COLOR_STRIDE align:4), which pads odd RGB565 widths by two bytes. The whole
  // framebuffer is checked before any of it is placed, so the error names all of it and the
  // memory that would hold it, not whichever buffer happened to be the first that did not fit.
  const uint64_t stride = align_up(w * cb, 4);
  const uint64_t depth_bytes = w * h * zb * samples, sample_bytes = fb.aa == Aa::NONE ? 0 : w * h * cb * samples;
  const uint64_t fb_bytes = align_up(stride * h, 64) * static_cast<uint64_t>(fb.buffers) + align_up(depth_bytes, 64) + sample_bytes;
  if (fb_bytes > memory_bytes_)
    throw OutOfMemory("the framebuffer (" + str(fb.buffers) + " colour buffers, depth" + (sample_bytes ? ", samples" : "") + ")",
                      fb_bytes, fb_bytes, memory_bytes_);
  uint64_t at = 0;
  auto place = [&](uint64_t bytes, const char* what) {
    const uint64_t base = align_up(at, 64);
    if (base + bytes > memory_bytes_) throw OutOfMemory(what, bytes, base + bytes, memory_bytes_);
    at = base + bytes;
    return static_cast<uint32_t>(base);
  };
  uint32_t color[3] = {0, 0, 0};
  for (int b = 0; b < fb.buffers; ++b) color[b] = place(stride * h, "a display colour buffer");
  const uint32_t depth = place(depth_bytes, "the depth buffer");
  const uint32_t sample = fb.aa == Aa::NONE ? 0 : place(sample_bytes, "the sample colour buffer");

  const uint32_t uw = static_cast<uint32_t>(w), uh = static_cast<uint32_t>(h);
  std::vector<std::pair<uint32_t, uint32_t>> writes = {
      {FB_SIZE, fb_size::WIDTH.put(uw) | fb_size::HEIGHT.put(uh)},
      {FB_FORMAT, fb_format::COLOR.put(static_cast<uint32_t>(fb.color)) | fb_format::DEPTH.put(static_cast<uint32_t>(fb.depth)) |
                      fb_format::AA.put(static_cast<uint32_t>(fb.aa)) | fb_format::DITHER.put(fb.dither ? 1 : 0)}};
  for (int b = 0; b < fb.buffers; ++b) writes.emplace_back(COLOR_BASE + 4 * static_cast<uint32_t>(b), color[b]);
  writes.insert(writes.end(), {{COLOR_STRIDE, static_cast<uint32_t>(stride)}, {DEPTH_BASE, depth}, {SAMPLE_BASE, sample},
                               {BUFFER_COUNT, static_cast<uint32_t>(fb.buffers)}});
  if (fb.aa == Aa::RANDOM) {
    for (size_t i = 0; i < fb.jitter.size(); ++i)
      writes.emplace_back(JITTER + 4 * static_cast<uint32_t>(i), jitter::X.put(fb.jitter[i].first) | jitter::Y.put(fb.jitter[i].second));
    writes.emplace_back(JITTER_SAMPLES, static_cast<uint32_t>(fb.jitter.size()));
  }
  for (const auto& wr : writes) regs_.check(wr.first, wr.second);  // every rule holds before the first write

  fb_ = fb;
  stride_ = static_cast<uint32_t>(stride);
  next_free_ = static_cast<uint32_t>(at);
  for (int b = 0; b < 3; ++b) color_base_[b] = color[b];
  for (const auto& wr : writes) state(wr.first, wr.second);
  configured_ = true;
  ++layout_;
  set_scissor(0, 0, fb.width, fb.height);
}

MeshBuffer Device::upload_mesh(const std::vector<float>& vertices, const std::vector<uint32_t>& indices) {
  require_configured("upload_mesh()");
  if (vertices.size() % 6 != 0)
    throw DriverError("vertices: " + str(vertices.size()) + " floats is not 6 per vertex (position xyz, normal xyz)");
  if (indices.size() % 3 != 0) throw DriverError("indices: " + str(indices.size()) + " is not a multiple of 3 (a triangle list)");
  if (indices.size() > cmd_draw::COUNT.mask())
    throw DriverError("indices: " + str(indices.size()) + " is more than one CMD_DRAW takes (" + str(cmd_draw::COUNT.mask()) + ")");
  const uint64_t vcount = vertices.size() / 6;
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= vcount)
      throw DriverError("indices[" + str(i) + "] = " + str(indices[i]) + " is past the vertex buffer (" + str(vcount) + " vertices)");
  check_finite("vertices", vertices.data(), static_cast<int>(vertices.size()));
  MeshBuffer m;
  m.u32 = vcount > 0xFFFF;
  m.index_count = static_cast<uint32_t>(indices.size());
  const uint64_t vb = align_up(next_free_, 64), vb_bytes = vcount * 24;
  const uint64_t ib = align_up(vb + vb_bytes, 64), ib_bytes = indices.size() * (m.u32 ? 4 : 2) + 4;
  if (ib + ib_bytes > memory_bytes_)
    throw OutOfMemory("a mesh of " + str(vcount) + " vertices and " + str(indices.size()) + " indices", vb_bytes + ib_bytes,
                      ib + ib_bytes, memory_bytes_);
  m.vb = static_cast<uint32_t>(vb);
  m.ib = static_cast<uint32_t>(ib);
  m.vertex_count = static_cast<uint32_t>(vcount);
  m.layout = layout_;
  next_free_ = static_cast<uint32_t>(ib + ib_bytes);
  // The words go to the bus in runs (Registers::write_memory of an array): the same writes.
  std::vector<uint32_t>& w = upload_words_;
  w.resize(vertices.size());
  if (!w.empty()) std::memcpy(w.data(), vertices.data(), 4 * w.size());
  regs_.write_memory(m.vb, w.data(), w.size());
  if (m.u32) {
    regs_.write_memory(m.ib, indices.data(), indices.size());
  } else {
    w.clear();
    for (size_t i = 0; i < indices.size(); i += 2) {
      const uint32_t lo = indices[i], hi = i + 1 < indices.size() ? indices[i + 1] : 0;
      w.push_back(lo | (hi << 16));
    }
    regs_.write_memory(m.ib, w.data(), w.size());
  }
  return m;
}

void Device::set_matrices(const float mv[16], const float proj[16], const float nrm[9]) {
  check_finite("modelview", mv, 16);
  check_finite("projection", proj, 16);
  check_finite("normal", nrm, 9);
  for (uint32_t i = 0; i < 16; ++i) state_f(MODELVIEW + 4 * i, mv[i]);
  for (uint32_t i = 0; i < 16; ++i) state_f(PROJECTION + 4 * i, proj[i]);
  for (uint32_t i = 0; i < 9; ++i) state_f(NORMAL_MATRIX + 4 * i, nrm[i]);
}

void Device::set_material(const Material& m) {
  check_finite("material.emissive", m.emissive, 3);
  check_finite("material.ambient", m.ambient, 3);
  check_finite("material.diffuse", m.diffuse, 3);
  check_finite("material.specular", m.specular, 3);
  check_finite("material.shininess", &m.shininess, 1);
  for (uint32_t i = 0; i < 3; ++i) {
    state_f(MAT_EMISSIVE + 4 * i, m.emissive[i]);
    state_f(MAT_AMBIENT + 4 * i, m.ambient[i]);
    state_f(MAT_DIFFUSE + 4 * i, m.diffuse[i]);
    state_f(MAT_SPECULAR + 4 * i, m.specular[i]);
  }
  state_f(MAT_SHININESS, m.shininess);
}

void Device::set_global_ambient(const float rgb[3]) {
  check_finite("global ambient", rgb, 3);
  for (uint32_t i = 0; i < 3; ++i) state_f(GLOBAL_AMBIENT + 4 * i, rgb[i]);
}

void Device::set_lights(const std::vector<Light>& lights) {
  if (lights.size() > LIGHT_COUNT)
    throw DriverError("lights: " + str(lights.size()) + " given, the chip has " + str(LIGHT_COUNT) + " (LIGHT_COUNT)");
  for (size_t n = 0; n < lights.size(); ++n) {
    const Light& l = lights[n];
    const std::string at = "lights[" + str(n) + "].";
    if (static_cast<uint32_t>(l.type) > 2)
      throw DriverError(at + "type " + str(static_cast<uint32_t>(l.type)) + " is not DIRECTIONAL, POINT or SPOT");
    check_finite((at + "position").c_str(), l.position, 3);
    check_finite((at + "direction").c_str(), l.direction, 3);
    check_finite((at + "diffuse").c_str(), l.diffuse, 3);
    check_finite((at + "specular").c_str(), l.specular, 3);
    check_finite((at + "atten").c_str(), l.atten, 3);
    check_finite((at + "range").c_str(), &l.range, 1);
    check_finite((at + "falloff").c_str(), &l.falloff, 1);
  }
  uint32_t mask = 0;
  for (uint32_t n = 0; n < lights.size(); ++n) {
    const Light& l = lights[n];
    mask |= 1u << n;
    state(light(n, LIGHT_CTRL), light_ctrl::TYPE.put(static_cast<uint32_t>(l.type)));
    for (uint32_t i = 0; i < 3; ++i) {
      // A directional light has no position and a point light no direction: leave what the
      // registers hold rather than spend FIFO entries on values the unit ignores.
      if (l.type != light_ctrl::Type::DIRECTIONAL) state_f(light(n, LIGHT_POSITION) + 4 * i, l.position[i]);
      if (l.type != light_ctrl::Type::POINT) state_f(light(n, LIGHT_DIRECTION) + 4 * i, l.direction[i]);
      state_f(light(n, LIGHT_DIFFUSE) + 4 * i, l.diffuse[i]);
      state_f(light(n, LIGHT_SPECULAR) + 4 * i, l.specular[i]);
      if (l.type != light_ctrl::Type::DIRECTIONAL) state_f(light(n, LIGHT_ATTEN) + 4 * i, l.atten[i]);
    }
    if (l.type != light_ctrl::Type::DIRECTIONAL) state_f(light(n, LIGHT_RANGE), l.range);
    if (l.type == light_ctrl::Type::SPOT) state_f(light(n, LIGHT_FALLOFF), l.falloff);
  }
  tnl_ctrl_ = (tnl_ctrl_ & ~tnl_ctrl::LIGHT_ENABLE.mask()) | tnl_ctrl::LIGHT_ENABLE.put(mask);
  state(TNL_CTRL, tnl_ctrl_);
}

void Device::set_tnl(const TnlFlags& f) {
  tnl_ctrl_ = (tnl_ctrl_ & tnl_ctrl::LIGHT_ENABLE.mask()) | tnl_ctrl::LIGHTING.put(f.lighting) |
              tnl_ctrl::SPEC_NEEDS_NDOTL.put(f.spec_needs_ndotl) | tnl_ctrl::LOCAL_VIEWER.put(f.local_viewer);
  state(TNL_CTRL, tnl_ctrl_);
}

void Device::set_raster(const RasterState& r) {
  if (static_cast<uint32_t>(r.cull) > 2) throw DriverError("cull " + str(static_cast<uint32_t>(r.cull)) + " is not NONE, BACK or FRONT");
  if (static_cast<uint32_t>(r.depth_func) > 7)
    throw DriverError("depth_func " + str(static_cast<uint32_t>(r.depth_func)) + " is outside NEVER..ALWAYS (0..7)");
  state(RENDER_CTRL, render_ctrl::CULL.put(static_cast<uint32_t>(r.cull)) | render_ctrl::FLAT.put(r.flat) |
                         render_ctrl::DEPTH_TEST.put(r.depth_test) | render_ctrl::DEPTH_WRITE.put(r.depth_write) |
                         render_ctrl::DEPTH_FUNC.put(static_cast<uint32_t>(r.depth_func)));
}

void Device::set_fog(const FogState& f) {
  if (static_cast<uint32_t>(f.mode) > 3) throw DriverError("fog mode " + str(static_cast<uint32_t>(f.mode)) + " is not OFF, LINEAR, EXP or EXP2");
  if (f.mode != fog_ctrl::Mode::OFF) {
    check_finite(f.mode == fog_ctrl::Mode::LINEAR ? "fog start" : "fog density", f.mode == fog_ctrl::Mode::LINEAR ? &f.start : &f.density, 1);
    if (f.mode == fog_ctrl::Mode::LINEAR) check_finite("fog end", &f.end, 1);
  }
  state(FOG_CTRL, fog_ctrl::MODE.put(static_cast<uint32_t>(f.mode)) | fog_ctrl::PER_PIXEL.put(f.per_pixel) |
                      fog_ctrl::RADIAL.put(f.radial));
  if (f.mode == fog_ctrl::Mode::OFF) return;  // the fog unit is bypassed: its parameters do not matter
  state(FOG_COLOR, uint32_t{f.rgb[0]} | uint32_t{f.rgb[1]} << 8 | uint32_t{f.rgb[2]} << 16);
  if (f.mode == fog_ctrl::Mode::LINEAR) {
    state_f(FOG_START, f.start);
    state_f(FOG_END, f.end);
  } else {
    state_f(FOG_DENSITY, f.density);
  }
}

void Device::set_scissor(int x0, int y0, int x1, int y1) {
  require_configured("set_scissor()");
  if (x0 < 0 || x0 > x1 || x1 > fb_.width)
    throw DriverError("scissor x " + std::to_string(x0) + ".." + std::to_string(x1) + " is outside 0 <= x0 <= x1 <= width " +
                      std::to_string(fb_.width));
  if (y0 < 0 || y0 > y1 || y1 > fb_.height)
    throw DriverError("scissor y " + std::to_string(y0) + ".." + std::to_string(y1) + " is outside 0 <= y0 <= y1 <= height " +
                      std::to_string(fb_.height));
  state(SCISSOR_MIN, scissor_min::X.put(static_cast<uint32_t>(x0)) | scissor_min::Y.put(static_cast<uint32_t>(y0)));
  state(SCISSOR_MAX, scissor_max::X.put(static_cast<uint32_t>(x1)) | scissor_max::Y.put(static_cast<uint32_t>(y1)));
}

void Device::clear(bool color, bool depth, uint32_t rgba, uint32_t depth_value) {
  require_configured("clear()");
  const uint32_t depth_max = fb_.depth == Depth::Z16 ? 0xFFFFu : 0xFFFFFFu;
  if (depth && depth_value > depth_max)
    throw DriverError("clear depth value " + str(depth_value) + " does not fit the depth format (at most " + str(depth_max) + ")");
  if (color) state(CLEAR_COLOR, rgba);
  if (depth) state(CLEAR_DEPTH, depth_value);
  command(CMD_CLEAR, cmd_clear::COLOR.put(color) | cmd_clear::DEPTH.put(depth));
}

void Device::check_mesh(const MeshBuffer& m) const {
  if (m.layout != layout_)
    throw DriverError("mesh: uploaded before the last configure(), which laid video memory out anew (over it); upload it again");
  const uint64_t vb_end = uint64_t{m.vb} + uint64_t{m.vertex_count} * 24;
  const uint64_t ib_end = uint64_t{m.ib} + uint64_t{m.index_count} * (m.u32 ? 4 : 2);
  if (m.vb % 4 != 0 || m.ib % 4 != 0 || vb_end > memory_bytes_ || ib_end > memory_bytes_)
    throw DriverError("mesh: vertex buffer at " + str(m.vb) + " or index buffer at " + str(m.ib) +
                      " is unaligned or past the board's " + str(memory_bytes_) + " bytes (not a mesh upload_mesh returned)");
}

void Device::draw(const MeshBuffer& m) { draw(m, 0, m.index_count); }

void Device::draw(const MeshBuffer& m, uint32_t first, uint32_t count) {
  require_configured("draw()");
  check_mesh(m);
  if (count % 3 != 0) throw DriverError("draw count " + str(count) + " is not a multiple of 3 (a triangle list)");
  if (uint64_t{first} + count > m.index_count)
    throw DriverError("draw indices " + str(first) + ".." + str(uint64_t{first} + count) + " are past the index buffer (" +
                      str(m.index_count) + " indices)");
  if (!m.u32 && first % 2 != 0) throw DriverError("draw first " + str(first) + " must be even for 16-bit indices (IB_BASE is 4-byte aligned)");
  if (count == 0) return;
  regs_.bus().mark(Mmio::Mark::kDraw, draws_++);
  state(VB_BASE, m.vb);
  state(VB_STRIDE, 24);
  state(IB_BASE, m.ib + first * (m.u32 ? 4 : 2));
  state(IB_FORMAT, ib_format::WIDTH.put(m.u32 ? 1 : 0));
  command(CMD_DRAW, cmd_draw::COUNT.put(count));
}

void Device::swap(int interval) {
  require_configured("swap()");
  const int max = static_cast<int>(cmd_swap::INTERVAL.mask() >> cmd_swap::INTERVAL.shift);
  if (interval < 0 || interval > max)
    throw DriverError("swap interval " + std::to_string(interval) + " is outside 0.." + std::to_string(max) + " (CMD_SWAP.INTERVAL)");
  regs_.bus().mark(Mmio::Mark::kFrame, swaps_++);
  command(CMD_SWAP, cmd_swap::INTERVAL.put(static_cast<uint32_t>(interval)));
}

uint32_t Device::fence() {
  command(CMD_FENCE, ++fences_issued_);
  return fences_issued_;
}

bool Device::fence_reached(uint32_t f) {
  // Fence numbers count up and wrap: f is reached when FENCE_DONE is not behind it.
  return static_cast<int32_t>(regs_.read(FENCE_DONE) - f) >= 0;
}

void Device::wait_fence(uint32_t f) {
  if (f == 0 || static_cast<int32_t>(fences_issued_ - f) < 0)
    throw DriverError("wait_fence(" + str(f) + "): that fence was never issued (the last is " + str(fences_issued_) + ")");
  regs_.wait_until(int_status::FENCE.mask(), "wait_fence(" + str(f) + ")", [&] { return fence_reached(f); });
}

void Device::wait_vsync() {
  const uint32_t start = regs_.read(VSYNC_COUNT);
  regs_.wait_until(int_status::VSYNC.mask(), "wait_vsync()", [&] { return regs_.read(VSYNC_COUNT) != start; });
}

void Device::wait_swap() {
  regs_.wait_until(int_status::FLIP.mask(), "wait_swap() (a SWAP waits for vblanks; is scanout running?)",
                   [&] { return regs_.read(STATUS, status::SWAPS_PENDING) == 0; });
}

void Device::finish() {
  wait_fence(fence());
  wait_swap();
}

std::vector<uint8_t> Device::read_front_buffer() {
  require_configured("read_front_buffer()");
  // The buffer shown is the one the last SWAP flipped to: wait for it, then read STATUS.FRONT.
  wait_swap();
  const uint32_t w = static_cast<uint32_t>(fb_.width), h = static_cast<uint32_t>(fb_.height);
  const bool rgb565 = fb_.color == Color::RGB565;
  const uint32_t stride = stride_;
  const uint32_t base = color_base_[regs_.read(STATUS, status::FRONT)];
  std::vector<uint8_t> out(size_t{w} * h * 4);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; x += rgb565 ? 2 : 1) {
      const uint32_t word = regs_.read_memory(base + y * stride + x * (rgb565 ? 2 : 4));
      uint8_t* px = &out[(size_t{y} * w + x) * 4];
      if (!rgb565) {
        std::memcpy(px, &word, 4);
        continue;
      }
      for (uint32_t k = 0; k < 2 && x + k < w; ++k) {
        const uint32_t p = (word >> (16 * k)) & 0xFFFF;
        const uint32_t r = p >> 11, g = (p >> 5) & 63, b = p & 31;
        px[4 * k + 0] = static_cast<uint8_t>((r * 255 + 15) / 31);
        px[4 * k + 1] = static_cast<uint8_t>((g * 255 + 31) / 63);
        px[4 * k + 2] = static_cast<uint8_t>((b * 255 + 15) / 31);
        px[4 * k + 3] = 255;
      }
    }
  }
  return out;
}

uint32_t Device::read_counter(Counter c) { return regs_.read(counter(c)); }

void Device::reset_counters() { regs_.write(COUNTER_RESET, 1); }

uint32_t Device::read_status() { return regs_.read(STATUS); }

}  // namespace rg1::driver
