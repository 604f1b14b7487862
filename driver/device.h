// The driver's high level: the fixed-function context. Typed state and commands on the
// low-level layer (registers.h), with a shadow of every state register so that unchanged state
// is not written again (and counted), a video-memory allocator that refuses what does not fit,
// and the sync the chip offers: fences, vsync, swap completion, finish().
//
// Errors at the call, nothing half-written: every call checks all its arguments before it
// writes a register, and throws DriverError naming the argument and the limit.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/mmio.h"
#include "driver/registers.h"
#include "rg1/regs.h"

namespace rg1::driver {

// Video memory ran out. `needed_bytes` is the board size that would hold everything allocated
// so far plus this buffer, so a tool can name the memory option that makes it fit.
struct OutOfMemory : DriverError {
  OutOfMemory(const std::string& buffer_name, uint64_t buffer_bytes, uint64_t needed, uint64_t board);
  std::string buffer;
  uint64_t bytes;
  uint64_t needed_bytes;
  uint64_t board_bytes;
};

using regs::fb_format::Aa;
using regs::fb_format::Color;
using regs::fb_format::Depth;

struct FramebufferConfig {
  int width = 640, height = 480;
  Color color = Color::RGBA8888;
  Depth depth = Depth::Z16;
  Aa aa = Aa::NONE;
  bool dither = true;
  int buffers = 2;  // 2: double buffering, 3: triple
  std::vector<std::pair<uint8_t, uint8_t>> jitter;  // RANDOM AA offsets, 1/16 px
};

// Where a mesh lives in video memory.
struct MeshBuffer {
  uint32_t vb = 0, ib = 0;
  uint32_t index_count = 0, vertex_count = 0;
  bool u32 = false;
  // The configure() whose memory layout the mesh was placed in (1 for the first): configure()
  // lays video memory out anew, over the meshes placed before, so draw() refuses those.
  uint32_t layout = 0;
};

// Float32 light parameters in eye space.
struct Light {
  regs::light_ctrl::Type type = regs::light_ctrl::Type::DIRECTIONAL;
  float position[3] = {0, 0, 0};
  float direction[3] = {0, 0, -1};
  float diffuse[3] = {1, 1, 1};
  float specular[3] = {1, 1, 1};
  float atten[3] = {1, 0, 0};
  float range = 1e30f;
  float falloff = 0;
};

struct Material {
  float emissive[3] = {0, 0, 0};
  float ambient[3] = {0.2f, 0.2f, 0.2f};
  float diffuse[3] = {0.8f, 0.8f, 0.8f};
  float specular[3] = {0, 0, 0};
  float shininess = 0;
};

struct RasterState {
  regs::render_ctrl::Cull cull = regs::render_ctrl::Cull::BACK;
  bool flat = false;
  bool depth_test = true, depth_write = true;
  regs::render_ctrl::DepthFunc depth_func = regs::render_ctrl::DepthFunc::LEQUAL;
};

struct TnlFlags {
  bool lighting = true, spec_needs_ndotl = true, local_viewer = true;
};

struct FogState {
  regs::fog_ctrl::Mode mode = regs::fog_ctrl::Mode::OFF;
  bool per_pixel = false, radial = false;
  float start = 0, end = 1, density = 1;
  uint8_t rgb[3] = {128, 128, 128};
};

struct DriverStats {
  uint64_t writes = 0;          // MMIO writes issued
  uint64_t state_writes = 0;    // state register writes issued (after elision)
  uint64_t writes_skipped = 0;  // state writes dropped because the register already held it
  uint64_t reads = 0;
  uint64_t fifo_polls = 0;      // STATUS reads made to wait for FIFO space
};

struct DeviceOptions {
  // NaN and Inf in matrices, lights, material, fog and vertices are refused unless this is set
  // (stability tests send them on purpose; docs/stability.md says what the chip makes of them).
  bool allow_nonfinite = false;
  // How much simulated time a wait may take before it is reported as one that cannot end.
  uint64_t watchdog_ps = Registers::kDefaultWatchdogPs;
};

class Device {
 public:
  Device(Mmio& bus, uint32_t memory_bytes, const DeviceOptions& options = {});

  // Lays out the display, depth and sample buffers; throws DriverError if they do not fit.
  void configure(const FramebufferConfig& fb);
  const FramebufferConfig& framebuffer() const { return fb_; }

  // Copies vertices (position xyz, normal xyz per vertex) and indices into video memory.
  MeshBuffer upload_mesh(const std::vector<float>& vertices, const std::vector<uint32_t>& indices);

  void set_matrices(const float modelview[16], const float projection[16], const float normal[9]);
  void set_material(const Material& m);
  void set_global_ambient(const float rgb[3]);
  void set_lights(const std::vector<Light>& lights);  // at most 8 (LIGHT_COUNT), the rest disabled
  void set_tnl(const TnlFlags& f);
  void set_raster(const RasterState& r);
  void set_fog(const FogState& f);
  // 0 <= x0 <= x1 <= width, 0 <= y0 <= y1 <= height (exclusive corner).
  void set_scissor(int x0, int y0, int x1, int y1);
  void set_allow_nonfinite(bool allow) { opt_.allow_nonfinite = allow; }

  // depth_value must fit the depth format (Z16: 0..0xFFFF, Z24: 0..0xFFFFFF).
  void clear(bool color, bool depth, uint32_t rgba8888, uint32_t depth_value);
  void draw(const MeshBuffer& mesh);
  // Indices first .. first + count - 1 of the mesh: count a multiple of 3, the range inside the
  // index buffer, first even for 16-bit indices (IB_BASE is 4-byte aligned).
  void draw(const MeshBuffer& mesh, uint32_t first, uint32_t count);
  // Flips after `interval` vblanks (0..15, CMD_SWAP.INTERVAL; 0 flips at once and may tear).
  // Returns at once; wait_swap() waits for the flip.
  void swap(int interval);

  // Sync. A fence returns its number; wait_fence returns when the chip has drawn everything
  // before it. wait_vsync returns at the next vertical blank, wait_swap when every SWAP written
  // has flipped, finish when all work is done and shown. A wait that cannot end throws
  // DriverError after the watchdog's simulated time, never hangs.
  uint32_t fence();
  bool fence_reached(uint32_t fence);
  void wait_fence(uint32_t fence);
  void wait_vsync();
  void wait_swap();
  void finish();
  // INT_STATUS and acknowledging causes (write 1 to clear). The waits above use the VSYNC,
  // FENCE and FLIP causes and acknowledge them.
  uint32_t interrupt_status() { return regs_.interrupt_status(); }
  void acknowledge_interrupts(uint32_t causes) { regs_.acknowledge(causes); }

  // Reads the displayed buffer back through the memory aperture (RGBA8 bytes, row 0 on top).
  // Waits for every SWAP written to flip first, so it returns the image the last swap showed.
  std::vector<uint8_t> read_front_buffer();
  uint32_t read_counter(regs::Counter c);
  void reset_counters();
  uint32_t read_status();

  Registers& registers() { return regs_; }
  DriverStats stats() const;
  uint32_t memory_used() const { return next_free_; }

 private:
  void state(uint32_t addr, uint32_t value);  // shadowed FIFO state write
  void state_f(uint32_t addr, float value);
  void command(uint32_t addr, uint32_t value);  // always written
  void require_configured(const char* call) const;
  void check_finite(const char* what, const float* v, int n) const;
  void check_mesh(const MeshBuffer& m) const;

  Registers regs_;
  DeviceOptions opt_;
  uint32_t memory_bytes_;
  uint32_t next_free_ = 0;
  bool configured_ = false;
  FramebufferConfig fb_;
  uint32_t color_base_[3] = {0, 0, 0};
  uint32_t stride_ = 0;  // bytes per display row
  std::vector<uint32_t> shadow_;
  std::vector<bool> shadow_valid_;
  // What TNL_CTRL holds, from its reset value (lighting, SPEC_NEEDS_NDOTL, local viewer on, as
  // TnlFlags), so set_lights() alone does not switch lighting off.
  uint32_t tnl_ctrl_ = regs::TNL_CTRL_RESET;
  uint32_t fences_issued_ = 0;
  uint32_t draws_ = 0, swaps_ = 0;
  uint32_t layout_ = 0;  // successful configure() calls: MeshBuffer::layout  // the numbers of the debug marks (Mmio::mark)
  uint64_t skipped_ = 0, state_writes_ = 0;
  std::vector<uint32_t> upload_words_;  // upload_mesh()'s words, kept between uploads

};

// Row-major float32 copy of a column-major double matrix (GLM's layout), rounded to nearest.
void to_row_major(const double* column_major, int n, float* out);

}  // namespace rg1::driver
