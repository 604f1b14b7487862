// Tnl: lighting and transform of one vertex against closed-form values.
#include <cmath>

#include <gtest/gtest.h>

#include "rtl_model/core/tnl.h"

using namespace rg1::core;

namespace {

TnlState one_light(LightKind kind) {
  TnlState s;
  s.ambient = {0, 0, 0};
  s.diffuse = {1, 1, 1};
  s.light_mask = 1;
  s.lights[0].kind = kind;
  s.lights[0].diffuse = {1, 1, 1};
  s.lights[0].specular = {0, 0, 0};
  return s;
}

const V3 kUp{0, 0, 1};  // normal facing the eye

}  // namespace

TEST(Tnl, DirectionalDiffuseIsCosine) {
  TnlState s = one_light(LightKind::Directional);
  const float a = 0.6f;
  s.lights[0].direction = {-std::sin(a), 0, -std::cos(a)};  // travelling into the surface
  const V3 c = light_vertex(s, {0, 0, -5}, kUp);
  EXPECT_NEAR(c.x, std::cos(a), 1e-6);
  EXPECT_NEAR(c.y, std::cos(a), 1e-6);
}

TEST(Tnl, AmbientAndEmissiveAlone) {
  TnlState s;
  s.global_ambient = {0.5f, 0.25f, 1.0f};
  s.ambient = {0.5f, 0.5f, 0.5f};
  s.emissive = {0.1f, 0, 0};
  const V3 c = light_vertex(s, {0, 0, -1}, kUp);
  EXPECT_FLOAT_EQ(c.x, 0.35f);
  EXPECT_FLOAT_EQ(c.y, 0.125f);
  EXPECT_FLOAT_EQ(c.z, 0.5f);
}

TEST(Tnl, ClampOnceAfterTheSum) {
  TnlState s = one_light(LightKind::Directional);
  s.lights[0].direction = {0, 0, -1};
  s.emissive = {0.8f, 0.8f, 0.8f};
  s.diffuse = {0.5f, -0.5f, 0.0f};  // a negative term is summed before the clamp
  const V3 c = light_vertex(s, {0, 0, -1}, kUp);
  EXPECT_FLOAT_EQ(c.x, 1.0f);
  EXPECT_NEAR(c.y, 0.3f, 1e-6);
  EXPECT_FLOAT_EQ(c.z, 0.8f);
}

TEST(Tnl, ZeroNormal) {
  TnlState s = one_light(LightKind::Directional);
  s.lights[0].direction = {0, 0, -1};
  s.ambient = {0.25f, 0.25f, 0.25f};
  s.global_ambient = {1, 1, 1};
  const ClipVertex v = transform_and_light(s, {{0, 0, -1}, {0, 0, 0}});
  EXPECT_FLOAT_EQ(v.a[kR], 0.25f);
  const ClipVertex n = transform_and_light(s, {{0, 0, -1}, {NAN, 0, 1}});
  EXPECT_FLOAT_EQ(n.a[kR], 0.25f);
}

TEST(Tnl, AttenuationDividesTheLight) {
  TnlState s = one_light(LightKind::Point);
  s.lights[0].position = {0, 0, 0};
  s.lights[0].att0 = 1;
  s.lights[0].att1 = 0.5f;
  s.lights[0].att2 = 0.25f;
  const V3 c = light_vertex(s, {0, 0, -2}, kUp);  // d = 2: Atten = 1 + 1 + 1 = 3
  EXPECT_NEAR(c.x, 1.0f / 3.0f, 1e-6);
}

TEST(Tnl, AttenuationZeroOrNegativeGivesNoLight) {
  TnlState s = one_light(LightKind::Point);
  s.lights[0].position = {0, 0, 0};
  s.lights[0].att0 = 0;
  EXPECT_EQ(light_vertex(s, {0, 0, -2}, kUp).x, 0.0f);
  s.lights[0].att0 = -1;
  EXPECT_EQ(light_vertex(s, {0, 0, -2}, kUp).x, 0.0f);
}

TEST(Tnl, Range) {
  TnlState s = one_light(LightKind::Point);
  s.lights[0].position = {0, 0, 0};
  s.lights[0].range = 1.5f;
  EXPECT_EQ(light_vertex(s, {0, 0, -2}, kUp).x, 0.0f);
  EXPECT_GT(light_vertex(s, {0, 0, -1}, kUp).x, 0.99f);
}

TEST(Tnl, SpotPointsTheWayItsDirectionSays) {
  TnlState s = one_light(LightKind::Spot);
  s.lights[0].position = {0, 0, 0};
  s.lights[0].falloff = 1;
  s.lights[0].direction = {0, 0, -1};  // aimed at the surface at z = -2
  EXPECT_NEAR(light_vertex(s, {0, 0, -2}, kUp).x, 1.0f, 1e-6);
  s.lights[0].direction = {0, 0, 1};  // aimed away
  EXPECT_EQ(light_vertex(s, {0, 0, -2}, kUp).x, 0.0f);
  s.lights[0].direction = {0, 0, 0};  // no direction: no light
  EXPECT_EQ(light_vertex(s, {0, 0, -2}, kUp).x, 0.0f);
}

TEST(Tnl, SpotFalloffShapesTheCone) {
  TnlState s = one_light(LightKind::Spot);
  s.lights[0].position = {0, 0, 0};
  s.lights[0].direction = {0, 0, -1};
  s.lights[0].falloff = 4;
  // Surface point off axis: cos(alpha) = 2 / sqrt(5); diffuse n.L is the same cosine.
  const V3 c = light_vertex(s, {1, 0, -2}, kUp);
  const double cosa = 2.0 / std::sqrt(5.0);
  EXPECT_NEAR(c.x, std::pow(cosa, 4) * cosa, 1e-5);
}

TEST(Tnl, NegativeExponent) {
  TnlState s = one_light(LightKind::Directional);
  s.lights[0].direction = {0, 0, -1};
  s.diffuse = {0, 0, 0};
  s.specular = {1, 1, 1};
  s.lights[0].specular = {1, 1, 1};
  s.shininess = -3;  // taken as 0: max(n.H, 0)^0 = 1
  EXPECT_FLOAT_EQ(light_vertex(s, {0, 0, -1}, kUp).x, 1.0f);
}

TEST(Tnl, BlinnSpecularAndTheNdotLSwitch) {
  TnlState s = one_light(LightKind::Directional);
  s.diffuse = {0, 0, 0};
  s.specular = {1, 1, 1};
  s.lights[0].specular = {1, 1, 1};
  s.shininess = 8;
  s.local_viewer = false;  // V = (0, 0, 1)
  const float a = 0.5f;
  s.lights[0].direction = {-std::sin(a), 0, -std::cos(a)};
  // H halfway between L and V: n.H = cos(a / 2).
  EXPECT_NEAR(light_vertex(s, {0, 0, -1}, kUp).x, std::pow(std::cos(a / 2), 8), 1e-5);
  // Light grazing from behind (n.L = -0.6) while n.H > 0: GL drops specular, the lecture's
  // formula keeps it: H = normalize(0.8, 0, 0.4), n.H = 1/sqrt(5).
  s.lights[0].direction = {-0.8f, 0, 0.6f};
  EXPECT_EQ(light_vertex(s, {0, 0, -1}, kUp).x, 0.0f);
  s.spec_needs_ndotl = false;
  EXPECT_NEAR(light_vertex(s, {0, 0, -1}, kUp).x, std::pow(1 / std::sqrt(5.0), 8), 1e-7);
}

TEST(Tnl, LightAtVertex) {
  TnlState s = one_light(LightKind::Point);
  s.lights[0].position = {0, 0, -1};
  s.emissive = {0.125f, 0, 0};
  EXPECT_FLOAT_EQ(light_vertex(s, {0, 0, -1}, kUp).x, 0.125f);  // L = 0: no diffuse
}

TEST(Tnl, NanColour) {
  TnlState s = one_light(LightKind::Directional);
  s.lights[0].direction = {0, 0, -1};
  s.lights[0].diffuse = {NAN, INFINITY, 1};
  const V3 c = light_vertex(s, {0, 0, -1}, kUp);
  EXPECT_EQ(c.x, 0.0f);
  EXPECT_EQ(c.y, 1.0f);
  EXPECT_FLOAT_EQ(c.z, 1.0f);
}

TEST(Tnl, TransformAppliesModelviewThenProjection) {
  TnlState s;
  s.lighting = false;
  s.modelview.m[3] = 2;   // translate x by 2 (row-major: row 0, column 3)
  s.projection.m[15] = 0;
  s.projection.m[14] = -1;  // w = -z
  const ClipVertex v = transform_and_light(s, {{1, 0, -4}, {0, 0, 1}});
  EXPECT_FLOAT_EQ(v.a[kX], 3.0f);
  EXPECT_FLOAT_EQ(v.a[kW], 4.0f);
}

TEST(Tnl, FogAmounts) {
  TnlState s;
  s.fog = FogKind::Linear;
  s.fog_start = 2;
  s.fog_end = 6;
  EXPECT_FLOAT_EQ(fog_amount(s, 4), 0.5f);
  EXPECT_FLOAT_EQ(fog_amount(s, 1), 0.0f);
  EXPECT_FLOAT_EQ(fog_amount(s, 9), 1.0f);
  s.fog_end = 2;  // start == end: a step
  EXPECT_EQ(fog_amount(s, 1.99f), 0.0f);
  EXPECT_EQ(fog_amount(s, 2.0f), 1.0f);
  s.fog = FogKind::Exp;
  s.fog_density = 0.5f;
  EXPECT_NEAR(fog_amount(s, 2), 1 - std::exp(-1.0), 1e-6);
  s.fog = FogKind::Exp2;
  EXPECT_NEAR(fog_amount(s, 2), 1 - std::exp(-1.0), 1e-6);
  s.fog_density = 1e6f;
  EXPECT_EQ(fog_amount(s, 2), 1.0f);
  EXPECT_EQ(fog_amount(s, NAN), 0.0f);
}
