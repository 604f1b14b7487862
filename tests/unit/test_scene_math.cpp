// The scene matrices: the conventions in docs/arithmetic.md ("Coordinate systems"), checked
// against hand-written formulas rather than against GLM itself.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scene/scene.h"

using namespace rg1::scene;

namespace {

const double kPi = std::acos(-1.0);

glm::dvec4 apply(const glm::dmat4& m, const glm::dvec3& p) { return m * glm::dvec4(p, 1.0); }

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

glm::dvec3 rot_x(double deg, glm::dvec3 p) {
  const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
}
glm::dvec3 rot_y(double deg, glm::dvec3 p) {
  const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}
glm::dvec3 rot_z(double deg, glm::dvec3 p) {
  const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
}

Camera perspective(double fov, double n, double f) {
  Camera c;
  c.fov_y_deg = fov;
  c.near_plane = n;
  c.far_plane = f;
  return c;
}

}  // namespace

TEST(SceneMath, ProjectionPerspectiveNearIsZeroFarIsW) {
  const Camera c = perspective(60.0, 0.5, 50.0);
  const glm::dmat4 p = projection_matrix(c, Viewport{640, 480});
  const glm::dvec4 n = apply(p, {0, 0, -0.5});
  const glm::dvec4 f = apply(p, {0, 0, -50.0});
  EXPECT_NEAR(n.z, 0.0, 1e-15);
  EXPECT_NEAR(n.w, 0.5, 1e-15);  // w is the distance in front of the eye
  EXPECT_NEAR(f.z, f.w, 1e-12);
  EXPECT_NEAR(f.w, 50.0, 1e-12);
  // Depth grows monotonically in between, and leaves [0, w] outside.
  double last = -1.0;
  for (double d = 0.5; d <= 50.0; d *= 1.5) {
    const glm::dvec4 q = apply(p, {0, 0, -d});
    EXPECT_GT(q.z / q.w, last);
    last = q.z / q.w;
  }
  EXPECT_LT(apply(p, {0, 0, -0.25}).z, 0.0);
  const glm::dvec4 beyond = apply(p, {0, 0, -60.0});
  EXPECT_GT(beyond.z, beyond.w);
}

TEST(SceneMath, ProjectionPerspectiveEdgesAndAspect) {
  const Camera c = perspective(50.0, 1.0, 10.0);
  const Viewport v{800, 400};  // aspect 2
  const glm::dmat4 p = projection_matrix(c, v);
  const double d = 3.0;
  const double half_h = d * std::tan(25.0 * kPi / 180.0);
  const glm::dvec4 top = apply(p, {0, half_h, -d});
  EXPECT_NEAR(top.y / top.w, 1.0, 1e-12);  // y up: the top of the frustum is +w
  const glm::dvec4 right = apply(p, {2.0 * half_h, 0, -d});
  EXPECT_NEAR(right.x / right.w, 1.0, 1e-12);
  const glm::dvec4 corner = apply(p, {-2.0 * half_h, -half_h, -d});
  EXPECT_NEAR(corner.x / corner.w, -1.0, 1e-12);
  EXPECT_NEAR(corner.y / corner.w, -1.0, 1e-12);
}

TEST(SceneMath, ProjectionOrthographic) {
  Camera c;
  c.orthographic = true;
  c.ortho_height = 4.0;
  c.near_plane = 1.0;
  c.far_plane = 9.0;
  const glm::dmat4 p = projection_matrix(c, Viewport{300, 200});  // aspect 1.5
  const glm::dvec4 n = apply(p, {0, 0, -1.0});
  const glm::dvec4 f = apply(p, {0, 0, -9.0});
  EXPECT_NEAR(n.z, 0.0, 1e-15);
  EXPECT_NEAR(f.z, f.w, 1e-15);
  EXPECT_EQ(n.w, 1.0);
  EXPECT_NEAR(apply(p, {0, 0, -5.0}).z, 0.5, 1e-15);  // linear in depth
  const glm::dvec4 tr = apply(p, {3.0, 2.0, -4.0});  // half width = 2 * 1.5
  EXPECT_NEAR(tr.x, 1.0, 1e-15);
  EXPECT_NEAR(tr.y, 1.0, 1e-15);
}

TEST(SceneMath, ViewMatrixLooksDownMinusZ) {
  Camera c;
  c.eye = {1, 2, 3};
  c.target = {1, 2, -7};
  c.up = {0, 1, 0};
  const glm::dmat4 v = view_matrix(c);
  expect_near(glm::dvec3(apply(v, c.eye)), {0, 0, 0});
  expect_near(glm::dvec3(apply(v, c.target)), {0, 0, -10});
  expect_near(glm::dvec3(apply(v, c.eye + glm::dvec3(0, 1, 0))), {0, 1, 0});
  expect_near(glm::dvec3(apply(v, c.eye + glm::dvec3(1, 0, 0))), {1, 0, 0});  // right-handed
}

TEST(SceneMath, ViewMatrixGeneralCamera) {
  Camera c;
  c.eye = {4, 3, 0};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  const glm::dmat4 v = view_matrix(c);
  expect_near(glm::dvec3(apply(v, c.target)), {0, 0, -5});
  // The up vector stays in the eye's y-z plane, on the +y side.
  const glm::dvec3 u = glm::dvec3(apply(v, c.eye + glm::dvec3(0, 1, 0)));
  EXPECT_NEAR(u.x, 0.0, 1e-12);
  EXPECT_GT(u.y, 0.0);
  // A world point to the camera's right (x cross y of the view) lands at +x.
  const glm::dvec3 right = glm::normalize(glm::cross(c.target - c.eye, c.up));
  EXPECT_GT(apply(v, c.eye + right).x, 0.99);
}

TEST(SceneMath, ModelMatrixOrder) {
  Transform t;
  t.translate = {1, -2, 3};
  t.rotate_deg = {30, 45, 60};
  t.scale = {2, 3, 0.5};
  const glm::dmat4 m = model_matrix(t, 0);
  for (const glm::dvec3 p : {glm::dvec3(1, 0, 0), glm::dvec3(0.3, -0.7, 1.1), glm::dvec3(-2, 5, 0.25)}) {
    const glm::dvec3 want = t.translate + rot_z(60, rot_y(45, rot_x(30, p * t.scale)));
    expect_near(glm::dvec3(apply(m, p)), want);
  }
}

TEST(SceneMath, ModelMatrixRotationsAreRightHanded) {
  Transform t;
  t.rotate_deg = {0, 90, 0};
  expect_near(glm::dvec3(apply(model_matrix(t, 0), {1, 0, 0})), {0, 0, -1});
  t.rotate_deg = {90, 0, 0};
  expect_near(glm::dvec3(apply(model_matrix(t, 0), {0, 1, 0})), {0, 0, 1});
  t.rotate_deg = {0, 0, 90};
  expect_near(glm::dvec3(apply(model_matrix(t, 0), {1, 0, 0})), {0, 1, 0});
}

TEST(SceneMath, ModelMatrixSpinAddsPerFrame) {
  Transform spun;
  spun.rotate_deg = {10, 50, 0};
  spun.spin_deg_per_frame = {0, 10, 5};
  Transform fixed;
  fixed.rotate_deg = {10, 90, 20};
  const glm::dmat4 a = model_matrix(spun, 4), b = model_matrix(fixed, 0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-12);
  const glm::dmat4 frame0 = model_matrix(spun, 0);
  Transform still;
  still.rotate_deg = spun.rotate_deg;
  EXPECT_EQ(frame0, model_matrix(still, 0));
}

TEST(SceneMath, ModelMatrixExplicitMatrixWins) {
  Transform t;
  t.translate = {9, 9, 9};
  t.spin_deg_per_frame = {0, 45, 0};
  t.has_matrix = true;
  t.matrix = glm::dmat4(1.0);
  t.matrix[3] = glm::dvec4(5, 6, 7, 1);
  t.matrix[0][1] = 0.5;  // a shear, which no TRS can express
  EXPECT_EQ(model_matrix(t, 3), t.matrix);
  expect_near(glm::dvec3(apply(model_matrix(t, 3), {1, 0, 0})), {6, 6.5, 7});
}

TEST(SceneMath, IdentityByDefault) {
  EXPECT_EQ(model_matrix(Transform(), 0), glm::dmat4(1.0));
  EXPECT_EQ(model_matrix(Transform(), 100), glm::dmat4(1.0));
}
