// ChipStability: extreme and invalid input through driver and chip. Each case has a defined
// outcome (docs/stability.md), never a crash, and where both sides draw, the chip stays
// within the contract's bound of the golden model.
#include <string>

#include <gtest/gtest.h>

#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

using namespace rg1;

namespace {

struct Outcome {
  scene::Scene scene;
  render::RenderResult chip;
  golden::Result golden;
  render::Accuracy acc;
  uint64_t counter(const char* n) const { return chip.counters.at(n); }
};

// A 64x48 scene with one object built from `mesh` and `extra` top-level keys.
Outcome run(const std::string& mesh, const std::string& extra = "", const std::string& object_extra = "",
            const std::string& camera = R"({"eye": [0, 0, 5], "target": [0, 0, 0], "near": 0.5, "far": 50})") {
  const std::string text = R"({ "allow_nonfinite": true, "viewport": {"width": 64, "height": 48},
    "camera": )" + camera + R"(,
    "state": {"cull": "none", "clear_color": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],)" +
                           extra + R"( "objects": [{"mesh": )" + mesh + object_extra + "}] }";
  Outcome r;
  r.scene = scene::parse_scene(text, "stability.json", "");
  r.chip = render::render_scene(r.scene, {});
  r.golden = golden::render(r.scene, golden::Options{});
  r.acc = render::judge(r.chip.frames.back(), r.golden, false);
  return r;
}

bool all_black(const Image& img) {
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    if (img.rgba[i] || img.rgba[i + 1] || img.rgba[i + 2]) return false;
  return true;
}

}  // namespace

TEST(ChipStability, NanPositionDropsTheTriangle) {
  const Outcome r = run(R"({"positions": [[0, 0, 0], [1, 0, 0], ["nan", 1, 0]], "indices": [0, 1, 2]})");
  EXPECT_EQ(r.counter("tri_nonfinite"), 1u);
  EXPECT_TRUE(all_black(r.chip.frames.back()));
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
}

TEST(ChipStability, InfInTheModelMatrixDropsTheTriangle) {
  const Outcome r = run(R"({"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2]})", "",
                    R"(, "transform": {"matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  "inf", 0, 0, 1]})");
  EXPECT_EQ(r.counter("tri_nonfinite"), 1u);
  EXPECT_TRUE(all_black(r.chip.frames.back()));
}

TEST(ChipStability, CoordinatesOf1e7AreClippedAndCoverTheScreen) {
  const Outcome r = run(R"({"positions": [[-1e7, -1e7, 0], [1e7, -1e7, 0], [0, 1e7, 0]], "indices": [0, 1, 2]})");
  EXPECT_EQ(r.counter("tri_clipped"), 1u);
  EXPECT_EQ(r.counter("samples_written"), 64u * 48u);
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
}

TEST(ChipStability, VerticesBehindTheEyeAreClippedAtTheNearPlane) {
  // One vertex behind the camera (z = 10 with the eye at z = 5): w < 0 there.
  const Outcome r = run(R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 0, 10]], "indices": [0, 1, 2]})");
  EXPECT_EQ(r.counter("tri_clipped"), 1u);
  EXPECT_GT(r.counter("samples_written"), 0u);
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
  const Outcome behind = run(R"({"positions": [[-1, -1, 6], [1, -1, 6], [0, 1, 7]], "indices": [0, 1, 2]})");
  EXPECT_EQ(behind.counter("tri_clip_rejected"), 1u);
  EXPECT_TRUE(all_black(behind.chip.frames.back()));
}

TEST(ChipStability, VertexExactlyOnTheNearPlane) {
  // The eye is at z = 5 and near = 0.5: z = 4.5 is on the near plane (w = 0.5, z_clip = 0).
  const Outcome r = run(R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 0, 4.5]], "indices": [0, 1, 2]})");
  EXPECT_EQ(r.counter("tri_nonfinite"), 0u);
  EXPECT_GT(r.counter("samples_written"), 0u);
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
}

TEST(ChipStability, SliverThinnerThanAPixelMatchesGoldenCoverage) {
  const Outcome r = run(R"({"positions": [[-3, -1, 0], [3, 1, 0], [-3, -0.9999, 0]], "indices": [0, 1, 2]})");
  EXPECT_LE(r.counter("samples_written"), 64u);
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
  EXPECT_EQ(r.acc.cmp.differing_pixels, 0);
}

TEST(ChipStability, ExtremeDepthRangeInZ16) {
  // near 1e-4, far 1e6: two overlapping squares 0.1 apart at distance 10 fall into the same
  // Z16 value; the outcome is defined (the later one wins under LEQUAL) and the golden spec
  // mode, with the same quantisation, agrees.
  const std::string quad2 = R"({"positions": [[-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0], [-1, -1, -0.1], [3, -1, -0.1], [3, 3, -0.1], [-1, 3, -0.1]],
                                "indices": [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]})";
  const Outcome r = run(quad2, "", "", R"({"eye": [0, 0, 10], "target": [0, 0, 0], "near": 1e-4, "far": 1e6})");
  EXPECT_EQ(r.counter("z_failed"), 0u);  // equal Z16 values: LEQUAL lets the farther square through
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
}

TEST(ChipStability, ZeroLengthNormalsLightAsAmbientOnly) {
  const Outcome r = run(R"({"positions": [[-3, -3, 0], [3, -3, 0], [0, 3, 0]], "normals": [[0, 0, 0], [0, 0, 0], [0, 0, 0]], "indices": [0, 1, 2]})",
                    R"("global_ambient": [1, 1, 1],)");
  const uint8_t* p = r.chip.frames.back().at(32, 30);
  EXPECT_EQ(p[0], 51);  // material ambient 0.2 * La 1.0, no diffuse
  EXPECT_TRUE(r.acc.within_bound) << r.acc.verdict;
}

TEST(ChipStability, ExtremeExponents) {
  for (const char* s : {"0", "10000", "-5"}) {
    const Outcome r = run(R"({"positions": [[-3, -3, 0], [3, -3, 0], [0, 3, 0]], "indices": [0, 1, 2]})", "",
                      std::string(R"(, "material": {"specular": [1, 1, 1], "shininess": )") + s + "}");
    EXPECT_TRUE(r.acc.within_bound) << "shininess " << s << ": " << r.acc.verdict;
  }
}

TEST(ChipStability, DepthTiesAreLeftOutOfTheVisibilityCheckAndOnlyThey) {
  // Two walls 200 units away crossing at 6 degrees, near 0.01, far 1000, Z24: along the crossing
  // the two depths are within a few Z24 LSBs, where binary32 window z cannot decide.
  const std::string walls = R"({"builtin": "plane"}, "transform": {"translate": [0, 0, -200], "rotate_deg": [90, 0, 0], "scale": [120, 1, 120]},
      "material": {"ambient": [0.9, 0.2, 0.2], "diffuse": [0, 0, 0]}}, {"mesh": {"builtin": "plane"},
      "transform": {"translate": [0, 0, -200], "rotate_deg": [90, 6, 0], "scale": [120, 1, 120]},
      "material": {"ambient": [0.2, 0.3, 0.9], "diffuse": [0, 0, 0]})";
  const std::string text = R"({"viewport": {"width": 160, "height": 120}, "global_ambient": [1, 1, 1], "lights": [],
      "camera": {"eye": [0, 0, 0], "target": [0, 0, -1], "fov_y_deg": 30, "near": 0.01, "far": 1000},
      "state": {"cull": "none", "depth_format": "z24"}, "objects": [{"mesh": )" + walls + "}]}";
  const scene::Scene s = scene::parse_scene(text, "ties.json", "");
  const render::RenderResult chip = render::render_scene(s, {});
  const golden::Result g = golden::render(s, golden::Options{});
  size_t ties = 0;
  for (uint8_t t : g.ambiguous) ties += t;
  EXPECT_GT(ties, 0u);
  EXPECT_LT(ties, g.ambiguous.size() / 4);  // a band along the shallow crossing (about 14 %), not the image
  const render::Accuracy masked = render::judge(chip.frames.back(), g, false);
  EXPECT_TRUE(masked.within_bound) << masked.verdict;
  EXPECT_GT(masked.masked_pixels, 0);
  // Away from the ties the walls are decided, and a Z core that is off shows there.
  render::RenderOptions off;
  off.fault_color_bias_lsb = 2;
  const render::Accuracy broken =
      render::judge(render::render_scene(s, off).frames.back(), g, false);
  EXPECT_FALSE(broken.within_bound);
}
