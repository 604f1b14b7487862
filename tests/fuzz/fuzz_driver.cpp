// libFuzzer: sequences of driver API calls on the functional chip: framebuffer layouts, mesh
// uploads with any floats and indices, state of every kind, clears, draws, swaps, fences and
// read-backs, in any order. The driver must refuse what it cannot do with a DriverError; the
// chip must take everything the driver sends without a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "driver/device.h"
#include "fuzz_input.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/render/functional_bus.h"

using namespace rg1;

namespace {

void one_call(fuzz::Input& in, driver::Device& dev, std::vector<driver::MeshBuffer>& meshes) {
  switch (in.pick(12)) {
    case 0: {
      driver::FramebufferConfig fb;
      // Sizes up to past the chip's limit, every format and AA mode, 1..4 buffers.
      fb.width = 1 + in.u16() % 2100;
      fb.height = 1 + in.u16() % 2100;
      if (in.pick(16) != 0) {  // mostly small, so that clears and draws stay cheap
        fb.width = 1 + fb.width % 64;
        fb.height = 1 + fb.height % 64;
      }
      fb.color = static_cast<driver::Color>(in.pick(3));
      fb.depth = static_cast<driver::Depth>(in.pick(4));
      fb.aa = static_cast<driver::Aa>(in.pick(7));
      fb.dither = in.pick(2) != 0;
      fb.buffers = 1 + static_cast<int>(in.pick(4));
      const uint32_t jitter = in.pick(18);
      for (uint32_t j = 0; j < jitter; ++j) fb.jitter.emplace_back(in.u8(), in.u8());
      dev.configure(fb);
      break;
    }
    case 1: {
      std::vector<float> v(6 * static_cast<size_t>(in.pick(13)) + (in.pick(8) == 0 ? 1 : 0));
      for (float& f : v) f = in.pick(3) == 0 ? in.f32() : static_cast<float>(static_cast<int8_t>(in.u8())) / 16.0f;
      std::vector<uint32_t> idx(in.pick(40));
      for (uint32_t& i : idx) i = in.pick(8) == 0 ? in.u32() : in.pick(14);
      meshes.push_back(dev.upload_mesh(v, idx));
      break;
    }
    case 2: {
      float mv[16], proj[16], nrm[9];
      for (float& f : mv) f = in.f32();
      for (float& f : proj) f = in.f32();
      for (float& f : nrm) f = in.f32();
      dev.set_matrices(mv, proj, nrm);
      break;
    }
    case 3: {
      driver::Material m;
      for (float* p : {m.emissive, m.ambient, m.diffuse, m.specular})
        for (int k = 0; k < 3; ++k) p[k] = in.f32();
      m.shininess = in.f32();
      dev.set_material(m);
      break;
    }
    case 4: {
      std::vector<driver::Light> lights(in.pick(11));
      for (driver::Light& l : lights) {
        l.type = static_cast<regs::light_ctrl::Type>(in.pick(4));
        for (float* p : {l.position, l.direction, l.diffuse, l.specular, l.atten})
          for (int k = 0; k < 3; ++k) p[k] = in.f32();
        l.range = in.f32();
        l.falloff = in.f32();
      }
      dev.set_lights(lights);
      const float amb[3] = {in.f32(), in.f32(), in.f32()};
      dev.set_global_ambient(amb);
      break;
    }
    case 5: {
      driver::RasterState r;
      r.cull = static_cast<regs::render_ctrl::Cull>(in.pick(4));
      r.flat = in.pick(2) != 0;
      r.depth_test = in.pick(2) != 0;
      r.depth_write = in.pick(2) != 0;
      r.depth_func = static_cast<regs::render_ctrl::DepthFunc>(in.pick(8));
      dev.set_raster(r);
      driver::TnlFlags t;
      t.lighting = in.pick(2) != 0;
      t.spec_needs_ndotl = in.pick(2) != 0;
      t.local_viewer = in.pick(2) != 0;
      dev.set_tnl(t);
      break;
    }
    case 6: {
      driver::FogState f;
      f.mode = static_cast<regs::fog_ctrl::Mode>(in.pick(4));
      f.per_pixel = in.pick(2) != 0;
      f.radial = in.pick(2) != 0;
      f.start = in.f32();
      f.end = in.pick(4) == 0 ? f.start : in.f32();  // start == end is the step of the contract
      f.density = in.f32();
      for (uint8_t& c : f.rgb) c = in.u8();
      dev.set_fog(f);
      break;
    }
    case 7:
      dev.set_scissor(static_cast<int16_t>(in.u16()), static_cast<int16_t>(in.u16()), static_cast<int16_t>(in.u16()),
                      static_cast<int16_t>(in.u16()));
      break;
    case 8:
      dev.clear(in.pick(2) != 0, in.pick(2) != 0, in.u32(), in.u32());
      break;
    case 9:
      if (!meshes.empty()) dev.draw(meshes[in.pick(static_cast<uint32_t>(meshes.size()))]);
      break;
    case 10:
      dev.swap(static_cast<int>(in.pick(6)) - 1);
      break;
    default:
      switch (in.pick(4)) {
        case 0: {
          const uint32_t f = dev.fence();
          if (in.pick(2)) dev.wait_fence(f);
          break;
        }
        case 1: dev.read_counter(static_cast<regs::Counter>(in.pick(regs::COUNTER_COUNT))); break;
        case 2: dev.read_status(); break;
        default: if (in.pick(8) == 0) dev.read_front_buffer(); break;
      }
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Input in(data, size);
  // Mostly tiny boards (4..64 KiB), one input in 16 a real one of 1..16 MiB: building the chip
  // zero-fills its memory, and with 1..16 MiB every input that fill was most of the harness's
  // time. Tiny boards also make the driver's out-of-memory refusals common.
  const uint32_t memory = in.pick(16) == 0 ? (1u + in.pick(16)) << 20 : (1u + in.pick(16)) << 12;
  chip::FunctionalChip chip({memory});
  render::FunctionalBus bus(chip);
  driver::Device dev(bus, memory);
  // The reset render target is 640 x 480; start from a small one (see the configure call above).
  driver::FramebufferConfig small;
  small.width = 32;
  small.height = 24;
  try {
    dev.configure(small);
  } catch (const driver::DriverError&) {
    // A 4 KiB board cannot hold even this one (OutOfMemory); the calls below then meet an
    // unconfigured device, which must refuse them just as cleanly.
  }
  std::vector<driver::MeshBuffer> meshes;
  for (int n = 0; n < 256 && !in.empty(); ++n) {
    try {
      one_call(in, dev, meshes);
    } catch (const driver::DriverError&) {
      // Refused with a message: the driver's contract for bad calls.
    }
  }
  return 0;
}
