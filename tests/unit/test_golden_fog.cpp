#include <algorithm>
// Fog in the golden model: the amount at known distances for linear, exp and exp2, the step and
// the falling ramp, per vertex and per pixel, eye |z| and radial, and the blend's arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/golden/fog.h"
#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;
using rg1::scene::FogMode;

// The contract's blend: the fog amount on a 0..256 scale, (C (256 - f9) + F f9 + 128) >> 8.
int blend9(int c8, int fog8, int f9) { return (c8 * (256 - f9) + fog8 * f9 + 128) >> 8; }

// The fog amount as the contract quantises it: per vertex round(f * 65536) then the plane's
// output rounding (a constant plane here), per pixel round(f * 256).
int f9_vertex(double f) {
  const int64_t q = static_cast<int64_t>(std::floor(f * 65536.0 + 0.5));
  return static_cast<int>((q * 65536 + (int64_t{1} << 23)) >> 24);
}
int f9_pixel(double f) { return static_cast<int>(std::floor(f * 256.0 + 0.5)); }

// A white plane at eye distance `d` everywhere (orthographic, eye at z = 10), fog colour
// (0, 0.5, 1).
Scene fog_plane(double d, FogMode mode) {
  Scene s = ortho_scene(8, 8);
  s.fog.mode = mode;
  s.fog.color = {0.0, 0.5, 1.0};
  add(s, quad(-10, -10, 10, 10, 10.0 - d), unlit_material(glm::dvec3(1.0)));
  return s;
}

glm::ivec3 fogged(double f, bool per_pixel) {
  const int f9 = per_pixel ? f9_pixel(f) : f9_vertex(f);
  return {blend9(255, 0, f9), blend9(255, 128, f9), blend9(255, 255, f9)};
}

TEST(Golden, FogLinearAtKnownDepths) {
  Scene s = fog_plane(10.0, FogMode::Linear);
  s.fog.start = 6.0;
  s.fog.end = 14.0;
  // f = (10 - 6) / 8 = 1/2: f9 = 128, so R = (255 * 128 + 128) >> 8 = 128, G with the fog's
  // 128 (0.5 * 255 rounds up) = (255 * 128 + 128 * 128 + 128) >> 8 = 192, B 255.
  for (bool per_pixel : {false, true}) {
    Options o;
    o.fog_per_pixel = per_pixel;
    EXPECT_EQ(px(draw(s, o), 2, 2), glm::ivec3(128, 192, 255)) << per_pixel;
  }
  // Ideal: (1 - f) C + f F in double, rounded once: 0.5, 0.75, 1.
  EXPECT_EQ(px(draw(s, ideal(1)), 2, 2), glm::ivec3(128, 191, 255));

  const struct { double start, end, f; } ramps[] = {
      {8.0, 16.0, 0.25}, {10.0, 20.0, 0.0}, {0.0, 10.0, 1.0}, {12.0, 20.0, 0.0}, {0.0, 5.0, 1.0}};
  for (const auto& ramp : ramps) {
    s.fog.start = ramp.start;
    s.fog.end = ramp.end;
    EXPECT_EQ(rg1::golden::fog_amount(rg1::golden::prepare_fog(s), 10.0), ramp.f);
    EXPECT_EQ(px(draw(s), 2, 2), fogged(ramp.f, false)) << ramp.start << " " << ramp.end;
  }
}

TEST(Golden, FogExpAndExp2AtKnownDepths) {
  for (FogMode mode : {FogMode::Exp, FogMode::Exp2}) {
    Scene s = fog_plane(10.0, mode);
    s.fog.density = 0.05;
    const double want = mode == FogMode::Exp ? 1.0 - std::exp(-0.5) : 1.0 - std::exp(-0.25);
    EXPECT_NEAR(rg1::golden::fog_amount(rg1::golden::prepare_fog(s), 10.0), want, 1e-16);
    EXPECT_EQ(px(draw(s), 2, 2), fogged(want, false));
    Options o;
    o.fog_per_pixel = true;
    EXPECT_EQ(px(draw(s, o), 2, 2), fogged(want, true));
  }
  // The literal values, so the helpers above cannot carry a shared mistake: exp f = 0.39347 ->
  // 25786 / 256 -> f9 = 101, R = (255 * 155 + 128) >> 8 = 154, G = (39525 + 128 * 101 + 128) >> 8
  // = 205.
  Scene s = fog_plane(10.0, FogMode::Exp);
  s.fog.density = 0.05;
  EXPECT_EQ(px(draw(s), 2, 2), glm::ivec3(154, 205, 255));
}

TEST(Golden, FogStepWhenStartEqualsEnd) {
  for (double d : {9.5, 10.0, 10.5}) {
    Scene s = fog_plane(d, FogMode::Linear);
    s.fog.start = s.fog.end = 10.0;
    const glm::ivec3 want = d >= 10.0 ? glm::ivec3(0, 128, 255) : glm::ivec3(255, 255, 255);
    EXPECT_EQ(px(draw(s), 2, 2), want) << d;
    Options o;
    o.fog_per_pixel = true;
    EXPECT_EQ(px(draw(s, o), 2, 2), want) << d;
  }
}

TEST(Golden, FogStartAfterEndIsAFallingRamp) {
  // Taken literally, clamp((d - 14) / (6 - 14), 0, 1): fog near the eye, clear far away.
  const struct { double d, f; } rows[] = {{10.0, 0.5}, {5.0, 1.0}, {6.0, 1.0}, {14.0, 0.0}, {15.0, 0.0}, {12.0, 0.25}};
  for (const auto& row : rows) {
    Scene s = fog_plane(row.d, FogMode::Linear);
    s.fog.start = 14.0;
    s.fog.end = 6.0;
    EXPECT_EQ(rg1::golden::fog_amount(rg1::golden::prepare_fog(s), row.d), row.f) << row.d;
    EXPECT_EQ(px(draw(s), 2, 2), fogged(row.f, false)) << row.d;
  }
}

TEST(Golden, FogRadialAndEyeZPerPixel) {
  // Perspective, 90 degree field of view, eye at z = 5 over the plane z = 0: the ray through
  // NDC (xn, yn) meets the plane at (5 xn, 5 yn, 0), where |z| = 5 and the radial distance is
  // 5 sqrt(1 + xn^2 + yn^2). Linear fog over 0..20 makes f = d / 20.
  const int W = 33, H = 33;
  for (bool radial : {false, true}) {
    Scene s = persp_scene(W, H, 5.0, 90.0);
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0;
    s.fog.end = 20.0;
    s.fog.color = glm::dvec3(0.0);
    s.fog.radial = radial;
    s.fog.per_pixel = true;
    add(s, quad(-40, -40, 40, 40), unlit_material(glm::dvec3(1.0)));
    Options o = ideal(1);
    o.aa = rg1::scene::AAMode::None;
    const auto r = draw(s, o);
    const auto spec = draw(s);
    for (int y : {0, 5, 16, 30}) {
      for (int x : {0, 7, 16, 32}) {
        const double xn = 2.0 * (x + 0.5) / W - 1.0, yn = 1.0 - 2.0 * (y + 0.5) / H;
        const double d = radial ? 5.0 * std::sqrt(1.0 + xn * xn + yn * yn) : 5.0;
        const double f = d / 20.0;
        EXPECT_EQ(px(r, x, y).x, round8(1.0 - f)) << radial << " " << x << "," << y;
        // Spec: f9 = round(f * 256), then the blend; snapping moves the surface point by well
        // under a pixel, which can move f9 by one step at most. The spec mode interpolates the
        // vertices' distances: for |z| that is exact, for radial it is the corners' common
        // distance sqrt(40^2 + 40^2 + 5^2), fully fogged.
        const double f_spec = radial ? std::min(1.0, std::sqrt(40.0 * 40.0 * 2 + 25.0) / 20.0) : f;
        EXPECT_NEAR(px(spec, x, y).x, blend9(255, 0, f9_pixel(f_spec)), 1) << radial << " " << x << "," << y;
      }
    }
    if (radial) {
      EXPECT_LT(px(r, 0, 0).x + 20, px(r, 16, 16).x);
    } else {
      EXPECT_EQ(px(r, 0, 0).x, px(r, 16, 16).x);
    }
  }
}

TEST(Golden, FogBlendRoundsToNearest) {
  // White under half fog (f9 = 128) of colour 78: (255 * 128 + 78 * 128 + 128) >> 8 = 167
  // (166.5 rounds up); a truncating blend would give 166.
  Scene s = fog_plane(10.0, FogMode::Linear);
  s.fog.start = 6.0;
  s.fog.end = 14.0;
  s.fog.color = {78.0 / 255.0, 0.0, 0.0};
  EXPECT_EQ(px(draw(s), 2, 2).x, 167);
  EXPECT_EQ(blend9(255, 78, 128), 167);
  // The ends are exact: f9 = 0 keeps the colour, f9 = 256 is the fog colour.
  EXPECT_EQ(blend9(201, 78, 0), 201);
  EXPECT_EQ(blend9(201, 78, 256), 78);
}

TEST(Golden, FogOffLeavesTheColour) {
  Scene s = fog_plane(10.0, FogMode::Off);
  s.fog.start = s.fog.end = 0.0;
  EXPECT_EQ(px(draw(s), 2, 2), glm::ivec3(255, 255, 255));
}

}  // namespace
