// The lecture's lighting equation in the golden model, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/golden/lighting.h"
#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Mode;
using rg1::golden::Options;
using rg1::golden::prepare_lighting;
using rg1::golden::shade;
using rg1::scene::Shading;

Light directional(const glm::dvec3& dir, const glm::dvec3& diffuse = glm::dvec3(1.0),
                  const glm::dvec3& specular = glm::dvec3(0.0)) {
  Light l;
  l.type = LightType::Directional;
  l.direction = dir;
  l.diffuse = diffuse;
  l.specular = specular;
  return l;
}

Light point(const glm::dvec3& pos, double a0 = 1, double a1 = 0, double a2 = 0) {
  Light l;
  l.type = LightType::Point;
  l.position = pos;
  l.att0 = a0;
  l.att1 = a1;
  l.att2 = a2;
  l.specular = glm::dvec3(0.0);
  return l;
}

Material matte(const glm::dvec3& ambient, const glm::dvec3& diffuse) {
  Material m;
  m.emissive = glm::dvec3(0.0);
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = glm::dvec3(0.0);
  return m;
}

// A 17 x 17 orthographic view of a plane at z = 0 wider than the view, so the centre pixel's
// centre is the world origin.
Scene lit_plane(const Material& m) {
  Scene s = ortho_scene(17, 17);
  s.global_ambient = {0.2, 0.2, 0.2};
  add(s, quad(-40, -40, 40, 40), m);
  return s;
}

TEST(Golden, LightingDirectionalAtKnownAngle) {
  // Light 60 degrees off the normal: n.L = cos 60 = 1/2, so C = Ma La + Md Ld / 2, per channel.
  const double th = 60.0 * kPi / 180.0;
  const Material m = matte({0.2, 0.4, 0.6}, {0.8, 0.6, 0.4});
  Scene s = lit_plane(m);
  s.lights.push_back(directional({-std::sin(th), 0.0, -std::cos(th)}, {1.0, 0.5, 0.25}));
  const glm::dvec3 want = m.ambient * 0.2 + 0.5 * m.diffuse * glm::dvec3(1.0, 0.5, 0.25);
  const glm::ivec3 spec(spec8(want.x), spec8(want.y), spec8(want.z));
  for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    Options o;
    o.shading = sh;
    const auto r = draw(s, o);
    for (int y = 0; y < 17; ++y)
      for (int x = 0; x < 17; ++x) ASSERT_EQ(px(r, x, y), spec) << x << "," << y;
  }
  // The values themselves, so a wrong formula cannot hide behind a shared helper.
  EXPECT_EQ(spec, glm::ivec3(112, 59, 43));
  const auto ri = draw(s, ideal(2));
  EXPECT_EQ(px(ri, 8, 8), glm::ivec3(round8(want.x), round8(want.y), round8(want.z)));
}

TEST(Golden, LightingClampsOnceAfterTheSum) {
  Scene s = lit_plane(matte(glm::dvec3(0.0), glm::dvec3(1.0)));
  s.global_ambient = glm::dvec3(0.0);
  // +1.2 and -0.5 of red: 0.7 when clamped once after the sum, 0.5 if clamped per light.
  s.lights.push_back(directional({0, 0, -1}, {1.2, 0.3, 0.0}));
  s.lights.push_back(directional({0, 0, -1}, {-0.5, 0.3, 0.0}));
  const auto setup = prepare_lighting(s);
  const glm::dvec3 c = shade(setup, s.objects[0].material, {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(c.x, 0.7, 1e-15);
  EXPECT_NEAR(c.y, 0.6, 1e-15);
  s.lights[1].diffuse = {0.5, 0.9, 0.0};
  const glm::dvec3 c2 = shade(prepare_lighting(s), s.objects[0].material, {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(c2.x, 1.0);
  EXPECT_EQ(c2.y, 1.0);
  EXPECT_EQ(px(draw(s), 8, 8), glm::ivec3(255, 255, 0));
}

TEST(Golden, LightingAttenuation) {
  const Material m = matte(glm::dvec3(0.0), glm::dvec3(1.0));
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  const double h = 4.0, a0 = 0.5, a1 = 0.25, a2 = 0.125;
  s.lights.push_back(point({0, 0, h}, a0, a1, a2));
  const auto setup = prepare_lighting(s);
  for (double x : {0.0, 1.0, 3.0, 7.5}) {
    const double d = std::sqrt(x * x + h * h);
    const double want = (h / d) / (a0 + a1 * d + a2 * d * d);
    EXPECT_NEAR(shade(setup, m, {x, 0, 0}, {0, 0, 1}).x, want, 1e-15) << x;
  }
  // Directly below the light: n.L = 1, Atten = 0.5 + 1 + 2 = 3.5. Per pixel (Phong), since
  // Gouraud would interpolate the far-away corners.
  Options phong;
  phong.shading = Shading::Phong;
  EXPECT_EQ(px(draw(s, phong), 8, 8).x, round8(1.0 / 3.5));
  // Attenuation does not apply to directional lights.
  s.lights[0] = directional({0, 0, -1});
  s.lights[0].att0 = 4.0;
  EXPECT_EQ(px(draw(s), 8, 8).x, 255);
}

Light spot(const glm::dvec3& pos, const glm::dvec3& dir, double falloff) {
  Light l = point(pos);
  l.type = LightType::Spot;
  l.direction = dir;
  l.spot_falloff = falloff;
  return l;
}

TEST(Golden, LightingSpotAimedAtThePlaneLightsIt) {
  const Material m = matte(glm::dvec3(0.0), glm::dvec3(1.0));
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  s.lights.push_back(spot({0, 0, 4}, {0, 0, -1}, 2.0));
  Options phong;
  phong.shading = Shading::Phong;
  const auto r = draw(s, phong);
  EXPECT_EQ(px(r, 8, 8).x, 255);  // on the axis: spot = 1, n.L = 1
  // Off the axis at world (3, 0): cos(alpha) = n.L = 4/5, so C = (4/5)^2 * 4/5.
  const glm::dvec3 p = ortho_world(17, 17, 11.5, 8.5);
  ASSERT_EQ(p, glm::dvec3(3, 0, 0));
  EXPECT_EQ(px(r, 11, 8).x, round8(std::pow(0.8, 2.0) * 0.8));
  EXPECT_NEAR(shade(prepare_lighting(s), m, p, {0, 0, 1}).x, 0.512, 1e-15);
}

TEST(Golden, LightingSpotAimedAwayLeavesThePlaneDark) {
  const Material m = matte(glm::dvec3(0.0), glm::dvec3(1.0));
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  s.lights.push_back(spot({0, 0, 4}, {0, 0, 1}, 2.0));
  Options phong;
  phong.shading = Shading::Phong;
  const auto r = draw(s, phong);
  EXPECT_EQ(count_pixels(r, [](glm::ivec3 c) { return c.x != 0; }), 0);
  // The same spot as a point light (falloff irrelevant) would light it: the cut is the spot.
  s.lights[0].type = LightType::Point;
  EXPECT_EQ(px(draw(s, phong), 8, 8).x, 255);
}

TEST(Golden, LightingRangeCutsOff) {
  const Material m = matte(glm::dvec3(0.0), glm::dvec3(1.0));
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  s.lights.push_back(point({0, 0, 4}));
  s.lights[0].range = 5.0;
  Options phong;
  phong.shading = Shading::Phong;
  const auto r = draw(s, phong);
  EXPECT_EQ(px(r, 8, 8).x, 255);        // d = 4
  EXPECT_EQ(px(r, 11, 8).x, round8(0.8));  // d = 5 exactly: not beyond the range
  EXPECT_EQ(px(r, 12, 8).x, 0);            // d = sqrt(32) > 5
  s.lights[0].range = 3.9;
  EXPECT_EQ(px(draw(s, phong), 8, 8).x, 0);
}

TEST(Golden, LightingSpecularNeedsNdotLSwitch) {
  Material m = matte(glm::dvec3(0.0), glm::dvec3(0.0));
  m.specular = glm::dvec3(1.0);
  m.shininess = 1.0;
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  s.state.local_viewer = false;  // V = (0, 0, 1)
  // The light is just below the surface's horizon: n.L < 0 but n.H > 0.
  const glm::dvec3 to_light = glm::normalize(glm::dvec3(1.0, 0.0, -0.2));
  s.lights.push_back(directional(-to_light, glm::dvec3(0.0), glm::dvec3(1.0)));
  const double nh = glm::normalize(to_light + glm::dvec3(0, 0, 1)).z;
  ASSERT_GT(nh, 0.0);
  s.state.specular_needs_ndotl = true;
  EXPECT_EQ(shade(prepare_lighting(s), m, {0, 0, 0}, {0, 0, 1}).x, 0.0);
  EXPECT_EQ(px(draw(s), 8, 8).x, 0);
  s.state.specular_needs_ndotl = false;  // the lecture's literal formula
  EXPECT_NEAR(shade(prepare_lighting(s), m, {0, 0, 0}, {0, 0, 1}).x, nh, 1e-15);
  EXPECT_EQ(px(draw(s), 8, 8).x, spec8(nh));
}

TEST(Golden, LightingLocalAndInfiniteViewer) {
  Material m = matte(glm::dvec3(0.0), glm::dvec3(0.0));
  m.specular = glm::dvec3(1.0);
  m.shininess = 1.0;
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  s.lights.push_back(directional({0, 0, -1}, glm::dvec3(0.0), glm::dvec3(1.0)));  // L = +z
  const glm::dvec3 p(6.0, 0.0, 0.0);
  // Local: V from p to the eye at (0, 0, 10).
  const glm::dvec3 v = glm::normalize(glm::dvec3(0, 0, 10) - p);
  const double local = glm::normalize(glm::dvec3(0, 0, 1) + v).z;
  s.state.local_viewer = true;
  EXPECT_NEAR(shade(prepare_lighting(s), m, p, {0, 0, 1}).x, local, 1e-15);
  // Infinite: V is the camera's backward axis, +z here, so H = n and n.H = 1.
  s.state.local_viewer = false;
  EXPECT_EQ(shade(prepare_lighting(s), m, p, {0, 0, 1}).x, 1.0);
  // An infinite viewer follows the camera's axis, not a fixed world direction.
  s.camera.eye = {10.0, 0.0, 0.0};
  s.camera.target = {0.0, 0.0, 0.0};
  const double tilted = glm::normalize(glm::dvec3(0, 0, 1) + glm::dvec3(1, 0, 0)).z;
  EXPECT_NEAR(shade(prepare_lighting(s), m, p, {0, 0, 1}).x, tilted, 1e-15);
}

TEST(Golden, LightingZeroToTheZeroIsOne) {
  Material m = matte(glm::dvec3(0.0), glm::dvec3(0.0));
  m.specular = glm::dvec3(0.5);
  m.shininess = 0.0;
  Scene s = lit_plane(m);
  s.global_ambient = glm::dvec3(0.0);
  s.state.specular_needs_ndotl = false;
  s.state.local_viewer = false;
  // L = -V: H = normalize(0) = 0, n.H = 0, and 0^0 = 1 gives the full specular.
  s.lights.push_back(directional({0, 0, 1}, glm::dvec3(0.0), glm::dvec3(1.0)));
  EXPECT_EQ(shade(prepare_lighting(s), m, {0, 0, 0}, {0, 0, 1}).x, 0.5);
  m.shininess = 1.0;
  EXPECT_EQ(shade(prepare_lighting(s), m, {0, 0, 0}, {0, 0, 1}).x, 0.0);
}

TEST(Golden, LightingEightLightsAndEveryTerm) {
  Material m;
  m.emissive = {0.05, 0.0, 0.0};
  m.ambient = {0.5, 0.0, 0.0};
  m.diffuse = {0.1, 0.0, 0.0};
  m.specular = {0.0, 0.0, 0.0};
  Scene s = lit_plane(m);
  s.global_ambient = {0.1, 0.1, 0.1};
  for (int i = 0; i < 8; ++i) s.lights.push_back(directional({0, 0, -1}));
  // Ce + Ma La + 8 Md Ld = 0.05 + 0.05 + 0.8.
  EXPECT_NEAR(shade(prepare_lighting(s), m, {0, 0, 0}, {0, 0, 1}).x, 0.9, 1e-15);
  EXPECT_EQ(px(draw(s), 3, 3).x, spec8(0.9));
}

TEST(Golden, LightingNormalsUseTheInverseTranspose) {
  // Scaling z by 4 tilts a (1, 0, 1) normal towards x: the normal matrix is the inverse
  // transpose, giving (1, 0, 1/4), n.L = 0.25 / sqrt(1.0625) (the model matrix itself would
  // give (1, 0, 4)).
  const Material m = matte(glm::dvec3(0.0), glm::dvec3(1.0));
  Scene s = ortho_scene(8, 8);
  s.global_ambient = glm::dvec3(0.0);
  rg1::scene::Transform t;
  t.scale = {1.0, 1.0, 4.0};
  add(s, quad(-10, -10, 10, 10, 0.0, glm::dvec3(1.0, 0.0, 1.0)), m, t);
  s.lights.push_back(directional({0, 0, -1}));
  EXPECT_EQ(px(draw(s), 4, 4).x, spec8(0.25 / std::sqrt(1.0625)));
}

TEST(Golden, LightingOffGivesTheDiffuseColour) {
  Material m = matte({1, 1, 1}, {0.25, 0.5, 0.75});
  m.emissive = {1, 0, 0};
  Scene s = lit_plane(m);
  s.state.lighting = false;
  s.lights.push_back(directional({0, 0, -1}));
  EXPECT_EQ(px(draw(s), 4, 4), glm::ivec3(spec8(0.25), spec8(0.5), spec8(0.75)));
}

}  // namespace
