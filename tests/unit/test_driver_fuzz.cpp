// DriverFuzz.*: random driver call sequences with random, often invalid, arguments on the
// functional chip. Every call either succeeds or throws DriverError, and a refused call puts
// nothing on the bus, so the chip is never left half-configured; the sequence ends with a
// frame that must still draw and read back. RG1_DRIVER_FUZZ_CALLS sets the calls per seed
// (CI default 400; the full run: RG1_DRIVER_FUZZ_CALLS=20000).
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "platform/functional_board.h"
#include "sim/capture/capture.h"

using namespace rg1;
using namespace rg1::regs;

namespace {

int calls_per_seed() {
  const char* v = std::getenv("RG1_DRIVER_FUZZ_CALLS");
  return v ? std::max(1, std::atoi(v)) : 400;
}

class Fuzzer {
 public:
  explicit Fuzzer(uint32_t seed) : rng_(seed) {}
  uint32_t pick(uint32_t n) { return static_cast<uint32_t>(rng_() % n); }
  int range(int lo, int hi) { return lo + static_cast<int>(pick(static_cast<uint32_t>(hi - lo + 1))); }
  // Mostly ordinary floats, sometimes the values a driver must not pass on.
  float value() {
    switch (pick(12)) {
      case 0: return std::numeric_limits<float>::quiet_NaN();
      case 1: return std::numeric_limits<float>::infinity();
      case 2: return -std::numeric_limits<float>::infinity();
      case 3: return 1e30f;
      default: return static_cast<float>(range(-400, 400)) / 100.0f;
    }
  }
  void fill(float* v, int n) {
    for (int i = 0; i < n; ++i) v[i] = value();
  }

 private:
  std::mt19937 rng_;
};

}  // namespace

TEST(DriverFuzz, RandomCallsNeverCrashAndRefusedCallsWriteNothing) {
  const int calls = calls_per_seed();
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    Fuzzer fz(seed);
    const int buffers = 2 + static_cast<int>(seed % 2);
    platform::FunctionalBoard board({1u << 20});
    capture::Capture cap;
    capture::Recorder rec(board.bus(), cap);
    driver::Device dev(rec, board.memory_bytes());
    std::vector<driver::MeshBuffer> meshes;
    uint64_t refused = 0, done = 0;
    for (int i = 0; i < calls; ++i) {
      const size_t before = cap.records.size();
      const uint32_t what = fz.pick(12);
      try {
        switch (what) {
          case 0: {
            driver::FramebufferConfig fb;
            fb.width = fz.range(-2, 700);
            fb.height = fz.range(-2, 500);
            // 1..4: refused counts, and changes of BUFFER_COUNT on a configured chip, which
            // renumber its flip chain (DriverReconfigure.*).
            fb.buffers = static_cast<int>(1 + fz.pick(4));
            fb.color = static_cast<driver::Color>(fz.pick(3));
            fb.depth = static_cast<driver::Depth>(fz.pick(4));
            fb.aa = static_cast<driver::Aa>(fz.pick(7));
            for (uint32_t j = fz.pick(18); j > 0; --j)
              fb.jitter.emplace_back(static_cast<uint8_t>(fz.pick(20)), static_cast<uint8_t>(fz.pick(20)));
            dev.configure(fb);
            break;
          }
          case 1: {
            std::vector<float> v(static_cast<size_t>(fz.range(0, 40)));
            fz.fill(v.data(), static_cast<int>(v.size()));
            std::vector<uint32_t> idx(static_cast<size_t>(fz.range(0, 13)));
            for (uint32_t& k : idx) k = fz.pick(9);
            meshes.push_back(dev.upload_mesh(v, idx));
            break;
          }
          case 2: {
            float mv[16], pr[16], nm[9];
            fz.fill(mv, 16);
            fz.fill(pr, 16);
            fz.fill(nm, 9);
            dev.set_matrices(mv, pr, nm);
            break;
          }
          case 3: {
            std::vector<driver::Light> lights(fz.pick(11));
            for (driver::Light& l : lights) {
              l.type = static_cast<light_ctrl::Type>(fz.pick(4));
              fz.fill(l.position, 3);
              fz.fill(l.direction, 3);
              l.range = fz.value();
            }
            dev.set_lights(lights);
            break;
          }
          case 4: {
            driver::Material m;
            fz.fill(m.diffuse, 3);
            m.shininess = fz.value();
            dev.set_material(m);
            break;
          }
          case 5: {
            driver::RasterState r;
            r.cull = static_cast<render_ctrl::Cull>(fz.pick(4));
            r.depth_func = static_cast<render_ctrl::DepthFunc>(fz.pick(9));
            dev.set_raster(r);
            break;
          }
          case 6: {
            driver::FogState f;
            f.mode = static_cast<fog_ctrl::Mode>(fz.pick(5));
            f.start = fz.value();
            f.end = fz.value();
            f.density = fz.value();
            dev.set_fog(f);
            break;
          }
          case 7: dev.set_scissor(fz.range(-5, 700), fz.range(-5, 500), fz.range(-5, 700), fz.range(-5, 500)); break;
          case 8: dev.clear(fz.pick(2), fz.pick(2), static_cast<uint32_t>(fz.pick(1u << 31)), fz.pick(0x2000000)); break;
          case 9: {
            if (meshes.empty()) break;
            const driver::MeshBuffer& m = meshes[fz.pick(static_cast<uint32_t>(meshes.size()))];
            if (fz.pick(2)) dev.draw(m);
            else dev.draw(m, fz.pick(16), fz.pick(16));
            break;
          }
          case 10: dev.swap(fz.range(-3, 20)); break;
          default: dev.wait_fence(fz.pick(2) ? dev.fence() : fz.pick(1000)); break;
        }
        ++done;
      } catch (const driver::DriverError& e) {
        ++refused;
        ASSERT_EQ(cap.records.size(), before) << "seed " << seed << " call " << i << " (" << what << ") wrote before refusing: " << e.what();
      }
    }
    EXPECT_GT(refused, 0u);
    EXPECT_GT(done, 0u);
    // Whatever happened, the chip took nothing it refused and a plain frame still works.
    EXPECT_EQ(board.chip().host().bus_errors(), 0u) << "seed " << seed;
    EXPECT_EQ(board.chip().host().bad_values(), 0u) << "seed " << seed;
    driver::FramebufferConfig fb;
    fb.width = 32;
    fb.height = 16;
    fb.buffers = buffers;
    dev.configure(fb);
    dev.clear(true, true, 0xFF112233u, 0xFFFF);
    dev.swap(0);
    const std::vector<uint8_t> px = dev.read_front_buffer();
    EXPECT_EQ(px[0], 0x33);
    EXPECT_EQ(px[2], 0x11);
  }
}
