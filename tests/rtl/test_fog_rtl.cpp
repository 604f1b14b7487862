// The fog unit's RTL against the C++ core: every sample's f9 must agree bit for bit with
// core::fog_f9(), under every stall pattern the environment can produce. Per span: shade_span()
// with the RTL installed; per scene: the functional chip with and without it.
//
// The random vector count is RG1_RTL_FOG_VECTORS (default 200 000, about a second); the full
// run of docs/rtl.md is
//   RG1_RTL_FOG_VECTORS=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.Fog*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "driver/device.h"
#include "tests/common/chip_frames.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/core/fog.h"
#include "rtl_model/rtl/fog_rtl.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"

namespace {

using rg1::core::FogCoeffs;
using rg1::core::FogFunc;
using rg1::core::FogKind;
using rg1::rtl::FogRtlEnv;
using rg1::rtl::FogRtlStats;
using rg1::rtl::FogSample;
using rg1::rtl::FogUnitRtl;

uint64_t g_vectors = 0;  // samples compared, over the whole binary

uint64_t random_vector_count() {
  const char* e = std::getenv("RG1_RTL_FOG_VECTORS");
  if (!e || !*e) return 200000;
  const unsigned long long v = std::strtoull(e, nullptr, 10);
  return v ? v : 200000;
}

const char* func_name(FogFunc f) {
  switch (f) {
    case FogFunc::Off: return "off";
    case FogFunc::Vertex: return "vertex";
    case FogFunc::Linear: return "linear";
    case FogFunc::Step: return "step";
    case FogFunc::Exp: return "exp";
    case FogFunc::Exp2: return "exp2";
  }
  return "?";
}

// Runs v through the RTL and requires every f9 to equal the core's. Names the first difference.
FogRtlStats expect_same(FogUnitRtl& rtl, const std::vector<FogSample>& v, const FogRtlEnv& env, const char* what) {
  rtl.set_env(env);
  std::vector<uint16_t> got(v.size(), 0xFFFF);
  const FogRtlStats st = rtl.run(v.data(), v.size(), got.data());
  size_t bad = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const uint32_t want = rg1::core::fog_f9(v[i].c, v[i].v, v[i].q);
    if (got[i] != want) {
      if (bad++ == 0) {
        ADD_FAILURE() << what << ": sample " << i << " (" << func_name(v[i].c.func) << ", a = " << v[i].c.a
                      << ", g = " << v[i].c.g << ", v = " << v[i].v << ", q = " << v[i].q << "): rtl " << got[i]
                      << ", core " << want;
      }
    }
  }
  EXPECT_EQ(bad, 0u) << what << ": samples that differ out of " << v.size();
  g_vectors += v.size();
  return st;
}

constexpr int64_t kQOne = int64_t{1} << 40;  // Q = 1.0 in the plane's 0.24 + 16 extra bits

// The fog planes' values a real triangle produces: Q in (0, 1], DQ = r·Q, both with the planes'
// 16 extra bits, now and then slightly outside (rounding) or at the ends.
void random_planes(std::mt19937_64& rng, int64_t& v, int64_t& q) {
  std::uniform_int_distribution<int> pick(0, 15);
  const int k = pick(rng);
  const int64_t qmax = k == 0 ? std::numeric_limits<int64_t>::max() : kQOne + (kQOne >> 4);
  q = std::uniform_int_distribution<int64_t>(k == 1 ? -1000 : 1, qmax)(rng);
  if (k == 2) q = std::uniform_int_distribution<int64_t>(1, 1 << 20)(rng);  // far away: small Q
  const double r = std::uniform_real_distribution<double>(k == 3 ? -0.01 : 0.0, k == 4 ? 1.01 : 1.0)(rng);
  v = static_cast<int64_t>(r * static_cast<double>(q));
  if (k == 5) v = q;
  if (k == 6) v = q - 1;
  if (k == 7) v = 0;
}

float random_distance(std::mt19937_64& rng) {
  static const float kEdge[] = {0.0f, 1e-6f, 0.3f, 1.0f, 30.0f, 1000.0f, 1e7f, -5.0f};
  std::uniform_int_distribution<int> pick(0, 11);
  const int k = pick(rng);
  if (k < 8) return kEdge[k];
  return std::exp(std::uniform_real_distribution<float>(-4.0f, 8.0f)(rng));
}

// Setup's constants for random fog state and triangles, and raw coefficients anywhere in their
// documented range (fog.h), so the datapath sees every bit pattern setup can give it.
FogCoeffs random_coeffs(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, 9);
  const int k = pick(rng);
  if (k < 6) {
    static const FogKind kKinds[] = {FogKind::Linear, FogKind::Exp, FogKind::Exp2};
    const FogKind kind = k == 0 ? FogKind::Off : kKinds[std::uniform_int_distribution<int>(0, 2)(rng)];
    const bool per_pixel = k != 1;
    float start = random_distance(rng), end = random_distance(rng);
    if (std::uniform_int_distribution<int>(0, 7)(rng) == 0) end = start;
    static const float kDensity[] = {0.0f, -1.0f, 1e-6f, 0.05f, 0.5f, 3.0f, 1e6f, std::nanf("")};
    const float density = kDensity[std::uniform_int_distribution<int>(0, 7)(rng)];
    return rg1::core::fog_coeffs(kind, per_pixel, start, end, density, std::fabs(random_distance(rng)));
  }
  FogCoeffs c;
  static const FogFunc kFuncs[] = {FogFunc::Linear, FogFunc::Step, FogFunc::Exp, FogFunc::Exp2};
  c.func = kFuncs[k - 6];
  switch (c.func) {
    case FogFunc::Linear:
      c.a = std::uniform_int_distribution<int64_t>(-rg1::core::kFogLinearAMax, rg1::core::kFogLinearAMax)(rng);
      c.g = std::uniform_int_distribution<int64_t>(-rg1::core::kFogLinearGMax, rg1::core::kFogLinearGMax)(rng);
      if (std::uniform_int_distribution<int>(0, 1)(rng)) {  // a ramp inside r in [0, 1]
        c.g >>= std::uniform_int_distribution<int>(0, 30)(rng);
        c.a = -c.g * std::uniform_int_distribution<int64_t>(-(1 << 22), (1 << 24) + (1 << 22))(rng);
      }
      break;
    case FogFunc::Step:
      c.a = std::uniform_int_distribution<int64_t>(0, rg1::core::kFogStepNever)(rng);
      break;
    default:
      c.a = std::uniform_int_distribution<int64_t>(0, rg1::core::kFogKMax)(rng) >>
            std::uniform_int_distribution<int>(0, 39)(rng);
      break;
  }
  return c;
}

TEST(Rtl, FogRandomVectorsAgreeWithTheCore) {
  const uint64_t total = random_vector_count();
  std::mt19937_64 rng(2027);
  FogUnitRtl rtl;
  uint64_t done = 0;
  int runs = 0;
  while (done < total) {
    // A run: a length, a stall setting, and triangles of random length within it.
    const size_t n = std::min<uint64_t>(total - done, std::uniform_int_distribution<size_t>(1, 6000)(rng));
    std::vector<FogSample> v;
    v.reserve(n);
    while (v.size() < n) {
      const FogCoeffs c = random_coeffs(rng);
      const size_t tri = std::uniform_int_distribution<size_t>(1, 64)(rng);
      for (size_t i = 0; i < tri && v.size() < n; ++i) {
        FogSample s;
        s.c = c;
        if (c.func == FogFunc::Vertex || c.func == FogFunc::Off) {
          s.v = std::uniform_int_distribution<int64_t>(-(int64_t{1} << 34), int64_t{300} << 24)(rng);
          if (i % 17 == 3) s.v = std::uniform_int_distribution<int64_t>(std::numeric_limits<int64_t>::min(),
                                                                        std::numeric_limits<int64_t>::max())(rng);
          s.q = std::uniform_int_distribution<int64_t>(std::numeric_limits<int64_t>::min(),
                                                       std::numeric_limits<int64_t>::max())(rng);  // unused
        } else {
          random_planes(rng, s.v, s.q);
        }
        v.push_back(s);
      }
    }
    static const uint32_t kStall[] = {0, 0, 16, 64, 128, 200};
    FogRtlEnv env;
    env.in_stall = kStall[std::uniform_int_distribution<int>(0, 5)(rng)];
    env.out_stall = kStall[std::uniform_int_distribution<int>(0, 5)(rng)];
    env.seed = rng();
    expect_same(rtl, v, env, "random run");
    if (HasFailure()) return;
    done += n;
    ++runs;
  }
  std::printf("fog RTL random: %llu samples in %d runs\n", static_cast<unsigned long long>(done), runs);
}

// Directed corners: every function; density 0, negative, NaN, tiny, 10^6; start == end (a step,
// including at r = 0 and r = 1); start > end; d_max 0; the fog coordinate (the plane, or r) at
// 0, 1 LSB, just below and at its maximum; coefficients at their range ends.
TEST(Rtl, FogEveryFunctionAtTheCorners) {
  std::vector<FogCoeffs> coeffs;
  const float nan = std::nanf("");
  const float dists[] = {0.0f, 1e-6f, 1.0f, 30.0f, 1e7f};
  const float ramps[][2] = {{2.0f, 30.0f}, {30.0f, 2.0f}, {0.0f, 0.0f}, {5.0f, 5.0f}, {30.0f, 30.0f},
                            {-1000.0f, 1000.0f}, {15.0f, 15.0001f}, {0.0f, 1e-30f}, {nan, 1.0f},
                            {1.0f, nan}, {-3e38f, 3e38f}};
  const float densities[] = {0.0f, -1.0f, nan, 1e-6f, 0.05f, 1.0f, 1e6f, 3e38f};
  for (const float dmax : dists) {
    for (const auto& r : ramps) coeffs.push_back(rg1::core::fog_coeffs(FogKind::Linear, true, r[0], r[1], 1.0f, dmax));
    for (const float rho : densities) {
      coeffs.push_back(rg1::core::fog_coeffs(FogKind::Exp, true, 0, 1, rho, dmax));
      coeffs.push_back(rg1::core::fog_coeffs(FogKind::Exp2, true, 0, 1, rho, dmax));
    }
  }
  coeffs.push_back(rg1::core::fog_coeffs(FogKind::Off, true, 0, 1, 1, 1));
  coeffs.push_back(rg1::core::fog_coeffs(FogKind::Exp, false, 0, 1, 1, 1));
  using rg1::core::kFogKMax;
  using rg1::core::kFogLinearAMax;
  using rg1::core::kFogLinearGMax;
  coeffs.push_back({FogFunc::Linear, kFogLinearAMax, kFogLinearGMax});
  coeffs.push_back({FogFunc::Linear, -kFogLinearAMax, -kFogLinearGMax});
  coeffs.push_back({FogFunc::Linear, kFogLinearAMax, -kFogLinearGMax});
  coeffs.push_back({FogFunc::Linear, -kFogLinearAMax, kFogLinearGMax});
  coeffs.push_back({FogFunc::Step, 0, 0});
  coeffs.push_back({FogFunc::Step, 1 << 24, 0});
  coeffs.push_back({FogFunc::Step, rg1::core::kFogStepNever, 0});
  coeffs.push_back({FogFunc::Exp, kFogKMax, 0});
  coeffs.push_back({FogFunc::Exp2, kFogKMax, 0});
  coeffs.push_back({FogFunc::Exp, 1, 0});
  coeffs.push_back({FogFunc::Exp2, 1, 0});

  const int64_t big = std::numeric_limits<int64_t>::max(), small = std::numeric_limits<int64_t>::min();
  const int64_t qs[] = {kQOne, 1, 2, kQOne - 1, 1 << 20, big, 0, -1, small};
  std::vector<FogSample> v;
  for (const FogCoeffs& c : coeffs) {
    for (const int64_t q : qs) {
      const int64_t vs[] = {0, 1, -1, q / 2, q == small ? q : q - 1, q, q == big ? q : q + 1, q / 3, big, small, q / 1000};
      for (const int64_t x : vs) v.push_back(FogSample{c, x, q});
    }
    // Per-vertex plane values at the rounding and clamping edges.
    const int64_t fv[] = {0, (1 << 23) - 1, 1 << 23, int64_t{256} << 24, (int64_t{256} << 24) + (1 << 23),
                          (int64_t{257} << 24), -1, big, small, big - (1 << 23), big - (1 << 23) + 1};
    for (const int64_t x : fv) v.push_back(FogSample{c, x, kQOne});
  }
  FogUnitRtl rtl;
  const FogRtlEnv envs[] = {{0, 0, 1}, {128, 128, 7}, {0, 230, 9}, {230, 0, 11}};
  for (const FogRtlEnv& e : envs) expect_same(rtl, v, e, "corners");

  // The core's own ends: the step at r = r0 exactly, a d_max of 0, and density 10^6 fog at once.
  const FogCoeffs step = rg1::core::fog_coeffs(FogKind::Linear, true, 5.0f, 5.0f, 1, 10.0f);
  EXPECT_EQ(step.func, FogFunc::Step);
  EXPECT_EQ(step.a, 1 << 23);
  EXPECT_EQ(rg1::core::fog_f9(step, kQOne / 2, kQOne), 256u);  // d = start: fogged
  EXPECT_EQ(rg1::core::fog_f9(step, kQOne / 2 - (1 << 17), kQOne), 0u);
  const FogCoeffs dense = rg1::core::fog_coeffs(FogKind::Exp, true, 0, 1, 1e6f, 10.0f);
  EXPECT_EQ(rg1::core::fog_f9(dense, kQOne / 1000, kQOne), 256u);
  EXPECT_EQ(rg1::core::fog_f9(dense, 0, kQOne), 0u);  // d = 0: no fog
}

// The exp2 table through the RTL: every entry j at every integer part, with the interpolation
// fraction at 0, 1, 127, 128 and 255. With r = 1 (DQ >= Q) exp's x is K itself.
TEST(Rtl, FogExp2TableEveryEntry) {
  std::vector<FogSample> v;
  for (uint32_t xi = 0; xi < 32; ++xi) {
    for (uint32_t j = 0; j < 256; ++j) {
      for (const uint32_t t : {0u, 1u, 127u, 128u, 255u}) {
        v.push_back(FogSample{{FogFunc::Exp, int64_t{xi << 16 | j << 8 | t}, 0}, kQOne, kQOne});
      }
    }
  }
  FogUnitRtl rtl;
  expect_same(rtl, v, FogRtlEnv{}, "table");
}

TEST(Rtl, FogStallsChangeTimeOnly) {
  std::mt19937_64 rng(5);
  std::vector<FogSample> v;
  for (int i = 0; i < 4000; ++i) {
    FogSample s;
    s.c = random_coeffs(rng);
    random_planes(rng, s.v, s.q);
    v.push_back(s);
  }
  FogUnitRtl rtl;
  const FogRtlStats base = expect_same(rtl, v, FogRtlEnv{}, "no stalls");
  EXPECT_EQ(base.cycles, v.size() + 16);
  const FogRtlEnv envs[] = {{100, 0, 3}, {0, 100, 4}, {100, 100, 5}, {250, 0, 6}, {0, 250, 7}};
  for (const FogRtlEnv& e : envs) {
    const FogRtlStats st = expect_same(rtl, v, e, "stalled");
    EXPECT_GT(st.cycles, base.cycles) << e.in_stall << "/" << e.out_stall;
  }
}

TEST(Rtl, FogThroughputIsOneSamplePerClock) {
  FogUnitRtl rtl;
  std::vector<FogSample> v(8192, FogSample{rg1::core::fog_coeffs(FogKind::Exp2, true, 0, 1, 0.1f, 40.0f), kQOne / 3, kQOne});
  std::vector<uint16_t> out(v.size());
  EXPECT_EQ(rtl.run(v.data(), v.size(), out.data()).cycles, 8192u + 16);
  EXPECT_EQ(rtl.run(v.data(), 1, out.data()).cycles, 17u);  // latency 16, then the handshake
  rg1::core::FogSpan span;
  span.count = 64;
  span.c = v[0].c;
  span.v = kQOne / 4;
  span.dv = 1 << 30;
  span.q = kQOne;
  rg1::core::FogSpanResult r;
  rtl.process_span(span, out.data(), r);
  EXPECT_EQ(r.cycles, 64u + 16);
  std::vector<uint16_t> ref(64);
  rg1::core::FogUnitCore core;
  core.process_span(span, ref.data(), r);
  for (int i = 0; i < 64; ++i) EXPECT_EQ(out[i], ref[i]) << i;
  g_vectors += 8192 + 1 + 64;
}

// Whole scenes through the functional chip with the RTL fog unit installed: same image, memory
// and counters as the C++ core, for every fog function per vertex and per pixel.
using Frame = rg1::test::ChipFrame;
const auto render_frame = rg1::test::render_with_units;

TEST(Rtl, FogChipScenesIdenticalWithTheRtlFogUnit) {
  using namespace rg1;
  const scene::FogMode modes[] = {scene::FogMode::Linear, scene::FogMode::Exp, scene::FogMode::Exp2};
  for (const scene::FogMode mode : modes) {
    for (const bool per_pixel : {true, false}) {
      scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/fog.json");
      s.viewport = {96, 72};  // few pixels keep the verilated run short
      s.fog.mode = mode;
      s.fog.per_pixel = per_pixel;
      s.fog.density = 0.08;
      const std::string what = std::string(mode == scene::FogMode::Linear ? "linear" : mode == scene::FogMode::Exp ? "exp" : "exp2") +
                               (per_pixel ? " per pixel" : " per vertex");
      rtl::FogUnitRtl fog;
      core::PixelUnits units;
      units.fog = &fog;
      const Frame a = render_frame(s, {}), b = render_frame(s, units);
      EXPECT_EQ(a.image, b.image) << what;
      EXPECT_TRUE(a.memory == b.memory) << what;
      EXPECT_EQ(a.counters.v, b.counters.v) << what;
      EXPECT_GT(fog.cycles(), 1000u) << what;
    }
  }
}

// Printed last so the figure covers every test that ran in this process.
class VectorCount : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("fog RTL vs core: %llu samples compared\n", static_cast<unsigned long long>(g_vectors));
  }
};
[[maybe_unused]] const auto* const g_env = ::testing::AddGlobalTestEnvironment(new VectorCount);

}  // namespace
