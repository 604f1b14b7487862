// The program both examples run: a lit cube spinning for N frames, each frame swapped on the
// vertical blank; afterwards the chip's counters are read and the last frame is saved as a PPM.
// It talks to the chip only through the driver and a driver::Mmio, so the same code runs on
// the functional chip (spinning_cube.cpp) and the approx chip (spinning_cube_approx.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/device.h"
#include "rg1/regs.h"

namespace example {

namespace regs = rg1::regs;
namespace driver = rg1::driver;

constexpr int kWidth = 160, kHeight = 120;

// 24 vertices (4 per face, each with its face's normal) and 36 indices, counter-clockwise seen
// from outside: position xyz, normal xyz per vertex, as VB_BASE wants them.
inline void cube_mesh(std::vector<float>& v, std::vector<uint32_t>& idx) {
  const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const int a = f / 2;                  // the axis the face is perpendicular to
    const int b = (a + 1) % 3, c = (a + 2) % 3;  // the two axes across it
    const float s = n[f][a];
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const uint32_t base = static_cast<uint32_t>(v.size() / 6);
    for (const auto& k : corners) {
      float p[3];
      p[a] = s;
      p[b] = k[0];
      p[c] = s > 0 ? k[1] : -k[1];  // mirror on the negative side to keep the winding outward
      v.insert(v.end(), {p[0], p[1], p[2], n[f][0], n[f][1], n[f][2]});
    }
    idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
}

// Row-major 4x4 products and the matrices the chip takes (MODELVIEW, PROJECTION, row-major).
struct Mat4 {
  float m[16];
};
inline Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r.m[i * 4 + j] += a.m[i * 4 + k] * b.m[k * 4 + j];
  return r;
}
inline Mat4 rotation_y(float t) {
  const float c = std::cos(t), s = std::sin(t);
  return {{c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1}};
}
inline Mat4 rotation_x(float t) {
  const float c = std::cos(t), s = std::sin(t);
  return {{1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1}};
}
inline Mat4 translation(float x, float y, float z) { return {{1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1}}; }
// OpenGL's perspective: eye looks down -z, depth from near (-1) to far (+1).
inline Mat4 perspective(float fovy_rad, float aspect, float zn, float zf) {
  const float f = 1.0f / std::tan(fovy_rad / 2);
  return {{f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (zf + zn) / (zn - zf), 2 * zf * zn / (zn - zf), 0, 0, -1, 0}};
}

inline void save_ppm(const std::string& path, const std::vector<uint8_t>& rgba, int w, int h) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (size_t i = 0; i < rgba.size(); i += 4) std::fwrite(&rgba[i], 1, 3, f);
  std::fclose(f);
}

// The whole program: `frames` frames on the bus, the last one saved to `ppm_path`.
inline void spin_cube(driver::Mmio& bus, uint32_t memory_bytes, int frames, const std::string& ppm_path) {
  driver::Device dev(bus, memory_bytes);
  driver::FramebufferConfig fb;
  fb.width = kWidth;
  fb.height = kHeight;
  dev.configure(fb);

  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  cube_mesh(vertices, indices);
  const driver::MeshBuffer cube = dev.upload_mesh(vertices, indices);

  // State that stays: one white directional light from the upper left, a red material.
  driver::Light sun;
  sun.direction[0] = 0.5f;
  sun.direction[1] = -0.6f;
  sun.direction[2] = -0.62f;
  dev.set_lights({sun});
  const float ambient[3] = {0.1f, 0.1f, 0.1f};
  dev.set_global_ambient(ambient);
  driver::Material red;
  red.diffuse[0] = 0.9f;
  red.diffuse[1] = 0.2f;
  red.diffuse[2] = 0.1f;
  red.specular[0] = red.specular[1] = red.specular[2] = 0.5f;
  red.shininess = 20;
  dev.set_material(red);
  dev.set_raster({});  // back faces culled, depth test LEQUAL
  const Mat4 proj = perspective(0.8f, static_cast<float>(kWidth) / kHeight, 1.0f, 10.0f);

  dev.reset_counters();
  for (int f = 0; f < frames; ++f) {
    // Only the model-view and normal matrices change from frame to frame; the driver writes
    // nothing else again (DriverStats::writes_skipped counts what it saved).
    const float t = 0.05f * static_cast<float>(f);
    const Mat4 rot = mul(rotation_x(0.5f), rotation_y(t));
    const Mat4 mv = mul(translation(0, 0, -5), rot);
    const float normal[9] = {rot.m[0], rot.m[1], rot.m[2], rot.m[4], rot.m[5], rot.m[6], rot.m[8], rot.m[9], rot.m[10]};
    dev.set_matrices(mv.m, proj.m, normal);
    dev.clear(true, true, 0xFF402010u, 0xFFFF);
    dev.draw(cube);
    dev.swap(1);  // flip on the next vertical blank
  }
  dev.finish();  // every frame drawn and shown

  const driver::DriverStats st = dev.stats();
  std::printf("frames %d, vsyncs %u, triangles rasterized %u, samples written %u\n", frames,
              bus.read32(regs::VSYNC_COUNT), dev.read_counter(regs::Counter::TRI_RASTERIZED),
              dev.read_counter(regs::Counter::SAMPLES_WRITTEN));
  std::printf("driver: %llu MMIO writes, %llu state writes, %llu elided, %llu reads\n",
              static_cast<unsigned long long>(st.writes), static_cast<unsigned long long>(st.state_writes),
              static_cast<unsigned long long>(st.writes_skipped), static_cast<unsigned long long>(st.reads));
  save_ppm(ppm_path, dev.read_front_buffer(), kWidth, kHeight);
  std::printf("last frame: %s\n", ppm_path.c_str());
}

}  // namespace example
