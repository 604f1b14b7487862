// Flat shading builds no colour planes (issue 11): setup_triangle() leaves a flat triangle's
// colour planes untouched and hands the one colour over in flat_rgb, and the walker, the fused
// loops and the reference give what the full plane set (setup_fixed(), the RTL's contract)
// gives: the same spans, the same video memory, the same counters, on random triangles and on
// every scene of scenes/ rendered flat.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/core/raster.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/core/setup_if.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/functional_bus.h"
#include "sim/render/render.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "tests/common/chip_frames.h"

using namespace rg1;
using namespace rg1::core;

namespace {

// A byte pattern no setup computes, so a plane that setup wrote is seen.
void poison(Plane& p) {
  std::memset(static_cast<void*>(&p), 0xA5, sizeof p);
}
bool poisoned(const Plane& p) {
  Plane q;
  poison(q);
  return std::memcmp(&p, &q, sizeof p) == 0;
}

ClipVertex random_vertex(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> pos(-1.4f, 1.4f), col(-0.2f, 1.2f), wd(0.3f, 4.0f), zd(0.0f, 1.0f),
      f01(0.0f, 1.0f);
  ClipVertex v;
  const float w = wd(rng);
  v.a[kX] = pos(rng) * w;
  v.a[kY] = pos(rng) * w;
  v.a[kZ] = zd(rng) * w;
  v.a[kW] = w;
  for (int k = kR; k <= kB; ++k) v.a[k] = col(rng);
  v.a[kFog] = f01(rng);
  v.a[kDist] = f01(rng) * 50.0f;
  return v;
}

}  // namespace

TEST(Setup, FlatShadingBuildsNoColourPlanes) {
  std::mt19937_64 rng(0xf1a7c0);
  int flat_checked = 0, spans = 0;
  for (int c = 0; c < 4000; ++c) {
    SetupState s;
    s.width = 64 + static_cast<int>(rng() % 600);
    s.height = 48 + static_cast<int>(rng() % 400);
    s.cull = CullFace::None;
    s.z24 = rng() % 2 == 0;
    const int fog = static_cast<int>(rng() % 3);
    s.fog_per_vertex = fog == 1;
    s.fog_per_pixel = fog == 2;
    s.flat = rng() % 4 != 0;  // a quarter Gouraud: there every plane must be built
    const ClipVertex v[3] = {random_vertex(rng), random_vertex(rng), random_vertex(rng)};
    const float* provoking = &v[0].a[kR];

    Triangle t;
    for (Plane& p : t.plane) poison(p);
    const SetupOutcome o = setup_triangle(s, v[0], v[1], v[2], provoking, t);
    SetupInput in;
    setup_input(s, v[0], v[1], v[2], provoking, in);
    Triangle full;  // every plane, as setup_fixed() and the RTL build them
    ASSERT_EQ(setup_fixed(s, in, full), o) << c;
    if (o != SetupOutcome::Ok) continue;
    ASSERT_EQ(full.plane_first, 0);

    if (s.flat) {
      ++flat_checked;
      ASSERT_EQ(t.plane_first, kPlaneZ) << c;
      for (int p = kPlaneR; p <= kPlaneB; ++p) ASSERT_TRUE(poisoned(t.plane[p])) << "plane " << p << " written, case " << c;
    } else {
      ASSERT_EQ(t.plane_first, 0) << c;
      for (int p = kPlaneR; p <= kPlaneB; ++p) ASSERT_FALSE(poisoned(t.plane[p])) << c;
    }
    // Everything else is setup_fixed()'s.
    ASSERT_EQ(t.plane_count, full.plane_count);
    ASSERT_EQ(t.area2, full.area2);
    ASSERT_EQ(std::memcmp(&t.bbox, &full.bbox, sizeof t.bbox), 0);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(t.A[k], full.A[k]);
      ASSERT_EQ(t.B[k], full.B[k]);
      ASSERT_EQ(t.C[k], full.C[k]);
      ASSERT_EQ(t.bias[k], full.bias[k]);
    }
    for (int p = t.plane_first; p < t.plane_count; ++p) {
      ASSERT_TRUE(t.plane[p].nx == full.plane[p].nx && t.plane[p].ny == full.plane[p].ny && t.plane[p].nc == full.plane[p].nc);
      ASSERT_EQ(t.plane[p].dx, full.plane[p].dx);
      ASSERT_EQ(t.plane[p].dy, full.plane[p].dy);
    }
    // The flat colour is the full plane's value at any sample of the box, corners included.
    if (s.flat) {
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 4; ++i) {
          const int px = i < 2 ? (i == 0 ? full.bbox.x0 : full.bbox.x1 - 1)
                               : full.bbox.x0 + static_cast<int>(rng() % static_cast<uint64_t>(full.bbox.x1 - full.bbox.x0));
          const int py = i % 2 == 0 ? full.bbox.y0 : full.bbox.y1 - 1;
          ASSERT_EQ(t.flat_rgb[k], plane_at(full, kPlaneR + k, px, py, static_cast<int>(rng() % 16), static_cast<int>(rng() % 16)))
              << "case " << c << " channel " << k;
        }
      }
    }
    // The walker's spans, start values of every plane included, are the full set's.
    const int ox = static_cast<int>(rng() % 16), oy = static_cast<int>(rng() % 16);
    SpanWalker wa(t, ox, oy), wb(full, ox, oy);
    Span sa, sb;
    for (;;) {
      const bool more = wa.next(sa);
      ASSERT_EQ(more, wb.next(sb)) << c;
      if (!more) break;
      ASSERT_EQ(sa.y, sb.y);
      ASSERT_EQ(sa.x0, sb.x0);
      ASSERT_EQ(sa.x1, sb.x1);
      for (int p = 0; p < t.plane_count; ++p) ASSERT_EQ(sa.start[p], sb.start[p]) << "case " << c << " plane " << p;
      ++spans;
    }
  }
  EXPECT_GT(flat_checked, 1000);
  EXPECT_GT(spans, 10000);
}


TEST(Flat, ScenesIdenticalToTheFullPlanePath) {
  // Every scene rendered flat: the chip's own path (no colour plane) against the same chip with
  // the C++ setup unit installed, which runs setup_fixed() and so builds every colour plane.
  const std::vector<std::string> files = test::scene_files();
  ASSERT_GE(files.size(), 6u);
  for (const std::string& file : files) {
    scene::Scene s = scene::load_scene(file);
    s.state.shading = scene::Shading::Flat;
    s.viewport = {std::min(s.viewport.width, 320), std::min(s.viewport.height, 240)};
    s.frames = std::min(s.frames, 2);
    SetupCore full_setup;
    PixelUnits full;
    full.setup = &full_setup;
    const test::ChipFrame a = test::render_with_units(s, {});
    const test::ChipFrame b = test::render_with_units(s, full);
    EXPECT_EQ(a.image, b.image) << file;
    EXPECT_TRUE(a.memory == b.memory) << file;
    EXPECT_EQ(a.memory_faults, b.memory_faults) << file;
    EXPECT_TRUE(a.counters.v == b.counters.v) << file;
    EXPECT_GT(a.counters.get(regs::Counter::SAMPLES_WRITTEN), 1000u) << file;  // something was drawn
  }
}

TEST(Flat, DemoMatchesGolden) {
  // The flat image against the golden model's flat shading (first vertex), by the contract's bound.
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.state.shading = scene::Shading::Flat;
  const render::RenderResult r = render::render_scene(s, {});
  const golden::Result g = golden::render(s, golden::Options{});
  const render::Accuracy a = render::judge(r.frames.back(), g, false);
  EXPECT_TRUE(a.within_bound) << a.verdict;
  EXPECT_GT(g.counts.pixels_drawn, 100000);
}
