#include "driver/device.h"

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
uint32_t align_up(uint64_t v, uint32_t a) { return static_cast<uint32_t>((v + a - 1) / a * a); }
constexpr uint32_t kFifoEntries = 512;
}  // namespace

void to_row_major(const double* cm, int n, float* out) {
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) out[r * n + c] = static_cast<float>(cm[c * n + r]);
}

Device::Device(Mmio& bus, uint32_t memory_bytes)
    : bus_(bus), memory_bytes_(memory_bytes), shadow_(REGS_SIZE / 4, 0), shadow_valid_(REGS_SIZE / 4, false) {
  const uint32_t id = bus_.read32(ID);
  ++stats_.reads;
  if (id::MAGIC.get(id) != 0x5247) throw DriverError("no RG-1 on the bus (ID register reads " + std::to_string(id) + ")");
}

void Device::fifo_write(uint32_t addr, uint32_t value) {
  // Voodoo-style flow control: spend known free entries, and only when they run out pay for a
  // STATUS read to learn how many the chip has drained since.
  while (fifo_credits_ == 0) {
    fifo_credits_ = status::FIFO_FREE.get(bus_.read32(STATUS));
    ++stats_.reads;
    ++stats_.fifo_polls;
  }
  --fifo_credits_;
  bus_.write32(addr, value);
  ++stats_.writes;
}

void Device::state(uint32_t addr, uint32_t value) {
  const uint32_t i = addr / 4;
  if (shadow_valid_[i] && shadow_[i] == value) {
    ++stats_.writes_skipped;
    return;
  }
  shadow_[i] = value;
  shadow_valid_[i] = true;
  fifo_write(addr, value);
}

void Device::state_f(uint32_t addr, float value) { state(addr, bits(value)); }

void Device::command(uint32_t addr, uint32_t value) { fifo_write(addr, value); }

OutOfMemory::OutOfMemory(const std::string& buffer_name, uint64_t buffer_bytes, uint64_t needed, uint64_t board)
    : DriverError("out of video memory: " + buffer_name + " needs " + std::to_string(buffer_bytes) +
                  " bytes, which makes " + std::to_string(needed) + " bytes of video memory in all; the board has " +
                  std::to_string(board)),
      buffer(buffer_name), bytes(buffer_bytes), needed_bytes(needed), board_bytes(board) {}

// Sizes are 64-bit so that no request can wrap around and look small.
uint32_t Device::alloc(uint64_t bytes, const char* what) {
  const uint32_t at = align_up(next_free_, 64);
  if (uint64_t{at} + bytes > memory_bytes_) throw OutOfMemory(what, bytes, uint64_t{at} + bytes, memory_bytes_);
  next_free_ = static_cast<uint32_t>(at + bytes);
  return at;
}

void Device::configure(const FramebufferConfig& fb) {
  // FB_SIZE's own limit (regs_limits.h), so the driver refuses exactly what the chip would drop.
  const int max_w = static_cast<int>(fb_size::WIDTH_MAX), max_h = static_cast<int>(fb_size::HEIGHT_MAX);
  if (fb.width < 1 || fb.width > max_w || fb.height < 1 || fb.height > max_h)
    throw DriverError("framebuffer size " + std::to_string(fb.width) + "x" + std::to_string(fb.height) +
                      " is outside 1.." + std::to_string(max_w) + " x 1.." + std::to_string(max_h));
  if (fb.buffers < 2 || fb.buffers > 3) throw DriverError("buffers must be 2 or 3");
  if (fb.depth == Depth::Z32F) throw DriverError("the chip has no Z32F depth unit yet (Z16 and Z24 only)");
  if (fb.aa == Aa::RANDOM && (fb.jitter.empty() || fb.jitter.size() > 16))
    throw DriverError("RANDOM anti-aliasing needs 1..16 jitter offsets");
  fb_ = fb;
  next_free_ = 0;
  const uint32_t w = static_cast<uint32_t>(fb.width), h = static_cast<uint32_t>(fb.height);
  const uint32_t cb = fb.color == Color::RGB565 ? 2 : 4, zb = fb.depth == Depth::Z16 ? 2 : 4;
  uint32_t samples = 1;
  switch (fb.aa) {
    case Aa::NONE: samples = 1; break;
    case Aa::GRID2X2: case Aa::ROTATED4: samples = 4; break;
    case Aa::GRID4X4: samples = 16; break;
    case Aa::QUINCUNX: samples = 2; break;
    case Aa::RANDOM: samples = static_cast<uint32_t>(fb.jitter.size()); break;
  }
  const uint32_t stride = w * cb;
  const uint64_t pixels = uint64_t{w} * h;
  const uint64_t color_bytes = pixels * cb, depth_bytes = pixels * zb * samples;
  const uint64_t sample_bytes = fb.aa == Aa::NONE ? 0 : pixels * cb * samples;
  // The whole framebuffer is checked first, so the error names all of it (and the memory that
  // would hold it), not whichever of its buffers happened to be the first that did not fit.
  const uint64_t fb_bytes = align_up(color_bytes, 64) * static_cast<uint64_t>(fb.buffers) + align_up(depth_bytes, 64) + sample_bytes;
  if (fb_bytes > memory_bytes_)
    throw OutOfMemory("the framebuffer (" + std::to_string(fb.buffers) + " colour buffers, depth" +
                          (sample_bytes ? ", samples" : "") + ")",
                      fb_bytes, fb_bytes, memory_bytes_);
  for (int b = 0; b < fb.buffers; ++b) color_base_[b] = alloc(color_bytes, "a display colour buffer");
  const uint32_t depth = alloc(depth_bytes, "the depth buffer");
  const uint32_t sample = fb.aa == Aa::NONE ? 0 : alloc(sample_bytes, "the sample colour buffer");
  heap_start_ = next_free_;

  state(FB_SIZE, fb_size::WIDTH.put(w) | fb_size::HEIGHT.put(h));
  state(FB_FORMAT, fb_format::COLOR.put(static_cast<uint32_t>(fb.color)) | fb_format::DEPTH.put(static_cast<uint32_t>(fb.depth)) |
                       fb_format::AA.put(static_cast<uint32_t>(fb.aa)) | fb_format::DITHER.put(fb.dither ? 1 : 0));
  for (int b = 0; b < fb.buffers; ++b) state(COLOR_BASE + 4 * static_cast<uint32_t>(b), color_base_[b]);
  state(COLOR_STRIDE, stride);
  state(DEPTH_BASE, depth);
  state(SAMPLE_BASE, sample);
  state(BUFFER_COUNT, static_cast<uint32_t>(fb.buffers));
  if (fb.aa == Aa::RANDOM) {
    for (size_t i = 0; i < fb.jitter.size(); ++i)
      state(JITTER + 4 * static_cast<uint32_t>(i), jitter::X.put(fb.jitter[i].first) | jitter::Y.put(fb.jitter[i].second));
    state(JITTER_SAMPLES, static_cast<uint32_t>(fb.jitter.size()));
  }
  set_scissor(0, 0, fb.width, fb.height);
}

MeshBuffer Device::upload_mesh(const std::vector<float>& vertices, const std::vector<uint32_t>& indices) {
  if (vertices.size() % 6 != 0) throw DriverError("vertex data must hold 6 floats per vertex");
  const uint32_t vcount = static_cast<uint32_t>(vertices.size() / 6);
  for (uint32_t i : indices)
    if (i >= vcount) throw DriverError("index " + std::to_string(i) + " out of range for " + std::to_string(vcount) + " vertices");
  MeshBuffer m;
  m.u32 = vcount > 0xFFFF;
  m.index_count = static_cast<uint32_t>(indices.size());
  m.vb = alloc(uint64_t{vcount} * 24, "a vertex buffer");
  m.ib = alloc(uint64_t{indices.size()} * (m.u32 ? 4 : 2) + 4, "an index buffer");
  for (size_t i = 0; i < vertices.size(); ++i) command(MEMORY_BASE + m.vb + 4 * static_cast<uint32_t>(i), bits(vertices[i]));
  if (m.u32) {
    for (size_t i = 0; i < indices.size(); ++i) command(MEMORY_BASE + m.ib + 4 * static_cast<uint32_t>(i), indices[i]);
  } else {
    for (size_t i = 0; i < indices.size(); i += 2) {
      const uint32_t lo = indices[i], hi = i + 1 < indices.size() ? indices[i + 1] : 0;
      command(MEMORY_BASE + m.ib + 2 * static_cast<uint32_t>(i), lo | (hi << 16));
    }
  }
  return m;
}

void Device::set_matrices(const float mv[16], const float proj[16], const float nrm[9]) {
  for (uint32_t i = 0; i < 16; ++i) state_f(MODELVIEW + 4 * i, mv[i]);
  for (uint32_t i = 0; i < 16; ++i) state_f(PROJECTION + 4 * i, proj[i]);
  for (uint32_t i = 0; i < 9; ++i) state_f(NORMAL_MATRIX + 4 * i, nrm[i]);
}

void Device::set_material(const Material& m) {
  for (uint32_t i = 0; i < 3; ++i) {
    state_f(MAT_EMISSIVE + 4 * i, m.emissive[i]);
    state_f(MAT_AMBIENT + 4 * i, m.ambient[i]);
    state_f(MAT_DIFFUSE + 4 * i, m.diffuse[i]);
    state_f(MAT_SPECULAR + 4 * i, m.specular[i]);
  }
  state_f(MAT_SHININESS, m.shininess);
}

void Device::set_global_ambient(const float rgb[3]) {
  for (uint32_t i = 0; i < 3; ++i) state_f(GLOBAL_AMBIENT + 4 * i, rgb[i]);
}

void Device::set_lights(const std::vector<Light>& lights) {
  if (lights.size() > LIGHT_COUNT) throw DriverError("at most 8 lights");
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
  state(RENDER_CTRL, render_ctrl::CULL.put(static_cast<uint32_t>(r.cull)) | render_ctrl::FLAT.put(r.flat) |
                         render_ctrl::DEPTH_TEST.put(r.depth_test) | render_ctrl::DEPTH_WRITE.put(r.depth_write) |
                         render_ctrl::DEPTH_FUNC.put(static_cast<uint32_t>(r.depth_func)));
}

void Device::set_fog(const FogState& f) {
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
  state(SCISSOR_MIN, scissor_min::X.put(static_cast<uint32_t>(x0)) | scissor_min::Y.put(static_cast<uint32_t>(y0)));
  state(SCISSOR_MAX, scissor_max::X.put(static_cast<uint32_t>(x1)) | scissor_max::Y.put(static_cast<uint32_t>(y1)));
}

void Device::clear(bool color, bool depth, uint32_t rgba, uint32_t depth_value) {
  if (color) state(CLEAR_COLOR, rgba);
  if (depth) state(CLEAR_DEPTH, depth_value);
  command(CMD_CLEAR, cmd_clear::COLOR.put(color) | cmd_clear::DEPTH.put(depth));
}

void Device::draw(const MeshBuffer& m) {
  if (m.index_count == 0) return;
  state(VB_BASE, m.vb);
  state(VB_STRIDE, 24);
  state(IB_BASE, m.ib);
  state(IB_FORMAT, ib_format::WIDTH.put(m.u32 ? 1 : 0));
  command(CMD_DRAW, cmd_draw::COUNT.put(m.index_count));
}

void Device::swap(int interval) {
  command(CMD_SWAP, cmd_swap::INTERVAL.put(static_cast<uint32_t>(interval)));
  front_ = (front_ + 1) % static_cast<uint32_t>(fb_.buffers);
}

void Device::fence(uint32_t value) { command(CMD_FENCE, value); }

std::vector<uint8_t> Device::read_front_buffer() {
  const uint32_t w = static_cast<uint32_t>(fb_.width), h = static_cast<uint32_t>(fb_.height);
  const bool rgb565 = fb_.color == Color::RGB565;
  const uint32_t stride = w * (rgb565 ? 2 : 4);
  const uint32_t base = color_base_[status::FRONT.get(read_status())];
  std::vector<uint8_t> out(size_t{w} * h * 4);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; x += rgb565 ? 2 : 1) {
      const uint32_t word = bus_.read32(MEMORY_BASE + base + y * stride + x * (rgb565 ? 2 : 4));
      ++stats_.reads;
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

uint32_t Device::read_counter(Counter c) {
  ++stats_.reads;
  return bus_.read32(counter(c));
}

void Device::reset_counters() {
  bus_.write32(COUNTER_RESET, 1);
  ++stats_.writes;
}

uint32_t Device::read_status() {
  ++stats_.reads;
  return bus_.read32(STATUS);
}

}  // namespace rg1::driver
