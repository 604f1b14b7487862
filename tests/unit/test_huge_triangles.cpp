// HugeTriangles: triangles whose vertices lie 10^3 to 10^12 units away, seen from random eyes,
// and the issue's directed cases (tests/common/huge_triangles.h), through driver and chip
// (functional) against the golden spec mode, judged by the contract's bound. RG1_HUGE_TRIANGLES
// sets the random count (default 10 000, about 5 CPU seconds in a release build;
// scripts/test.sh --sanitize runs 300 under ASan), RG1_HUGE_SEED the seed. The same cases on
// approx and rtl: tests/sc/test_huge_fidelities.cpp.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"
#include "tests/common/huge_triangles.h"

using namespace rg1;

TEST(HugeTriangles, TheIssueCaseFromAnObliqueEyeCoversTheScreen) {
  // docs/stability.md: the +-1e7 triangle seen from (0, 3, 5) and three more eyes; near-plane
  // points used to come out with w = 0 and the far line at window y 240 instead of 916.
  for (const test::huge::Directed& c : test::huge::directed_cases()) {
    if (c.name.rfind("eye ", 0) != 0) continue;
    const scene::Scene s = scene::parse_scene(c.text, "huge.json", "");
    const render::RenderResult chip = render::render_scene(s, {});
    const golden::Result g = golden::render(s, golden::Options{});
    // Seen from 5 units the plane fills the view and its far line (eye depth 100) lies below it.
    if (c.covers_screen) {
      EXPECT_EQ(g.counts.pixels_drawn, int64_t{s.viewport.width} * s.viewport.height) << c.name;
    }
    EXPECT_EQ(chip.counters.at("tri_clip_rejected"), 0u) << c.name;
    EXPECT_EQ(chip.counters.at("samples_written"), static_cast<uint64_t>(g.counts.pixels_drawn)) << c.name;
    const render::Accuracy a = render::judge(chip.frames.back(), g, false);
    EXPECT_TRUE(a.within_bound) << c.name << ": " << a.verdict;
  }
}

TEST(HugeTriangles, TiltedVariantsFrom3e6To1e12) {
  // The issue's tilted and oblique variants: the same triangle rotated, at growing scale, and
  // the +-1e7 triangle rotated and scaled further.
  for (const test::huge::Directed& c : test::huge::directed_cases()) {
    if (c.name.rfind("eye ", 0) == 0) continue;
    const scene::Scene s = scene::parse_scene(c.text, "tilted.json", "");
    const render::RenderResult chip = render::render_scene(s, {});
    const golden::Result g = golden::render(s, golden::Options{});
    const render::Accuracy a = render::judge(chip.frames.back(), g, false);
    EXPECT_TRUE(a.within_bound) << c.name << ": " << a.verdict;
  }
}

TEST(HugeTriangles, RandomFromRandomEyesMatchGolden) {
  const test::huge::RandomSet set;
  const int count = test::huge::env_int("RG1_HUGE_TRIANGLES", 10000);
  int drawn = 0, clipped = 0, failed = 0;
  std::string failure;
  const std::vector<std::string> texts = set.cases(count);
  for (size_t i = 0; i < texts.size(); ++i) {
    const scene::Scene s = scene::parse_scene(texts[i], "huge.json", "");
    const render::RenderResult chip = render::render_scene(s, {});
    const golden::Result g = golden::render(s, golden::Options{});
    const render::Accuracy a = render::judge(chip.frames.back(), g, false);
    drawn += g.counts.pixels_drawn > 0 ? 1 : 0;
    clipped += g.counts.clipped > 0 ? 1 : 0;
    if (!a.within_bound) {
      if (failed == 0) failure = "case " + std::to_string(i) + ": " + a.verdict + "\n" + texts[i];
      ++failed;
    }
  }
  std::printf("[ HugeTriangles ] %d cases (seed %llu, radii 1e3..1e%d): %d drawn, %d clipped, %d out of bound\n", count,
              static_cast<unsigned long long>(set.seed), set.log10_max, drawn, clipped, failed);
  EXPECT_EQ(failed, 0) << failure;
  // Built to be seen; beyond radii of ~1e8 the binary32 vertices no longer keep the plane through
  // the chosen point, so fewer are (39 % at 1e38, 81 % at 1e12).
  EXPECT_GT(drawn, count / 4);
}
