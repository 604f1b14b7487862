// Fog: the chip's per-vertex and per-pixel fog against the golden spec mode, on a floor that
// recedes 40 units (where screen-affine fog would be far off) and on the demo.
#include <string>

#include <gtest/gtest.h>

#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

using namespace rg1;

namespace {

// A floor 20 wide from z = -40 to z = `near_z`; the eye is at z = 5, so near_z = 10 puts two
// vertices behind the eye and makes the clipper cut edges that cross the eye plane.
render::Accuracy fogged_floor(const std::string& fog, int near_z = 0) {
  const std::string z = std::to_string(near_z);
  const std::string text = R"({"viewport": {"width": 160, "height": 120},
    "camera": {"eye": [0, 2, 5], "target": [0, 0, -5], "near": 0.5, "far": 100},
    "objects": [{"mesh": {"positions": [[-10,0,-40],[10,0,-40],[10,0,)" + z + R"(],[-10,0,)" + z + R"(]], "indices": [0,2,1, 0,3,2]}}],
    "lights": [{"type": "directional", "direction": [0, -1, 0]}],
    "state": {"cull": "none"}, "fog": )" + fog + "}";
  const scene::Scene s = scene::parse_scene(text, "fog.json", "");
  const render::RenderResult r = render::render_scene(s, {});
  const golden::Result g = golden::render(s, golden::Options{});
  return render::judge(r.frames.back(), g, false);
}

}  // namespace

TEST(Fog, PerPixelMatchesGolden) {
  for (const char* mode : {R"("mode": "linear", "start": 0, "end": 31.9)", R"("mode": "exp", "density": 0.08)",
                           R"("mode": "exp2", "density": 0.05)"}) {
    for (const char* where : {R"("per_pixel": true)", R"("per_pixel": false)"}) {
      for (const char* dist : {R"("radial": false)", R"("radial": true)"}) {
        const std::string fog = std::string("{") + mode + ", " + where + ", " + dist + R"(, "color": [1, 1, 1]})";
        for (int near_z : {0, 10}) {
          const render::Accuracy a = fogged_floor(fog, near_z);
          EXPECT_TRUE(a.within_bound) << fog << " floor to z = " << near_z << ": " << a.verdict;
        }
      }
    }
  }
}

TEST(Fog, PerPixelDiffersFromPerVertexOnARecedingFloor) {
  // Two triangles 40 units deep: per-vertex fog is interpolated affinely from 4 vertex values
  // and cannot follow the fog ramp, per-pixel fog can. Both are defined; they must differ.
  const std::string base = R"("mode": "linear", "start": 0, "end": 31.9, "color": [1, 1, 1])";
  const std::string text = R"({"viewport": {"width": 160, "height": 120},
    "camera": {"eye": [0, 2, 5], "target": [0, 0, -5], "near": 0.5, "far": 100},
    "objects": [{"mesh": {"positions": [[-10,0,-40],[10,0,-40],[10,0,0],[-10,0,0]], "indices": [0,2,1, 0,3,2]}}],
    "lights": [{"type": "directional", "direction": [0, -1, 0]}], "state": {"cull": "none"}, "fog": {)";
  const scene::Scene pv = scene::parse_scene(text + base + R"(, "per_pixel": false}})", "a.json", "");
  const scene::Scene pp = scene::parse_scene(text + base + R"(, "per_pixel": true}})", "b.json", "");
  const Image a = render::render_scene(pv, {}).frames.back(), b = render::render_scene(pp, {}).frames.back();
  EXPECT_GT(compare(a, b).max_abs_error, 10);
}
