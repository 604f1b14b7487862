// HugeTriangles: triangles whose vertices lie 10^3 to 10^12 units away, seen from random eyes,
// through driver and chip (functional) against the golden spec mode, judged by the contract's
// bound. The cases are built so that the triangle matters: each lies in a random plane through a
// random point in front of the eye and usually covers it, so near, far and the guard band all
// cut it. RG1_HUGE_TRIANGLES sets the count (default 10 000, about 5 CPU seconds in a release
// build; scripts/test.sh --sanitize runs 300 under ASan), RG1_HUGE_SEED the seed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

using namespace rg1;

namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

struct Case {
  std::string text;  // the scene, so a failure can be replayed with `rg1 render`
};

std::string vec(double x, double y, double z) {
  std::ostringstream o;
  o.precision(17);
  o << "[" << x << ", " << y << ", " << z << "]";
  return o.str();
}

// A unit vector uniformly on the sphere.
void random_dir(std::mt19937_64& rng, double d[3]) {
  std::normal_distribution<double> n(0.0, 1.0);
  double len = 0;
  do {
    for (int k = 0; k < 3; ++k) d[k] = n(rng);
    len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  } while (len < 1e-6);
  for (int k = 0; k < 3; ++k) d[k] /= len;
}

Case make_case(std::mt19937_64& rng, double log10_min, double log10_max) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double eye[3] = {40 * u(rng) - 20, 40 * u(rng) - 20, 40 * u(rng) - 20};
  double look[3];
  random_dir(rng, look);
  const double fov = 20 + 100 * u(rng);
  const double near = std::pow(10.0, -2 + 2 * u(rng));       // 0.01 .. 1
  const double far = near * std::pow(10.0, 1 + 4 * u(rng));  // 10 .. 10^5 times near
  // A point in front of the eye between near and far, roughly inside the view cone.
  const double dist = near + (std::min(far, 1e3) - near) * u(rng) * u(rng);
  double jitter[3];
  random_dir(rng, jitter);
  const double spread = std::tan(fov * M_PI / 360.0) * 0.8 * u(rng);
  double centre[3];
  for (int k = 0; k < 3; ++k) centre[k] = eye[k] + dist * (look[k] + spread * jitter[k]);
  // The triangle's plane through the centre, with two in-plane axes.
  double n[3], a[3], b[3];
  random_dir(rng, n);
  double t[3];
  random_dir(rng, t);
  a[0] = n[1] * t[2] - n[2] * t[1];
  a[1] = n[2] * t[0] - n[0] * t[2];
  a[2] = n[0] * t[1] - n[1] * t[0];
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (double& c : a) c /= la;
  b[0] = n[1] * a[2] - n[2] * a[1];
  b[1] = n[2] * a[0] - n[0] * a[2];
  b[2] = n[0] * a[1] - n[1] * a[0];
  // Three vertices at huge radii, at angles that mostly (not always) surround the centre.
  std::string pos;
  const double theta0 = 2 * M_PI * u(rng);
  for (int v = 0; v < 3; ++v) {
    const double radius = std::pow(10.0, log10_min + (log10_max - log10_min) * u(rng));
    const double theta = theta0 + v * (2 * M_PI / 3) + (u(rng) - 0.5) * 1.6;
    double p[3];
    for (int k = 0; k < 3; ++k) {
      // Rounded to binary32, as the driver will: the golden then sees the same positions.
      p[k] = static_cast<float>(centre[k] + radius * (std::cos(theta) * a[k] + std::sin(theta) * b[k]));
    }
    pos += (v ? ", " : "") + vec(p[0], p[1], p[2]);
  }
  std::ostringstream s;
  s.precision(17);
  s << R"({ "viewport": {"width": 64, "height": 48},
  "camera": {"eye": )" << vec(eye[0], eye[1], eye[2]) << R"(, "target": )"
    << vec(eye[0] + look[0], eye[1] + look[1], eye[2] + look[2]) << R"(, "fov_y_deg": )" << fov
    << R"(, "near": )" << near << R"(, "far": )" << far << R"(},
  "global_ambient": [0.3, 0.3, 0.3],
  "lights": [{"type": "directional", "direction": [-0.3, -0.8, -0.5]}],
  "state": {"cull": "none", "clear_color": [0, 0, 0]},
  "objects": [{"mesh": {"positions": [)" << pos << R"(], "indices": [0, 1, 2]},
    "material": {"ambient": [0.9, 0.6, 0.2], "diffuse": [0.9, 0.6, 0.2]}}] })";
  return {s.str()};
}

struct Tally {
  int cases = 0, drawn = 0, failed = 0, clipped = 0;
};

Tally run(int count, uint64_t seed, double log10_min, double log10_max, std::string* first_failure) {
  std::mt19937_64 rng(seed);
  Tally t;
  for (int i = 0; i < count; ++i) {
    const Case c = make_case(rng, log10_min, log10_max);
    const scene::Scene s = scene::parse_scene(c.text, "huge.json", "");
    const render::RenderResult chip = render::render_scene(s, {});
    const golden::Result g = golden::render(s, golden::Options{});
    const render::Accuracy a = render::judge(chip.frames.back(), g, false);
    ++t.cases;
    t.drawn += g.counts.pixels_drawn > 0 ? 1 : 0;
    t.clipped += g.counts.clipped > 0 ? 1 : 0;
    if (!a.within_bound) {
      if (t.failed == 0 && first_failure) *first_failure = "case " + std::to_string(i) + ": " + a.verdict + "\n" + c.text;
      ++t.failed;
    }
  }
  return t;
}

}  // namespace

TEST(HugeTriangles, TheIssueCaseFromAnObliqueEyeCoversTheScreen) {
  // docs/stability.md: the +-1e7 triangle seen from (0, 3, 5); near-plane points used to come
  // out with w = 0 and the far line at window y 240 instead of 916.
  for (const char* eye : {"[0, 3, 5]", "[0, 0, 5]", "[4, -3, 5]", "[0, 3, 0.2]"}) {
    // 640x480 as reported for the first eye; the others at 320x240 to keep the test quick.
    const bool first = std::string(eye) == "[0, 3, 5]";
    const int width = first ? 640 : 320, height = first ? 480 : 240;
    const std::string text = std::string(R"({ "viewport": {"width": )") + std::to_string(width) + R"(, "height": )" +
                             std::to_string(height) + R"(},
      "camera": {"eye": )" + eye + R"(, "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.1, "far": 100},
      "state": {"cull": "none"},
      "objects": [{"mesh": {"positions": [[-1e7, -1e7, 0], [1e7, -1e7, 0], [0, 1e7, 0]], "indices": [0, 1, 2]}}] })";
    const scene::Scene s = scene::parse_scene(text, "huge.json", "");
    const render::RenderResult chip = render::render_scene(s, {});
    const golden::Result g = golden::render(s, golden::Options{});
    // Seen from 5 units the plane fills the view and its far line (eye depth 100) lies below it.
    if (std::string(eye) == "[0, 3, 5]" || std::string(eye) == "[0, 0, 5]") {
      EXPECT_EQ(g.counts.pixels_drawn, width * height) << eye;
    }
    EXPECT_EQ(chip.counters.at("tri_clip_rejected"), 0u) << eye;
    EXPECT_EQ(chip.counters.at("samples_written"), static_cast<uint64_t>(g.counts.pixels_drawn)) << eye;
    const render::Accuracy a = render::judge(chip.frames.back(), g, false);
    EXPECT_TRUE(a.within_bound) << eye << ": " << a.verdict;
  }
}

TEST(HugeTriangles, TiltedVariantsFrom3e6To1e12) {
  // The issue's tilted and oblique variants: the same triangle rotated, at growing scale.
  for (double scale : {3e6, 1e8, 1e10, 1e12}) {
    for (const char* rot : {"[30, 0, 0]", "[0, 40, 10]", "[-60, 20, 5]"}) {
      std::ostringstream t;
      t.precision(17);
      t << R"({ "viewport": {"width": 160, "height": 120},
        "camera": {"eye": [0, 3, 5], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.1, "far": 100},
        "state": {"cull": "none"},
        "objects": [{"mesh": {"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "indices": [0, 1, 2]},
          "transform": {"rotate_deg": )" << rot << R"(, "scale": )" << scale << "}}] }";
      const scene::Scene s = scene::parse_scene(t.str(), "tilted.json", "");
      const render::RenderResult chip = render::render_scene(s, {});
      const golden::Result g = golden::render(s, golden::Options{});
      const render::Accuracy a = render::judge(chip.frames.back(), g, false);
      EXPECT_TRUE(a.within_bound) << scale << " " << rot << ": " << a.verdict;
    }
  }
}

TEST(HugeTriangles, RandomFromRandomEyesMatchGolden) {
  const int count = env_int("RG1_HUGE_TRIANGLES", 10000);
  const uint64_t seed = static_cast<uint64_t>(env_int("RG1_HUGE_SEED", 12));
  const int log10_max = env_int("RG1_HUGE_LOG10_MAX", 12);
  std::string failure;
  const Tally t = run(count, seed, 3.0, log10_max, &failure);
  std::printf("[ HugeTriangles ] %d cases (seed %llu, radii 1e3..1e%d): %d drawn, %d clipped, %d out of bound\n",
              t.cases, static_cast<unsigned long long>(seed), log10_max, t.drawn, t.clipped, t.failed);
  EXPECT_EQ(t.failed, 0) << failure;
  // Built to be seen; beyond radii of ~1e8 the binary32 vertices no longer keep the plane through
  // the chosen point, so fewer are (39 % at 1e38, 81 % at 1e12).
  EXPECT_GT(t.drawn, count / 4);
}
