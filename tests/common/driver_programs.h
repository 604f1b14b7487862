// Host programs the driver tests run on every fidelity (functional in rg1_unit_tests, approx
// and rtl in rg1_sc_tests): the same driver calls through whatever board the test opened.
#pragma once

#include <cstdint>
#include <vector>

#include "driver/device.h"

namespace rg1::test {

constexpr int kReadbackWidth = 64, kReadbackHeight = 32;

// Frame k: clear to a colour of its own, draw an unlit triangle in the middle, swap(interval),
// and read the front buffer back at once (no explicit wait: read_front_buffer must give the
// image that swap showed). Returns one RGBA8 image per frame.
inline std::vector<std::vector<uint8_t>> draw_swap_read(driver::Mmio& bus, uint32_t memory_bytes, int frames,
                                                        int interval, int buffers = 2) {
  driver::Device dev(bus, memory_bytes);
  driver::FramebufferConfig fb;
  fb.width = kReadbackWidth;
  fb.height = kReadbackHeight;
  fb.buffers = buffers;
  dev.configure(fb);
  const driver::MeshBuffer tri = dev.upload_mesh({-0.5f, -0.5f, 0, 0, 0, 1, 0.5f, -0.5f, 0, 0, 0, 1, 0, 0.5f, 0, 0, 0, 1}, {0, 1, 2});
  const float id4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  dev.set_matrices(id4, id4, id3);
  dev.set_tnl({false, true, true});
  driver::RasterState r;
  r.cull = regs::render_ctrl::Cull::NONE;
  r.depth_test = false;
  dev.set_raster(r);
  std::vector<std::vector<uint8_t>> out;
  for (int k = 0; k < frames; ++k) {
    driver::Material m;
    m.diffuse[0] = 0.25f * static_cast<float>(k % 4);
    m.diffuse[1] = 1.0f;
    dev.set_material(m);
    dev.clear(true, true, 0xFF000000u | static_cast<uint32_t>(0x10 * (k + 1)), 0xFFFF);
    dev.draw(tri);
    dev.swap(interval);
    out.push_back(dev.read_front_buffer());
  }
  return out;
}

// What a reconfigured chip shows: configure with `first_buffers`, draw and swap `swaps` frames,
// configure again with `then_buffers` (same size), then draw frame `swaps` (draw_swap_read's
// frame of that number: clear, triangle) with the depth test on and swap. Returns the front
// buffer read back and STATUS.FRONT, so a test can hold the image to the one a chip configured
// only once shows, and the buffer index to the new count.
struct Reconfigured {
  std::vector<uint8_t> image;
  uint32_t front = 0;
};
inline Reconfigured reconfigure_and_draw(driver::Mmio& bus, uint32_t memory_bytes, int first_buffers, int swaps,
                                         int then_buffers) {
  driver::Device dev(bus, memory_bytes);
  driver::FramebufferConfig fb;
  fb.width = kReadbackWidth;
  fb.height = kReadbackHeight;
  fb.buffers = first_buffers;
  dev.configure(fb);
  driver::MeshBuffer tri = dev.upload_mesh({-0.5f, -0.5f, 0, 0, 0, 1, 0.5f, -0.5f, 0, 0, 0, 1, 0, 0.5f, 0, 0, 0, 1}, {0, 1, 2});
  const float id4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  dev.set_matrices(id4, id4, id3);
  dev.set_tnl({false, true, true});
  driver::RasterState r;
  r.cull = regs::render_ctrl::Cull::NONE;
  dev.set_raster(r);  // depth test on: a depth buffer overwritten by a stray colour write loses the triangle
  auto frame = [&](int k) {
    driver::Material m;
    m.diffuse[0] = 0.25f * static_cast<float>(k % 4);
    m.diffuse[1] = 1.0f;
    dev.set_material(m);
    dev.clear(true, true, 0xFF000000u | static_cast<uint32_t>(0x10 * (k + 1)), 0xFFFF);
    dev.draw(tri);
    dev.swap(1);
  };
  for (int k = 0; k < swaps; ++k) frame(k);
  fb.buffers = then_buffers;
  dev.configure(fb);
  // The new layout may lie over the mesh (a third colour buffer where it was): the driver
  // refuses the old one, so the program uploads it again.
  tri = dev.upload_mesh({-0.5f, -0.5f, 0, 0, 0, 1, 0.5f, -0.5f, 0, 0, 0, 1, 0, 0.5f, 0, 0, 0, 1}, {0, 1, 2});
  frame(swaps);
  Reconfigured out;
  out.image = dev.read_front_buffer();
  out.front = regs::status::FRONT.get(dev.read_status());
  return out;
}

// RGBA8 of pixel (x, y) of a draw_swap_read image.
inline std::vector<uint8_t> pixel(const std::vector<uint8_t>& img, int x, int y) {
  const size_t at = (static_cast<size_t>(y) * kReadbackWidth + static_cast<size_t>(x)) * 4;
  return {img[at], img[at + 1], img[at + 2], img[at + 3]};
}

// What frame k of draw_swap_read must show: its own clear colour in the corner, its
// triangle (green full, red k/4) in the middle.
inline void expect_frame(const std::vector<uint8_t>& img, int k) {
  const std::vector<uint8_t> corner = pixel(img, 0, 0), mid = pixel(img, kReadbackWidth / 2, kReadbackHeight / 2);
  EXPECT_EQ(corner[0], 0x10 * (k + 1)) << "frame " << k << ": the corner shows another frame's clear";
  EXPECT_EQ(corner[1], 0);
  EXPECT_EQ(mid[1], 255) << "frame " << k << ": no triangle in the middle";
  EXPECT_NEAR(mid[0], 64 * (k % 4), 1) << "frame " << k << ": the middle shows another frame's triangle";
}

}  // namespace rg1::test
