// The command processor's shading ahead (CommandProcessor::shade_ahead: a draw's memo'd vertices
// T&L'd four to a lane group before their first miss) against the scalar path it replaces
// (set_shade_ahead(false)): random draws give the same counters, memory faults and video memory,
// byte for byte. The draws mix what the lookahead must leave to the loop: indices whose vertex
// lies past memory, indices past the memo's limit, index buffers that run off the end of memory,
// u16 and u32 indices, vertex caches of 1 to 16 entries, NaN and zero normals, every light kind
// and fog mode, and back-to-back draws with other states over the same vertices.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "rg1/regs.h"
#include "rtl_model/chip/command_processor.h"

using namespace rg1;
using namespace rg1::regs;

namespace {

constexpr uint32_t kMemory = 1u << 20, kVb = 0x10000, kVertices = 400;

struct Outcome {
  std::vector<uint32_t> counters;
  uint32_t faults = 0;
  std::vector<uint8_t> memory;
};

Outcome draw_sequence(uint32_t seed, uint32_t cache_entries, bool ahead) {
  std::mt19937 rng(seed);
  auto pick = [&](uint32_t n) { return static_cast<uint32_t>(rng() % n); };
  auto uf = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  chip::CommandProcessor cp(kMemory, 0, cache_entries);
  cp.set_shade_ahead(ahead);
  auto reg = [&](uint32_t addr, uint32_t data) { cp.execute(nullptr, {addr, data}); };
  auto regf = [&](uint32_t addr, float f) { reg(addr, core::f2u(f)); };
  reg(FB_SIZE, fb_size::WIDTH.put(64) | fb_size::HEIGHT.put(48));
  for (uint32_t i = 0; i < 3; ++i) reg(COLOR_BASE + 4 * i, 0);
  reg(COLOR_STRIDE, 256);
  reg(DEPTH_BASE, 0x4000);
  reg(VB_BASE, kVb);
  for (uint32_t i = 0; i < 16; ++i) {
    regf(MODELVIEW + 4 * i, i % 5 == 0 ? 1.0f : 0.0f);
    regf(PROJECTION + 4 * i, i % 5 == 0 ? 1.0f : 0.0f);
  }
  reg(CMD_CLEAR, 0xFFFFFFFFu);
  for (uint32_t v = 0; v < kVertices; ++v) {
    float f[6] = {uf(-1.3f, 1.3f), uf(-1.3f, 1.3f), uf(-0.9f, 0.9f), uf(-1, 1), uf(-1, 1), uf(-1, 1)};
    if (pick(40) == 0) f[3] = f[4] = f[5] = 0.0f;
    if (pick(60) == 0) f[pick(6)] = core::u2f(0x7FC00000u);
    for (uint32_t k = 0; k < 6; ++k) cp.memory().write32(kVb + 24 * v + 4 * k, core::f2u(f[k]));
  }
  for (int d = 0; d < 3; ++d) {
    const uint32_t mask = pick(256);
    reg(TNL_CTRL, tnl_ctrl::LIGHTING.put(pick(6) != 0) | tnl_ctrl::SPEC_NEEDS_NDOTL.put(pick(2)) |
                      tnl_ctrl::LOCAL_VIEWER.put(pick(2)) | tnl_ctrl::LIGHT_ENABLE.put(mask));
    for (uint32_t n = 0; n < 8; ++n) {
      reg(light(n, LIGHT_CTRL), light_ctrl::TYPE.put(pick(3)));
      for (uint32_t k = 0; k < 3; ++k) {
        regf(light(n, LIGHT_POSITION) + 4 * k, uf(-2, 2));
        regf(light(n, LIGHT_DIRECTION) + 4 * k, uf(-1, 1));
        regf(light(n, LIGHT_DIFFUSE) + 4 * k, uf(0, 1));
        regf(light(n, LIGHT_SPECULAR) + 4 * k, uf(0, 1));
      }
      regf(light(n, LIGHT_ATTEN), 1.0f);
      regf(light(n, LIGHT_ATTEN) + 4, uf(0, 0.5f));
      regf(light(n, LIGHT_RANGE), pick(3) == 0 ? uf(0.5f, 3) : 1e30f);
      regf(light(n, LIGHT_FALLOFF), pick(4) == 0 ? 0.0f : uf(0, 30));
    }
    for (uint32_t k = 0; k < 3; ++k) {
      regf(MAT_DIFFUSE + 4 * k, uf(0, 1));
      regf(MAT_SPECULAR + 4 * k, pick(3) == 0 ? 0.0f : uf(0, 1));
    }
    regf(MAT_SHININESS, pick(5) == 0 ? 0.0f : uf(0, 200));
    reg(FOG_CTRL, fog_ctrl::MODE.put(pick(4)) | fog_ctrl::RADIAL.put(pick(2)) | fog_ctrl::PER_PIXEL.put(pick(2)));
    regf(FOG_START, uf(-1, 0.5f));
    regf(FOG_END, uf(0.5f, 3));
    regf(FOG_DENSITY, uf(0, 2));

    const bool u32 = pick(2) != 0;
    const uint32_t isize = u32 ? 4 : 2;
    const uint32_t count = 3 * (1 + pick(300)) + pick(3);  // sometimes not a multiple of 3
    // The index buffer in memory, or straddling its end (the last triangles' indices fault).
    const uint32_t ib = pick(4) == 0 ? kMemory - isize * (count / 2) : 0x40000 + 0x1000 * static_cast<uint32_t>(d);
    reg(IB_FORMAT, ib_format::WIDTH.put(u32));
    reg(IB_BASE, ib);
    uint32_t at = pick(kVertices);  // a moving window of recently used vertices, as in a mesh
    for (uint32_t i = 0; i < count; ++i) {
      uint32_t index = (at + pick(24)) % kVertices;
      if (pick(7) == 0) at = (at + 5) % kVertices;
      switch (pick(50)) {
        case 0: index = 60000; break;  // past memory: its fetch faults
        case 1: if (u32) index = chip::ShadedVertexMemo::kMaxIndex + pick(4); break;  // past the memo
        case 2: if (u32) index = 0xFFFFFFFFu; break;
        default: break;
      }
      const uint32_t addr = ib + i * isize;
      if (u32) {
        cp.memory().write32(addr, index);
      } else {
        cp.memory().write16(addr, static_cast<uint16_t>(index));
      }
    }
    reg(CMD_DRAW, cmd_draw::COUNT.put(count));
  }
  Outcome r;
  r.counters.assign(cp.counters().v.begin(), cp.counters().v.end());
  r.faults = cp.memory_faults();
  r.memory.assign(cp.memory().raw(0), cp.memory().raw(0) + 0x8000);  // colour and depth
  return r;
}

}  // namespace

TEST(ChipShadeAhead, CountersFaultsAndPixelsAreTheScalarPaths) {
  int drawn = 0;
  for (uint32_t seed = 1; seed <= 60; ++seed)
    for (uint32_t entries : {1u, 2u, 3u, 16u}) {
      const Outcome lanes = draw_sequence(seed, entries, true), scalar = draw_sequence(seed, entries, false);
      ASSERT_EQ(lanes.counters, scalar.counters) << "seed " << seed << " cache " << entries;
      ASSERT_EQ(lanes.faults, scalar.faults) << "seed " << seed << " cache " << entries;
      ASSERT_TRUE(lanes.memory == scalar.memory) << "seed " << seed << " cache " << entries;
      drawn += lanes.counters[static_cast<uint32_t>(Counter::TRI_RASTERIZED)] > 0;
    }
  EXPECT_GT(drawn, 200);  // the draws reach the pixels
}
