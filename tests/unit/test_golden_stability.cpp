// The golden model's extreme cases (docs/stability.md): each test is one row of that table.
// Every one also checks that no NaN reaches a pixel: the float output stays in [0, 1] and the
// depth is NaN only where nothing was drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/golden/lighting.h"
#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;
using rg1::golden::Result;
using rg1::scene::Shading;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_clean(const Result& r) {
  for (float v : r.linear_rgb) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
  for (double z : r.depth) ASSERT_TRUE(std::isnan(z) || (z >= 0.0 && z <= 1.0)) << z;
}

Result run(const Scene& s, Options o = {}) {
  o.want_linear_rgb = true;
  const Result r = draw(s, o);
  expect_clean(r);
  return r;
}

Options phong() {
  Options o;
  o.shading = Shading::Phong;
  return o;
}

// A 33 x 33 orthographic view (eye at z = 10) of a plane at z = 0; the centre pixel's centre is
// the world origin, pixel (16 + k, 16) is world (k, 0).
Scene plane(const Material& m) {
  Scene s = ortho_scene(33, 33);
  s.global_ambient = glm::dvec3(0.2);
  add(s, quad(-60, -60, 60, 60), m);
  return s;
}

Material shiny(double s) {
  Material m;
  m.emissive = glm::dvec3(0.0);
  m.ambient = glm::dvec3(0.25);
  m.diffuse = glm::dvec3(0.25);
  m.specular = glm::dvec3(0.5);
  m.shininess = s;
  return m;
}

Light point_at(const glm::dvec3& p) {
  Light l;
  l.type = LightType::Point;
  l.position = p;
  return l;
}

TEST(GoldenStability, SpecularPowerZero) {
  // n.H^0 = 1 wherever n.L > 0: the specular term is the full Ms Ls, a flat bright plane.
  Scene s = plane(shiny(0.0));
  s.lights.push_back(point_at({0, 0, 10}));
  const auto r = run(s, phong());
  const double far_nl = 10.0 / std::sqrt(10.0 * 10.0 + 16.0 * 16.0);
  EXPECT_EQ(px(r, 16, 16).x, round8(0.05 + 0.25 + 0.5));
  EXPECT_EQ(px(r, 32, 16).x, round8(0.05 + 0.25 * far_nl + 0.5));
}

TEST(GoldenStability, SpecularPower1e4) {
  // A needle highlight: the full Ms at the mirror point, nothing three pixels away
  // ((10/sqrt(109))^10000 underflows to 0), no overflow or NaN.
  Scene s = plane(shiny(1e4));
  s.lights.push_back(point_at({0, 0, 10}));
  const auto r = run(s, phong());
  EXPECT_EQ(px(r, 16, 16).x, round8(0.05 + 0.25 + 0.5));
  const double c = 10.0 / std::sqrt(109.0);
  EXPECT_EQ(px(r, 19, 16).x, round8(0.05 + 0.25 * c));
}

TEST(GoldenStability, SpecularPowerNegativeIsClampedToZero) {
  Scene a = plane(shiny(-5.0)), b = plane(shiny(0.0)), c = plane(shiny(kNaN));
  for (Scene* s : {&a, &b, &c}) s->lights.push_back(point_at({0, 0, 10}));
  const auto rb = run(b, phong());
  EXPECT_EQ(run(a, phong()).image, rb.image);
  EXPECT_EQ(run(c, phong()).image, rb.image);  // NaN is taken as 0 as well
}

// A triangle lit from the front whose normals are all `n`.
Scene normals_scene(const glm::dvec3& n) {
  Material m = shiny(8.0);
  m.emissive = {0.1, 0.0, 0.0};
  Scene s = plane(m);
  s.meshes[0].normals.assign(4, n);
  Light l;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  return s;
}

TEST(GoldenStability, ZeroLengthNormal) {
  // normalize(0) = 0: no diffuse, and (n.L = 0) no specular: emissive + ambient only.
  const Scene s = normals_scene({0, 0, 0});
  const glm::ivec3 want(spec8(0.1 + 0.05), spec8(0.05), spec8(0.05));
  EXPECT_EQ(px(run(s), 5, 5), want);
  EXPECT_EQ(px(run(s, phong()), 5, 5), glm::ivec3(round8(0.15), round8(0.05), round8(0.05)));
  // The lecture's switch with S = 0: max(n.H, 0)^0 = 1 (the pow rule wins), so the zero normal
  // gets the full specular 0.5 (docs/arithmetic.md, "Readings of open points").
  Scene t = s;
  t.state.specular_needs_ndotl = false;
  t.objects[0].material.shininess = 0.0;
  EXPECT_EQ(px(run(t), 5, 5), glm::ivec3(spec8(0.65), spec8(0.55), spec8(0.55)));
}

TEST(GoldenStability, NanNormal) {
  const Scene s = normals_scene({kNaN, 0, 1});
  EXPECT_EQ(px(run(s), 5, 5), glm::ivec3(spec8(0.15), spec8(0.05), spec8(0.05)));
  const Scene t = normals_scene({kInf, 0, 0});
  EXPECT_EQ(px(run(t), 5, 5), glm::ivec3(spec8(0.15), spec8(0.05), spec8(0.05)));
}

TEST(GoldenStability, LightExactlyAtTheVertex) {
  // d = 0: L = normalize(0) = 0, so no diffuse and (n.L = 0) no specular; Atten = a0 stays
  // finite. The vertex gets emissive + ambient; the rest of the triangle is lit normally.
  Material m = shiny(8.0);
  Scene s = plane(m);
  s.lights.push_back(point_at({-60, -60, 0}));  // the quad's first vertex
  s.lights[0].att1 = 1.0;
  const auto setup = rg1::golden::prepare_lighting(s);
  const glm::dvec3 c = rg1::golden::shade(setup, m, {-60, -60, 0}, {0, 0, 1});
  EXPECT_EQ(c, glm::dvec3(0.05));
  run(s);
  run(s, phong());
  // The lecture's switch: with specular kept where n.L <= 0, H = V and the specular is
  // max(n.V, 0)^S Ms Ls (documented in docs/stability.md).
  s.state.specular_needs_ndotl = false;
  const glm::dvec3 v = glm::normalize(glm::dvec3(0, 0, 10) - glm::dvec3(-60, -60, 0));
  const glm::dvec3 c2 = rg1::golden::shade(rg1::golden::prepare_lighting(s), m, {-60, -60, 0}, {0, 0, 1});
  EXPECT_NEAR(c2.x, 0.05 + 0.5 * std::pow(v.z, 8.0), 1e-15);
}

TEST(GoldenStability, AllAttenuationTermsZero) {
  // Atten = 0 would divide by zero: the light contributes nothing.
  Scene s = plane(shiny(8.0));
  s.lights.push_back(point_at({0, 0, 10}));
  s.lights[0].att0 = s.lights[0].att1 = s.lights[0].att2 = 0.0;
  const auto r = run(s, phong());
  EXPECT_EQ(count_pixels(r, [](glm::ivec3 c) { return c.x != round8(0.05); }), 0);
  s.lights[0].att0 = -1.0;  // negative: the same
  EXPECT_EQ(px(run(s), 16, 16).x, spec8(0.05));
}

Light spot_down(double falloff, const glm::dvec3& dir = {0, 0, -1}) {
  Light l = point_at({0, 0, 4});
  l.type = LightType::Spot;
  l.direction = dir;
  l.spot_falloff = falloff;
  return l;
}

TEST(GoldenStability, SpotFalloffZero) {
  // max(-L.d, 0)^0 = 1 everywhere (0^0 = 1), even behind the spot: it is a point light.
  Scene s = plane(shiny(8.0)), p = plane(shiny(8.0)), back = plane(shiny(8.0));
  s.lights.push_back(spot_down(0.0));
  p.lights.push_back(point_at({0, 0, 4}));
  back.lights.push_back(spot_down(0.0, {0, 0, 1}));
  const auto rp = run(p, phong());
  EXPECT_EQ(run(s, phong()).image, rp.image);
  EXPECT_EQ(run(back, phong()).image, rp.image);
}

TEST(GoldenStability, SpotFalloff1000) {
  // A pencil beam: full on the axis; one pixel away (14 degrees off) cos^1000 is 1e-13.
  Material m = shiny(0.0);
  m.specular = glm::dvec3(0.0);
  Scene s = plane(m);
  s.lights.push_back(spot_down(1000.0));
  const auto r = run(s, phong());
  EXPECT_EQ(px(r, 16, 16).x, round8(0.05 + 0.25));
  EXPECT_EQ(px(r, 17, 16).x, round8(0.05 + 0.25 * std::pow(4.0 / std::sqrt(17.0), 1001.0)));
  EXPECT_EQ(px(r, 20, 16).x, round8(0.05));
}

TEST(GoldenStability, ZeroSpotDirection) {
  Scene s = plane(shiny(8.0));
  s.lights.push_back(spot_down(2.0, {0, 0, 0}));
  const auto r = run(s, phong());
  EXPECT_EQ(count_pixels(r, [](glm::ivec3 c) { return c.x != round8(0.05); }), 0);
}

// A white plane at eye depth d (orthographic), fog colour black.
Scene fogged_plane(double d, rg1::scene::FogMode mode) {
  Scene s = ortho_scene(8, 8);
  s.fog.mode = mode;
  s.fog.color = glm::dvec3(0.0);
  add(s, quad(-10, -10, 10, 10, 10.0 - d), unlit_material(glm::dvec3(1.0)));
  return s;
}

TEST(GoldenStability, FogStartEqualsEnd) {
  // A step at d = start: clear before it, full fog from it on; no division by zero.
  for (bool per_pixel : {false, true}) {
    Options o;
    o.fog_per_pixel = per_pixel;
    Scene before = fogged_plane(4.999, rg1::scene::FogMode::Linear), at = fogged_plane(5.0, rg1::scene::FogMode::Linear);
    before.fog.start = before.fog.end = at.fog.start = at.fog.end = 5.0;
    EXPECT_EQ(px(run(before, o), 3, 3).x, 255);
    EXPECT_EQ(px(run(at, o), 3, 3).x, 0);
  }
}

TEST(GoldenStability, FogStartAfterEnd) {
  // Taken literally: a falling ramp, f = 1 up to `end`, 0 from `start` on.
  Scene s = fogged_plane(6.0, rg1::scene::FogMode::Linear);
  s.fog.start = 8.0;
  s.fog.end = 4.0;
  // f = (6 - 8) / (4 - 8) = 1/2: f9 = 128, (255 * 128 + 128) >> 8 = 128.
  EXPECT_EQ(px(run(s), 3, 3).x, 128);
  s.fog.start = 5.0;  // f = (6 - 5) / (4 - 5) < 0: clear
  EXPECT_EQ(px(run(s), 3, 3).x, 255);
  s.fog.start = 7.0;
  s.fog.end = 6.5;  // d = 6 < end: (6 - 7) / (6.5 - 7) = 2, full fog
  EXPECT_EQ(px(run(s), 3, 3).x, 0);
}

TEST(GoldenStability, FogDensityZero) {
  for (auto mode : {rg1::scene::FogMode::Exp, rg1::scene::FogMode::Exp2}) {
    Scene s = fogged_plane(6.0, mode);
    s.fog.density = 0.0;
    EXPECT_EQ(px(run(s), 3, 3).x, 255);
    s.fog.density = -3.0;  // negative: taken as 0
    EXPECT_EQ(px(run(s), 3, 3).x, 255);
  }
}

TEST(GoldenStability, FogDensity1e6) {
  for (auto mode : {rg1::scene::FogMode::Exp, rg1::scene::FogMode::Exp2}) {
    Scene s = fogged_plane(6.0, mode);
    s.fog.density = 1e6;
    s.fog.color = {0.2, 0.4, 0.6};
    EXPECT_EQ(px(run(s), 3, 3), glm::ivec3(round8(0.2), round8(0.4), round8(0.6)));
    Options o;
    o.fog_per_pixel = true;
    EXPECT_EQ(px(run(s, o), 3, 3), glm::ivec3(round8(0.2), round8(0.4), round8(0.6)));
  }
}

TEST(GoldenStability, NearTinyFarHugeInZ16) {
  // near 1e-4, far 1e6: Z16 spends almost all codes within the first metre. Planes at eye
  // depth 10 and 11 both land on code 65534, so with LessEqual the later (farther) one wins:
  // z-fighting is the defined outcome in Z16; Z24 keeps them apart.
  auto zw = [](double d) { return 1e6 / (1e6 - 1e-4) * (1.0 - 1e-4 / d); };
  EXPECT_EQ(std::floor(zw(10) * 65535 + 0.5), 65534);
  EXPECT_EQ(std::floor(zw(11) * 65535 + 0.5), 65534);
  for (auto fmt : {rg1::scene::DepthFormat::Z16, rg1::scene::DepthFormat::Z24}) {
    Scene s = persp_scene(16, 16, 0.0, 60.0);
    s.camera.eye = {0, 0, 0};
    s.camera.target = {0, 0, -1};
    s.camera.near_plane = 1e-4;
    s.camera.far_plane = 1e6;
    add(s, quad(-20, -20, 20, 20, -10.0), unlit_material({1, 0, 0}));
    add(s, quad(-20, -20, 20, 20, -11.0), unlit_material({0, 1, 0}));
    Options o;
    o.depth = fmt;
    const auto r = run(s, o);
    EXPECT_EQ(px(r, 8, 8), fmt == rg1::scene::DepthFormat::Z16 ? glm::ivec3(0, 255, 0) : glm::ivec3(255, 0, 0));
    if (fmt == rg1::scene::DepthFormat::Z16) {
      EXPECT_EQ(r.depth[8 * 16 + 8] * 65535.0, 65534.0);
    }
  }
}

TEST(GoldenStability, Coordinates1e7) {
  // A triangle with vertices ten million units out that covers the view: the guard band clips
  // it to window coordinates the integer setup holds exactly, and it fills the viewport.
  Scene s = persp_scene(32, 32);
  add(s, triangle({-1e7, -1e7, 0}, {1e7, -1e7, 0}, {0, 1e7, 0}), unlit_material({0, 0, 1}));
  const auto r = run(s);
  EXPECT_EQ(r.counts.clipped, 1);
  EXPECT_EQ(count_pixels(r, [](glm::ivec3 c) { return c != glm::ivec3(0, 0, 255); }), 0);
  // The same far out of view: rejected, nothing drawn.
  Scene t = persp_scene(32, 32);
  add(t, triangle({1e7, 1e7, 0}, {1.1e7, 1e7, 0}, {1e7, 1.1e7, 0}), unlit_material({0, 0, 1}));
  const auto rt = run(t);
  EXPECT_EQ(rt.counts.clip_rejected, 1);
  EXPECT_EQ(rt.counts.pixels_drawn, 0);
}

TEST(GoldenStability, SliverFarThinnerThanAPixel) {
  // 58 pixels long, 1/1000 pixel wide, vertex colours 0.8, 0.2, 0.2. Spec mode: the snap merges
  // two vertices (zero area, nothing drawn). Ideal mode: whatever samples it covers get colours
  // inside the vertex range (the barycentrics come from the edge values, not the tiny area).
  const int W = 64, H = 64;
  Scene s = ortho_scene(W, H);
  s.global_ambient = glm::dvec3(0.0);
  Mesh m = triangle(ortho_world(W, H, 2.0, 2.0), ortho_world(W, H, 60.0, 40.0), ortho_world(W, H, 60.0, 40.001));
  const glm::dvec3 quarter = glm::normalize(glm::dvec3(std::sqrt(15.0), 0.0, 1.0));  // n.L = 1/4
  m.normals = {{0, 0, 1}, quarter, quarter};
  Material mat;
  mat.emissive = glm::dvec3(0.0);
  mat.ambient = glm::dvec3(0.0);
  mat.diffuse = glm::dvec3(0.8);
  add(s, m, mat);
  Light l;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  const auto r = run(s);
  EXPECT_EQ(r.counts.zero_area, 1);
  EXPECT_EQ(r.counts.pixels_drawn, 0);
  Options one = ideal(1);
  one.aa = rg1::scene::AAMode::None;
  const auto r1 = run(s, one);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (std::isnan(r1.depth[y * W + x])) continue;
      EXPECT_GE(px(r1, x, y).x, round8(0.2));
      EXPECT_LE(px(r1, x, y).x, round8(0.8));
    }
  }
  EXPECT_LT(r1.counts.pixels_drawn, 4);
  // Dense: about area * 64 = 1.9 samples are covered; the sliver shows as a faint trace.
  const auto r8 = run(s, ideal(8));
  EXPECT_LT(r8.counts.pixels_drawn, 16);
  EXPECT_EQ(r8.counts.zero_area, 0);
}

TEST(GoldenStability, VerticesBehindTheEye) {
  // Two vertices behind the eye: clipped at the near plane, the rest drawn with finite depth.
  Scene s = persp_scene(32, 32, 5.0, 60.0);
  add(s, triangle({0, -1, -10}, {-4, -1, 20}, {4, -1, 20}), unlit_material(glm::dvec3(1.0)));
  const auto r = run(s);
  EXPECT_EQ(r.counts.clipped, 1);
  EXPECT_GT(r.counts.pixels_drawn, 50);
  // All three behind: rejected by the near plane.
  Scene t = persp_scene(32, 32, 5.0, 60.0);
  add(t, triangle({0, -1, 10}, {-4, -1, 20}, {4, -1, 20}), unlit_material(glm::dvec3(1.0)));
  const auto rt = run(t);
  EXPECT_EQ(rt.counts.clip_rejected, 1);
  EXPECT_EQ(rt.counts.pixels_drawn, 0);
  // A vertex exactly at the eye (w = 0): cut by the near plane, no division by zero. A plane
  // through the eye is seen edge-on, so at most a line of pixels remains.
  Scene u = persp_scene(32, 32, 5.0, 60.0);
  add(u, triangle({0, 0, 5}, {-4, -1, -5}, {4, -1, -5}), unlit_material(glm::dvec3(1.0)));
  const auto ru = run(u);
  EXPECT_EQ(ru.counts.clipped, 1);
  EXPECT_LE(ru.counts.pixels_drawn, 32);
}

TEST(GoldenStability, VertexExactlyOnTheNearPlane) {
  // Orthographic, eye at z = 10, near 1: the plane z = 9 is exactly on the near plane. It is
  // inside (z_clip = 0 >= 0), not clipped, and has depth 0.
  Scene s = ortho_scene(8, 8);
  add(s, quad(-10, -10, 10, 10, 9.0), unlit_material(glm::dvec3(1.0)));
  const auto r = run(s);
  EXPECT_EQ(r.counts.clipped, 0);
  EXPECT_EQ(r.counts.pixels_drawn, 64);
  EXPECT_EQ(r.depth[0], 0.0);
}

Scene two_triangles() {
  Scene s = ortho_scene(16, 16);
  add(s, triangle({-8, -8, 0}, {8, -8, 0}, {-8, 8, 0}), unlit_material({1, 0, 0}));
  add(s, triangle({8, -8, 0}, {8, 8, 0}, {-8, 8, 0}), unlit_material({0, 1, 0}));
  return s;
}

TEST(GoldenStability, NanAndInfInPositions) {
  for (double bad : {kNaN, kInf, -kInf}) {
    Scene s = two_triangles();
    s.meshes[1].positions[1].x = bad;
    const auto r = run(s);
    EXPECT_EQ(r.counts.nonfinite, 1) << bad;
    EXPECT_EQ(count_pixels(r, [](glm::ivec3 c) { return c.y != 0; }), 0);  // green dropped
    EXPECT_GT(count_pixels(r, [](glm::ivec3 c) { return c.x == 255; }), 100);  // red drawn
  }
}

TEST(GoldenStability, NanAndInfInMatrices) {
  for (double bad : {kNaN, kInf}) {
    Scene s = two_triangles();
    s.objects[0].transform.has_matrix = true;
    s.objects[0].transform.matrix = glm::dmat4(1.0);
    s.objects[0].transform.matrix[3][1] = bad;  // translation y
    const auto r = run(s);
    EXPECT_EQ(r.counts.nonfinite, 1) << bad;
    EXPECT_EQ(count_pixels(r, [](glm::ivec3 c) { return c.x != 0; }), 0);
    // In the projection too: everything is dropped.
    Scene t = two_triangles();
    auto m = matrices(t);
    m.projection[0][0] = bad;
    Options o;
    o.want_linear_rgb = true;
    const auto rt = rg1::golden::render(t, o, m);
    expect_clean(rt);
    EXPECT_EQ(rt.counts.nonfinite, 2);
    EXPECT_EQ(rt.counts.pixels_drawn, 0);
  }
}

}  // namespace
