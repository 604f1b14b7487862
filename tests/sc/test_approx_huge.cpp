// ApproxHuge: the huge-triangle cases of docs/stability.md on the approx fidelity: the same
// image as functional (the cores are shared) and within the contract's bound of the golden.
#include <string>

#include <gtest/gtest.h>

#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/scene/loader.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;

TEST(ApproxHuge, ObliqueAndTiltedHugeTrianglesMatchGolden) {
  for (const char* transform : {"{}", R"({"rotate_deg": [30, 0, 0], "scale": 1e5})", R"({"rotate_deg": [-60, 20, 5], "scale": 1e12})"}) {
    const std::string text = std::string(R"({ "viewport": {"width": 160, "height": 120},
      "camera": {"eye": [0, 3, 5], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.1, "far": 100},
      "state": {"cull": "none"},
      "objects": [{"mesh": {"positions": [[-1e7, -1e7, 0], [1e7, -1e7, 0], [0, 1e7, 0]], "indices": [0, 1, 2]},
        "transform": )") + transform + "}] }";
    const scene::Scene s = scene::parse_scene(text, "huge.json", "");
    const render::RenderResult f = test::render_as(s, render::Fidelity::Functional);
    const render::RenderResult a = test::render_as(s, render::Fidelity::Approx);
    EXPECT_TRUE(a.frames.back().rgba == f.frames.back().rgba) << transform;
    const golden::Result g = golden::render(s, golden::Options{});
    EXPECT_EQ(a.counters.at("tri_clip_rejected"), static_cast<uint64_t>(g.counts.clip_rejected)) << transform;
    EXPECT_EQ(a.counters.at("samples_written"), static_cast<uint64_t>(g.counts.pixels_drawn)) << transform;
    const render::Accuracy acc = render::judge(a.frames.back(), g, false);
    EXPECT_TRUE(acc.within_bound) << transform << ": " << acc.verdict;
  }
}
