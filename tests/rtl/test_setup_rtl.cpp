// Triangle setup's RTL against the C++ core: for every triangle the outcome and every field
// setup_fixed() writes for it (face, oriented vertices, area2, bounding box, edge functions,
// fill-rule bias, plane numerators nx, ny, nc and gradients dx, dy of every plane the state
// uses) must agree bit for bit, under random valid/ready stalls on both sides. Inputs come both
// straight as integers over the RTL's whole input range and from the chip's binary32 front
// (setup_input() on clip-space vertices).
//
// Random triangle count: RG1_RTL_SETUP_TRIANGLES (default 20000, well under a second). The full
// run, quoted in docs/rtl.md:
//   RG1_RTL_SETUP_TRIANGLES=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.Setup*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtl_model/core/setup_if.h"
#include "rtl_model/rtl/setup_rtl.h"
#include "tests/common/setup_corners.h"

namespace {

using namespace rg1::core;
using rg1::rtl::SetupRtl;
using rg1::rtl::SetupRtlEnv;
using rg1::rtl::SetupRtlStats;
using rg1::test::tri;

__extension__ typedef unsigned __int128 u128;  // GCC and Clang, as core::i128

uint64_t env_count(const char* name, uint64_t def) {
  const char* v = std::getenv(name);
  if (!v || !*v) return def;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v, &end, 10);
  return (end && *end == 0) ? n : def;
}

// Triangles compared over the whole binary, by outcome, printed by each test that adds to them.
uint64_t g_by_outcome[4] = {};

void print_counts(const char* what) {
  std::printf("[ %s ] triangles compared: ok %llu, culled %llu, zero area %llu, offscreen %llu (running totals)\n",
              what, static_cast<unsigned long long>(g_by_outcome[0]),
              static_cast<unsigned long long>(g_by_outcome[1]), static_cast<unsigned long long>(g_by_outcome[2]),
              static_cast<unsigned long long>(g_by_outcome[3]));
}

constexpr int64_t kColorMax = 65280, kFogMax = 65536, kQMax = int64_t{1} << 24;
constexpr int64_t kZ24Max = int64_t{16777215} * 256, kZ16Max = int64_t{65535} * 256;

std::string describe(const SetupInput& in) {
  std::string s;
  for (int i = 0; i < 3; ++i) s += "(" + std::to_string(in.xs[i]) + ", " + std::to_string(in.ys[i]) + ") ";
  return s;
}

std::string i128_str(i128 v) {
  const bool neg = v < 0;
  u128 u = neg ? -static_cast<u128>(v) : static_cast<u128>(v);
  std::string s;
  do {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(u % 10)));
    u /= 10;
  } while (u);
  return neg ? "-" + s : s;
}

// The fields setup_fixed() wrote for outcome `o`, equal in both; "" when they are.
std::string differ(SetupOutcome o, const Triangle& a, const Triangle& b) {
  if (o == SetupOutcome::ZeroArea) return "";
  if (a.front != b.front) return "front";
  if (o == SetupOutcome::CulledBack) return "";
  for (int i = 0; i < 3; ++i)
    if (a.x[i] != b.x[i] || a.y[i] != b.y[i]) return "vertex " + std::to_string(i);
  if (a.area2 != b.area2) return "area2 " + std::to_string(a.area2) + " vs " + std::to_string(b.area2);
  if (a.bbox.x0 != b.bbox.x0 || a.bbox.y0 != b.bbox.y0 || a.bbox.x1 != b.bbox.x1 || a.bbox.y1 != b.bbox.y1)
    return "bbox";
  if (o == SetupOutcome::Offscreen) return "";
  for (int k = 0; k < 3; ++k) {
    if (a.A[k] != b.A[k] || a.B[k] != b.B[k] || a.C[k] != b.C[k]) return "edge " + std::to_string(k);
    if (a.bias[k] != b.bias[k]) return "bias " + std::to_string(k);
  }
  if (a.plane_count != b.plane_count) return "plane_count";
  if (a.fog_dmax != b.fog_dmax) return "fog_dmax";
  for (int p = 0; p < a.plane_count; ++p) {
    const Plane &pa = a.plane[p], &pb = b.plane[p];
    const std::string n = "plane " + std::to_string(p) + " ";
    if (pa.nx != pb.nx) return n + "nx " + i128_str(pa.nx) + " vs " + i128_str(pb.nx);
    if (pa.ny != pb.ny) return n + "ny " + i128_str(pa.ny) + " vs " + i128_str(pb.ny);
    if (pa.nc != pb.nc) return n + "nc " + i128_str(pa.nc) + " vs " + i128_str(pb.nc);
    if (pa.dx != pb.dx) return n + "dx " + std::to_string(pa.dx) + " vs " + std::to_string(pb.dx);
    if (pa.dy != pb.dy) return n + "dy " + std::to_string(pa.dy) + " vs " + std::to_string(pb.dy);
  }
  return "";
}

// Runs the triangles through `rtl` under its current stalls and requires the core's results.
// Returns the run's statistics; fails (once) on the first triangle that differs.
SetupRtlStats expect_same(SetupRtl& rtl, const SetupState& s, const std::vector<SetupInput>& in,
                          const std::string& what) {
  const size_t n = in.size();
  std::vector<SetupOutcome> ro(n, SetupOutcome::Ok), go(n, SetupOutcome::Ok);
  std::vector<Triangle> rt(n), gt(n);
  for (size_t i = 0; i < n; ++i) ro[i] = setup_fixed(s, in[i], rt[i]);
  const SetupRtlStats st = rtl.run(s, in.data(), n, go.data(), gt.data());
  for (size_t i = 0; i < n; ++i) {
    if (go[i] != ro[i]) {
      ADD_FAILURE() << what << ": triangle " << i << " " << describe(in[i]) << ": outcome rtl "
                    << static_cast<int>(go[i]) << ", core " << static_cast<int>(ro[i]);
      return st;
    }
    const std::string d = differ(ro[i], gt[i], rt[i]);
    if (!d.empty()) {
      ADD_FAILURE() << what << ": triangle " << i << " " << describe(in[i]) << " (outcome "
                    << static_cast<int>(ro[i]) << "): " << d << " (rtl vs core)";
      return st;
    }
    ++g_by_outcome[static_cast<int>(ro[i])];
  }
  return st;
}

// Each set without stalls and under heavy stalls on both sides.
void expect_same_stalled(SetupRtl& rtl, const SetupState& s, const std::vector<SetupInput>& in,
                         const std::string& what, uint64_t seed) {
  rtl.set_env({});
  expect_same(rtl, s, in, what + " (no stalls)");
  rtl.set_env({200, 200, seed});
  expect_same(rtl, s, in, what + " (stalls 200/256)");
  rtl.set_env({});
}

// Maximum gradients: vertex `hot` at each plane's largest value (or the port's), the others 0.
void max_gradient(SetupInput& in, int hot, bool port_max) {
  const int64_t top[kPlaneCount] = {kColorMax, kColorMax, kColorMax, kZ24Max, kFogMax, kQMax, kQMax};
  for (int p = 0; p < kPlaneCount; ++p)
    for (int i = 0; i < 3; ++i) in.val[p][i] = i == hot ? (port_max ? SetupRtl::kMaxValue : top[p]) : 0;
}

SetupState state_all_planes(CullFace cull) {
  SetupState s;
  s.cull = cull;
  s.z24 = true;
  s.fog_per_pixel = true;
  return s;
}

TEST(Rtl, SetupDirectedCornersAgreeWithTheCore) {
  SetupRtl rtl;
  const std::vector<rg1::test::CornerTriangle> cases = rg1::test::setup_corner_triangles(SetupRtl::kMaxCoord);
  for (int cull = 0; cull < 4; ++cull) {
    for (const rg1::test::CornerTriangle& c : cases) {
      for (int order = 0; order < 6; ++order) {
        // Every vertex order: both windings, each vertex first (face, orientation, cull).
        static const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
        std::vector<SetupInput> set;
        for (int g = 0; g < 4; ++g) {
          SetupInput in;
          for (int i = 0; i < 3; ++i) {
            in.xs[i] = c.in.xs[perm[order][i]];
            in.ys[i] = c.in.ys[perm[order][i]];
          }
          if (g < 3) {
            max_gradient(in, g, false);
          } else {
            max_gradient(in, order % 3, true);  // the port's maximum: gradients that wrap int64
          }
          in.fog_dmax = 3.5f;
          set.push_back(in);
        }
        SetupState s = state_all_planes(static_cast<CullFace>(cull));
        s.width = 640;
        s.height = 480;
        expect_same_stalled(rtl, s, set, std::string(c.name) + ", cull " + std::to_string(cull) +
                                             ", order " + std::to_string(order), 7 + static_cast<uint64_t>(order));
      }
    }
  }
  print_counts("directed");
}

TEST(Rtl, SetupGradientTiesRoundHalfUp) {
  // round_div rounds half up; a gradient lands exactly on a half only when area2 has a factor
  // 2^21, which random triangles almost never give. (0, 0), (1024, 1), (0, 2048) has area2 =
  // 2^21 and A = (-1, -2047, 2048), so nx = -2047 v0 + 2048 v1 - v2 is odd, a tie, whenever
  // v0 + v2 is odd. Translations keep A, B and area2; swapping x and y moves the tie to dy.
  std::mt19937_64 rng(21);
  SetupRtl rtl;
  const SetupState s = state_all_planes(CullFace::None);
  std::vector<SetupInput> set;
  uint64_t ties = 0;
  for (int n = 0; n < 400; ++n) {
    const int32_t bx[3] = {0, 1024, 0}, by[3] = {0, 1, 2048};
    const bool swap_xy = n % 2 != 0;
    // Anywhere the triangle still touches the 640 x 480 viewport (1/16 px).
    const int32_t tx = static_cast<int32_t>(rng() % 10000) - 1000, ty = static_cast<int32_t>(rng() % 7000) - 1000;
    static const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    const int* pm = perm[n % 6];
    SetupInput in;
    int64_t v[kPlaneCount][3];
    for (int p = 0; p < kPlaneCount; ++p) {
      // v0 + v2 odd: the sign of nx then follows the draw.
      v[p][0] = static_cast<int64_t>(rng() % 65281);
      v[p][1] = static_cast<int64_t>(rng() % 65281);
      v[p][2] = static_cast<int64_t>(rng() % 65280);
      if ((v[p][0] + v[p][2]) % 2 == 0) ++v[p][2];
    }
    for (int i = 0; i < 3; ++i) {
      const int j = pm[i];
      in.xs[i] = (swap_xy ? by[j] : bx[j]) + tx;
      in.ys[i] = (swap_xy ? bx[j] : by[j]) + ty;
      for (int p = 0; p < kPlaneCount; ++p) in.val[p][i] = v[p][j];
    }
    Triangle t;
    ASSERT_EQ(setup_fixed(s, in, t), SetupOutcome::Ok);
    ASSERT_EQ(t.area2, int64_t{1} << 21);
    for (int p = 0; p < kPlaneCount; ++p) {
      const i128 n2 = (swap_xy ? t.plane[p].ny : t.plane[p].nx) * (static_cast<i128>(1) << 20);
      const i128 r = n2 - static_cast<i128>(floor_div<i128>(n2, t.area2)) * t.area2;
      if (2 * r == t.area2) ++ties;
    }
    set.push_back(in);
  }
  EXPECT_EQ(ties, 400u * kPlaneCount);  // every gradient of the set is a tie
  expect_same_stalled(rtl, s, set, "ties", 21);
  print_counts("ties");
}

TEST(Rtl, SetupCullsBothFacesInBothOrders) {
  // A counter-clockwise (in NDC: negative window area, front) and a clockwise triangle, each
  // in all three rotations, against every cull mode, including the field value 3, which the
  // core treats as no culling.
  SetupRtl rtl;
  const SetupInput front = tri(100, 100, 100, 900, 900, 100);  // signed area < 0
  const SetupInput back = tri(100, 100, 900, 100, 100, 900);
  uint64_t checked = 0;
  for (int cull = 0; cull < 4; ++cull) {
    SetupState s;
    s.cull = static_cast<CullFace>(cull);
    std::vector<SetupInput> set;
    for (const SetupInput* base : {&front, &back}) {
      for (int r = 0; r < 3; ++r) {
        SetupInput in;
        for (int i = 0; i < 3; ++i) {
          in.xs[i] = base->xs[(i + r) % 3];
          in.ys[i] = base->ys[(i + r) % 3];
          in.val[kPlaneR][i] = 1000 * (i + 1);
        }
        set.push_back(in);
      }
    }
    std::vector<SetupOutcome> o(set.size());
    std::vector<Triangle> t(set.size());
    rtl.run(s, set.data(), set.size(), o.data(), t.data());
    for (size_t i = 0; i < set.size(); ++i) {
      const bool is_front = i < 3;
      EXPECT_TRUE(t[i].front == is_front) << "cull " << cull << " triangle " << i;
      const bool culled = (cull == 1 && !is_front) || (cull == 2 && is_front);
      EXPECT_EQ(o[i], culled ? SetupOutcome::CulledBack : SetupOutcome::Ok) << "cull " << cull << " triangle " << i;
      if (!culled) {
        EXPECT_GT(t[i].area2, 0);
      }
      ++checked;
    }
    expect_same_stalled(rtl, s, set, "cull " + std::to_string(cull), 3);
  }
  EXPECT_EQ(checked, 24u);
  print_counts("cull");
}

// Random inputs over the RTL's whole range, shaped to hit every outcome and corner often.
SetupInput random_input(std::mt19937_64& rng, const SetupState& s) {
  const auto uni = [&](int64_t lo, int64_t hi) {
    return lo + static_cast<int64_t>(rng() % static_cast<uint64_t>(hi - lo + 1));
  };
  SetupInput in;
  const int kind = static_cast<int>(rng() % 8);
  const int32_t R = SetupRtl::kMaxCoord;
  const int64_t cx = uni(-256, s.width * 16 + 256), cy = uni(-256, s.height * 16 + 256);
  const int64_t size = int64_t{1} << uni(0, 17);
  for (int i = 0; i < 3; ++i) {
    int64_t x = 0, y = 0;
    switch (kind) {
      case 0: x = uni(-R, R); y = uni(-R, R); break;                        // anywhere
      case 1: x = uni(-65536, 65536); y = uni(-65536, 65536); break;         // guard band
      case 2: case 3: x = cx + uni(-size, size); y = cy + uni(-size, size); break;  // near the view
      case 4: x = (cx & ~int64_t{15}) + 16 * uni(-8, 8); y = (cy & ~int64_t{15}) + 16 * uni(-8, 8); break;
      case 5:  // slivers: two vertices close, the third far away
        if (i < 2) {
          x = cx + uni(-2, 2);
          y = cy + uni(-2, 2);
        } else {
          x = cx + uni(-65536, 65536);
          y = cy + uni(-65536, 65536);
        }
        break;
      case 6:  // collinear or coincident (zero area) most of the time
        x = cx + i * uni(-3, 3) * 64;
        y = cy + i * uni(-3, 3) * 64;
        if (rng() % 2) y = cy + (x - cx) * 2;
        break;
      default: x = cx + uni(-40, 40); y = cy + uni(-40, 40); break;            // tiny
    }
    in.xs[i] = static_cast<int32_t>(std::clamp<int64_t>(x, -R, R));
    in.ys[i] = static_cast<int32_t>(std::clamp<int64_t>(y, -R, R));
  }
  const int64_t top[kPlaneCount] = {kColorMax, kColorMax, kColorMax, s.z24 ? kZ24Max : kZ16Max, kFogMax, kQMax, kQMax};
  const int vals = static_cast<int>(rng() % 8);
  for (int p = 0; p < kPlaneCount; ++p) {
    for (int i = 0; i < 3; ++i) {
      const int64_t hi = vals == 0 ? SetupRtl::kMaxValue : top[p];
      switch (rng() % 6) {
        case 0: in.val[p][i] = 0; break;
        case 1: in.val[p][i] = hi; break;
        default: in.val[p][i] = uni(0, hi); break;
      }
    }
  }
  in.fog_dmax = static_cast<float>(rng() % 1000) / 8.0f;
  return in;
}

// Inputs from the chip's binary32 front: clip-space vertices inside the guard band.
SetupInput front_input(std::mt19937_64& rng, const SetupState& s) {
  std::uniform_real_distribution<float> u(0, 1);
  ClipVertex v[3];
  const float cx = u(rng) * 2 - 1, cy = u(rng) * 2 - 1, size = std::pow(2.0f, u(rng) * 12 - 10);
  for (ClipVertex& c : v) {
    const float w = 0.01f + u(rng) * 10;
    const float xn = std::clamp(cx + (u(rng) - 0.5f) * size, -1.0f - 8192.0f / static_cast<float>(s.width) + 0.01f,
                                8192.0f / static_cast<float>(s.width) - 1.01f);
    const float yn = std::clamp(cy + (u(rng) - 0.5f) * size, -1.0f - 8192.0f / static_cast<float>(s.height) + 0.01f,
                                8192.0f / static_cast<float>(s.height) - 1.01f);
    c.a[kX] = xn * w;
    c.a[kY] = yn * w;
    c.a[kZ] = u(rng) * w;
    c.a[kW] = w;
    c.a[kR] = u(rng) * 1.2f - 0.1f;
    c.a[kG] = u(rng);
    c.a[kB] = u(rng);
    c.a[kFog] = u(rng);
    c.a[kDist] = u(rng) * 100;
  }
  SetupInput in;
  const float flat[3] = {u(rng), u(rng), u(rng)};
  setup_input(s, v[0], v[1], v[2], flat, in);
  return in;
}

SetupState random_state(std::mt19937_64& rng) {
  SetupState s;
  static const int sizes[][2] = {{640, 480}, {64, 48}, {2048, 2048}, {2048, 6}, {6, 2048}, {1, 1}};
  const auto& sz = sizes[rng() % std::size(sizes)];
  s.width = sz[0];
  s.height = sz[1];
  if (rng() % 3 == 0) {
    s.scissor = {static_cast<int>(rng() % 700), static_cast<int>(rng() % 500), static_cast<int>(rng() % 8192),
                 static_cast<int>(rng() % 8192)};
  }
  s.cull = static_cast<CullFace>(rng() % 4);
  s.flat = rng() % 4 == 0;
  s.z24 = rng() % 2 == 0;
  const int fog = static_cast<int>(rng() % 3);
  s.fog_per_vertex = fog == 1;
  s.fog_per_pixel = fog == 2;
  return s;
}

TEST(Rtl, SetupRandomTrianglesAgreeWithTheCore) {
  const uint64_t total = env_count("RG1_RTL_SETUP_TRIANGLES", 20000);
  std::mt19937_64 rng(2026);
  SetupRtl rtl;
  uint64_t done = 0, batches = 0, cycles = 0;
  while (done < total && !HasFailure()) {
    const SetupState s = random_state(rng);
    const size_t n = std::min<uint64_t>(total - done, 1 + rng() % 96);
    std::vector<SetupInput> in(n);
    for (SetupInput& t : in) t = rng() % 4 == 0 ? front_input(rng, s) : random_input(rng, s);
    // Every other batch under stalls up to 230/256 on either side.
    if (batches % 2) {
      rtl.set_env({static_cast<uint32_t>(rng() % 231), static_cast<uint32_t>(rng() % 231), rng()});
    } else {
      rtl.set_env({});
    }
    cycles += expect_same(rtl, s, in, "batch " + std::to_string(batches)).cycles;
    done += n;
    ++batches;
  }
  EXPECT_EQ(done, total);
  std::printf("[ random ] %llu triangles in %llu batches, %llu RTL cycles\n", static_cast<unsigned long long>(done),
              static_cast<unsigned long long>(batches), static_cast<unsigned long long>(cycles));
  print_counts("random");
  // The mix reaches every outcome.
  for (int o = 0; o < 4; ++o) EXPECT_GT(g_by_outcome[o], 0u) << "outcome " << o;
}

TEST(Rtl, SetupStallsChangeTimeOnly) {
  std::mt19937_64 rng(5);
  const SetupState s = state_all_planes(CullFace::Back);
  std::vector<SetupInput> in(300);
  for (SetupInput& t : in) t = random_input(rng, s);
  SetupRtl rtl;
  const uint64_t base = expect_same(rtl, s, in, "no stalls").cycles;
  for (uint32_t a : {0u, 64u, 240u}) {
    for (uint32_t b : {0u, 64u, 240u}) {
      rtl.set_env({a, b, 99});
      const uint64_t c = expect_same(rtl, s, in, "stalls " + std::to_string(a) + "/" + std::to_string(b)).cycles;
      if (a || b) {
        EXPECT_GT(c, base) << a << "/" << b;
      } else {
        EXPECT_EQ(c, base);
      }
    }
  }
  print_counts("stalls");
}

TEST(Rtl, SetupCoreAndRtlAreInterchangeable) {
  std::mt19937_64 rng(8);
  SetupCore core;
  SetupRtl rtl;
  SetupUnit* units[2] = {&core, &rtl};
  const SetupState s = state_all_planes(CullFace::None);
  for (int i = 0; i < 200; ++i) {
    const SetupInput in = front_input(rng, s);
    Triangle t[2];
    SetupOutcome o[2];
    for (int u = 0; u < 2; ++u) o[u] = units[u]->setup(s, in, t[u]);
    ASSERT_EQ(o[0], o[1]) << i;
    EXPECT_EQ(differ(o[0], t[0], t[1]), "") << i;
  }
  EXPECT_GT(rtl.cycles(), 200u * rg1::rtl::kSetupCullLatency);
}

TEST(Rtl, SetupRefusesWhatItCannotHold) {
  SetupRtl rtl;
  SetupState s;
  Triangle t;
  SetupOutcome o;
  SetupInput good = tri(0, 0, 1600, 0, 0, 1600);
  SetupInput bad = good;
  bad.xs[1] = SetupRtl::kMaxCoord + 1;
  EXPECT_THROW(rtl.run(s, &bad, 1, &o, &t), std::invalid_argument);
  bad = good;
  bad.ys[2] = -SetupRtl::kMaxCoord - 1;
  EXPECT_THROW(rtl.run(s, &bad, 1, &o, &t), std::invalid_argument);
  bad = good;
  bad.val[kPlaneZ][0] = -1;
  EXPECT_THROW(rtl.run(s, &bad, 1, &o, &t), std::invalid_argument);
  bad = good;
  bad.val[kPlaneDQ][2] = SetupRtl::kMaxValue + 1;
  EXPECT_THROW(rtl.run(s, &bad, 1, &o, &t), std::invalid_argument);
  SetupState bs = s;
  bs.width = 4096;
  EXPECT_THROW(rtl.run(bs, &good, 1, &o, &t), std::invalid_argument);
  bs = s;
  bs.scissor.x1 = 8192;
  EXPECT_THROW(rtl.run(bs, &good, 1, &o, &t), std::invalid_argument);
  bs = s;
  bs.scissor.y0 = -1;
  EXPECT_THROW(rtl.run(bs, &good, 1, &o, &t), std::invalid_argument);
  // Nothing ran: the unit is still fine.
  EXPECT_EQ(rtl.cycles(), 0u);
  expect_same(rtl, s, {good}, "after refusals");
  // An environment that never takes a result is reported, not a hang.
  rtl.set_env({0, 256, 1});
  EXPECT_THROW(rtl.run(s, &good, 1, &o, &t), std::runtime_error);
}

TEST(Rtl, SetupLatencyAndThroughputAreAsDocumented) {
  using rg1::rtl::kSetupCullLatency;
  using rg1::rtl::kSetupLatency;
  SetupState s;
  s.cull = CullFace::Back;
  const SetupInput ok = tri(0, 0, 0, 1600, 1600, 0);      // front facing
  const SetupInput culled = tri(0, 0, 1600, 0, 0, 1600);  // back facing
  const SetupInput zero = tri(0, 0, 10, 10, 20, 20);
  const SetupInput off = tri(-1000, 0, -1000, 1600, -500, 0);
  {
    SetupRtl rtl;
    const SetupRtlStats st = expect_same(rtl, s, {ok}, "one");
    EXPECT_EQ(st.first_result, kSetupLatency);
    EXPECT_EQ(st.cycles, kSetupLatency + 1);
  }
  for (const SetupInput* stop : {&culled, &zero, &off}) {
    SetupRtl rtl;
    const SetupRtlStats st = expect_same(rtl, s, {*stop}, "one that stops");
    EXPECT_EQ(st.first_result, kSetupCullLatency);
    EXPECT_EQ(st.cycles, kSetupCullLatency + 1);
  }
  {
    SetupRtl rtl;
    const std::vector<SetupInput> many(100, ok);
    EXPECT_EQ(expect_same(rtl, s, many, "100 back to back").cycles, 100 * kSetupLatency + 1);
    const std::vector<SetupInput> stops(100, culled);
    EXPECT_EQ(expect_same(rtl, s, stops, "100 culled").cycles, 100 * kSetupCullLatency + 1);
    // Alternating: a culled triangle's EDGE follows the surviving one's DONE.
    std::vector<SetupInput> mix;
    for (int i = 0; i < 50; ++i) {
      mix.push_back(ok);
      mix.push_back(culled);
    }
    EXPECT_EQ(expect_same(rtl, s, mix, "alternating").cycles, 50 * (kSetupLatency + kSetupCullLatency) + 1);
  }
}

}  // namespace
