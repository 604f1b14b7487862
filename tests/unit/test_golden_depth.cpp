// Depth in the golden model: Z16/Z24/float quantisation at known depths, the eight compare
// functions, the write mask, the depth test switch.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;
using rg1::scene::DepthFormat;
using rg1::scene::DepthFunc;

// Orthographic, eye at z = 2, near 1, far 3: a plane at z has window depth (2 - z - 1) / 2.
Scene depth_scene() {
  Scene s = ortho_scene(8, 8);
  s.camera.eye = {0, 0, 2};
  s.camera.near_plane = 1.0;
  s.camera.far_plane = 3.0;
  return s;
}

void add_plane(Scene& s, double zw, const glm::dvec3& color) {
  add(s, quad(-10, -10, 10, 10, 1.0 - 2.0 * zw), unlit_material(color));
}

double depth_of(const Scene& s, const Options& o, double scale) {
  const auto r = draw(s, o);
  return r.depth[3 * 8 + 3] * scale;
}

TEST(Golden, Z16QuantisationAtKnownDepths) {
  // zw * 65535 * 256 rounded (16.8), then the output rounding (a + 2^23) >> 24 of the plane:
  // zw = 0.5 is 32767.5 LSB, a tie that rounds up; 0.35 is 22937.25; 0.75 is 49151.25.
  const struct { double zw; double z16; } cases[] = {{0.5, 32768}, {0.35, 22937}, {0.75, 49151},
                                                    {0.0, 0}, {1.0, 65535}, {0.1, 6554}};
  for (const auto& c : cases) {
    Scene s = depth_scene();
    add_plane(s, c.zw, glm::dvec3(1.0));
    s.state.depth_func = DepthFunc::Always;
    EXPECT_EQ(depth_of(s, Options{}, 65535.0), c.z16) << c.zw;
  }
}

TEST(Golden, Z24AndFloatAndIdealDepth) {
  Scene s = depth_scene();
  add_plane(s, 0.5, glm::dvec3(1.0));
  s.state.depth_func = DepthFunc::Always;
  Options o;
  o.depth = DepthFormat::Z24;
  EXPECT_EQ(depth_of(s, o, 16777215.0), 8388608.0);  // 8388607.5 rounds up
  o.depth = DepthFormat::Z32F;
  EXPECT_EQ(depth_of(s, o, 1.0), 0.5);
  Scene t = depth_scene();
  add_plane(t, 0.3, glm::dvec3(1.0));
  EXPECT_EQ(depth_of(t, o, 1.0), static_cast<double>(0.3f));
  Options id = ideal(1);
  id.aa = rg1::scene::AAMode::None;
  EXPECT_NEAR(depth_of(t, id, 1.0), 0.3, 1e-15);
  id.depth = DepthFormat::Z16;  // Ideal with a format: the exact depth quantised directly
  Scene u = depth_scene();
  add_plane(u, 0.2, glm::dvec3(1.0));
  EXPECT_EQ(depth_of(u, id, 65535.0), 13107.0);  // 0.2 * 65535, no 16.8 step in between
}

// Clear depth `clear`, then red at zw 0.5, then green at `green_zw`: which colour is left.
char winner(DepthFunc f, double clear, double green_zw, bool write = true) {
  Scene s = depth_scene();
  s.state.depth_func = f;
  s.state.depth_write = write;
  s.state.clear_depth = clear;
  add_plane(s, 0.5, {1, 0, 0});
  add_plane(s, green_zw, {0, 1, 0});
  const glm::ivec3 c = px(draw(s), 4, 4);
  if (c == glm::ivec3(255, 0, 0)) return 'R';
  if (c == glm::ivec3(0, 255, 0)) return 'G';
  if (c == glm::ivec3(0, 0, 0)) return '-';
  return '?';
}

TEST(Golden, DepthCompareFunctions) {
  // Rows: function, clear depth, then the winner for green nearer (0.25), equal (0.5), farther
  // (0.75) than red (0.5). `new FUNC old`, worked out by hand.
  const struct { DepthFunc f; double clear; const char* want; } rows[] = {
      {DepthFunc::Never, 1.0, "---"},        {DepthFunc::Less, 1.0, "GRR"},
      {DepthFunc::Equal, 1.0, "---"},        {DepthFunc::Equal, 0.5, "RGR"},
      {DepthFunc::LessEqual, 1.0, "GGR"},    {DepthFunc::Greater, 1.0, "---"},
      {DepthFunc::Greater, 0.0, "RRG"},      {DepthFunc::NotEqual, 1.0, "GRG"},
      {DepthFunc::GreaterEqual, 1.0, "---"}, {DepthFunc::GreaterEqual, 0.0, "RGG"},
      {DepthFunc::Always, 1.0, "GGG"},
  };
  for (const auto& row : rows) {
    const double greens[3] = {0.25, 0.5, 0.75};
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(winner(row.f, row.clear, greens[k]), row.want[k])
          << "func " << static_cast<int>(row.f) << " clear " << row.clear << " green " << greens[k];
  }
}

TEST(Golden, DepthWriteMask) {
  EXPECT_EQ(winner(DepthFunc::Less, 1.0, 0.75, true), 'R');
  EXPECT_EQ(winner(DepthFunc::Less, 1.0, 0.75, false), 'G');  // red never reached the buffer
}

TEST(Golden, DepthTestOffDrawsInOrderAndWritesNoDepth) {
  Scene s = depth_scene();
  s.state.depth_test = false;
  add_plane(s, 0.25, {1, 0, 0});
  add_plane(s, 0.75, {0, 1, 0});
  const auto r = draw(s);
  EXPECT_EQ(px(r, 4, 4), glm::ivec3(0, 255, 0));
  EXPECT_EQ(r.depth[4 * 8 + 4] * 65535.0, 49151.0);  // the visible (last) surface's depth
}

TEST(Golden, Z16MergesDepthsThatZ24Separates) {
  // Two planes 1/4 of a Z16 LSB apart: equal in Z16 (LessEqual lets the later, farther one
  // through), distinct in Z24 (the nearer one stays).
  const double lsb = 1.0 / 65535.0;
  const double near_zw = 0.5 + 0.1 * lsb, far_zw = near_zw + 0.25 * lsb;
  for (DepthFormat f : {DepthFormat::Z16, DepthFormat::Z24}) {
    Scene s = depth_scene();
    add_plane(s, near_zw, {1, 0, 0});
    add_plane(s, far_zw, {0, 1, 0});
    Options o;
    o.depth = f;
    EXPECT_EQ(px(draw(s, o), 4, 4), f == DepthFormat::Z16 ? glm::ivec3(0, 255, 0) : glm::ivec3(255, 0, 0));
  }
}

}  // namespace
