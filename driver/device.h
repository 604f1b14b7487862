// The register-level driver: typed state and commands over MMIO, with a shadow of every state
// register so that unchanged state is not written again, FIFO flow control by polling the
// free-entry count, and a video-memory allocator that refuses what does not fit.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/mmio.h"
#include "rg1/regs.h"

namespace rg1::driver {

struct DriverError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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
  uint32_t index_count = 0;
  bool u32 = false;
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
  uint64_t writes_skipped = 0;  // state writes dropped because the register already held it
  uint64_t reads = 0;
  uint64_t fifo_polls = 0;      // STATUS reads made to wait for FIFO space
};

class Device {
 public:
  Device(Mmio& bus, uint32_t memory_bytes);

  // Lays out the display, depth and sample buffers; throws DriverError if they do not fit.
  void configure(const FramebufferConfig& fb);
  const FramebufferConfig& framebuffer() const { return fb_; }

  // Copies vertices (position xyz, normal xyz per vertex) and indices into video memory.
  MeshBuffer upload_mesh(const std::vector<float>& vertices, const std::vector<uint32_t>& indices);

  void set_matrices(const float modelview[16], const float projection[16], const float normal[9]);
  void set_material(const Material& m);
  void set_global_ambient(const float rgb[3]);
  void set_lights(const std::vector<Light>& lights);  // at most 8, the rest disabled
  void set_tnl(const TnlFlags& f);
  void set_raster(const RasterState& r);
  void set_fog(const FogState& f);
  void set_scissor(int x0, int y0, int x1, int y1);

  void clear(bool color, bool depth, uint32_t rgba8888, uint32_t depth_value);
  void draw(const MeshBuffer& mesh);
  void swap(int interval);
  void fence(uint32_t value);

  // Reads the displayed buffer back through the memory aperture (RGBA8 bytes, row 0 on top).
  std::vector<uint8_t> read_front_buffer();
  uint32_t read_counter(regs::Counter c);
  void reset_counters();
  uint32_t read_status();

  const DriverStats& stats() const { return stats_; }
  uint32_t memory_used() const { return next_free_; }

 private:
  void state(uint32_t addr, uint32_t value);  // shadowed FIFO state write
  void state_f(uint32_t addr, float value);
  void command(uint32_t addr, uint32_t value);  // always written
  void fifo_write(uint32_t addr, uint32_t value);
  uint32_t alloc(uint64_t bytes, const char* what);

  Mmio& bus_;
  uint32_t memory_bytes_;
  uint32_t next_free_ = 0;
  uint32_t heap_start_ = 0;
  FramebufferConfig fb_;
  uint32_t color_base_[3] = {0, 0, 0};
  uint32_t front_ = 0;
  uint32_t fifo_credits_ = 0;  // FIFO entries known to be free
  std::vector<uint32_t> shadow_;
  std::vector<bool> shadow_valid_;
  uint32_t tnl_ctrl_ = 0;
  DriverStats stats_;
};

// Row-major float32 copy of a column-major double matrix (GLM's layout), rounded to nearest.
void to_row_major(const double* column_major, int n, float* out);

}  // namespace rg1::driver
