// The golden model on the scene library's own matrices and files: frames, and the demo scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/scene/loader.h"
#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;

TEST(Golden, SceneMatricesAgreeWithTheirDefinition) {
  // The golden model takes its matrices from rg1::scene; the tests' closed forms use the
  // definitions in scene.h. They must be the same matrices.
  Scene s = persp_scene(40, 30);
  rg1::scene::Transform t;
  t.translate = {1, 2, 3};
  t.rotate_deg = {10, 20, 30};
  t.scale = {2, 3, 4};
  t.spin_deg_per_frame = {1, 5, 7};
  add(s, quad(0, 0, 1, 1), Material{}, t);
  for (bool ortho : {false, true}) {
    s.camera.orthographic = ortho;
    for (int frame : {0, 3}) {
      const auto a = rg1::golden::frame_matrices(s, frame);
      const auto b = matrices(s, frame);
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
          EXPECT_NEAR(a.view[c][r], b.view[c][r], 1e-12);
          EXPECT_NEAR(a.projection[c][r], b.projection[c][r], 1e-12);
          EXPECT_NEAR(a.model[0][c][r], b.model[0][c][r], 1e-12);
        }
      }
    }
  }
}

TEST(Golden, FramesAdvanceTheSpin) {
  // An L-shaped object spinning 90 degrees per frame: frame 1 is frame 0 turned a quarter.
  Scene s = ortho_scene(32, 32);
  rg1::scene::Transform spin;
  spin.spin_deg_per_frame = {0, 0, 90};
  add(s, quad(0, 0, 12, 3), unlit_material({1, 1, 0}), spin);
  add(s, quad(0, 3, 3, 10), unlit_material({1, 1, 0}), spin);
  Scene turned = s;
  for (auto& o : turned.objects) {
    o.transform.spin_deg_per_frame = glm::dvec3(0.0);
    o.transform.rotate_deg = {0, 0, 90};
  }
  const auto f0 = rg1::golden::render(s, Options{}, 0);
  const auto f1 = rg1::golden::render(s, Options{}, 1);
  EXPECT_EQ(f1.image, rg1::golden::render(turned, Options{}, 0).image);
  EXPECT_FALSE(f0.image == f1.image);
  // A quarter turn counter-clockwise takes the arm along +x (right) to +y (up).
  EXPECT_EQ(px(f0, 16 + 8, 16 - 1).x, 255);  // world (8.5, 0.5)
  EXPECT_EQ(px(f1, 16 - 2, 16 - 8).x, 255);  // world (-1.5, 8.5): the arm now points up
  EXPECT_EQ(px(f1, 16 + 8, 16 - 1).x, 0);
}

TEST(Golden, DemoSceneFromFile) {
  const auto s = rg1::scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  Options phong;
  phong.shading = rg1::scene::Shading::Phong;
  const auto r = rg1::golden::render(s, Options{});
  const auto rp = rg1::golden::render(s, phong);
  const auto ri = rg1::golden::render(s, ideal(8));
  std::printf("scenes/demo.json: %lld triangles, %lld fragments; spec %.3f s, spec phong %.3f s, ideal 8x8 %.3f s\n",
              static_cast<long long>(r.counts.triangles_in), static_cast<long long>(r.counts.pixels_drawn),
              r.wall_seconds, rp.wall_seconds, ri.wall_seconds);
  EXPECT_EQ(r.counts.nonfinite, 0);
  EXPECT_GT(r.counts.pixels_drawn, s.viewport.width * s.viewport.height / 4);
  // Spec and ideal differ only in edges and rounding: small on average.
  EXPECT_LT(mean_abs_diff(r.image, ri.image), 2.0);
}

}  // namespace
