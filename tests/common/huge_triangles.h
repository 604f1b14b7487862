// The huge-triangle cases of docs/stability.md, shared by every fidelity's tests: the seeded
// random generator (triangles whose vertices lie 10^3 to 10^12 units away, seen from random
// eyes) and the issue's directed cases (the +-1e7 triangle from oblique eyes, tilted and scaled).
// Each case is a scene text, so a failure can be replayed with `rg1 render`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace rg1::test::huge {

inline int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

inline std::string vec(double x, double y, double z) {
  std::ostringstream o;
  o.precision(17);
  o << "[" << x << ", " << y << ", " << z << "]";
  return o.str();
}

// A unit vector uniformly on the sphere.
inline void random_dir(std::mt19937_64& rng, double d[3]) {
  std::normal_distribution<double> n(0.0, 1.0);
  double len = 0;
  do {
    for (int k = 0; k < 3; ++k) d[k] = n(rng);
    len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  } while (len < 1e-6);
  for (int k = 0; k < 3; ++k) d[k] /= len;
}

// The next random case of the sequence `rng` draws, 64x48. The cases are built so that the
// triangle matters: each lies in a random plane through a random point in front of the eye and
// usually covers it, so near, far and the guard band all cut it.
inline std::string random_case(std::mt19937_64& rng, double log10_min, double log10_max) {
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
  return s.str();
}

// The random sequence's parameters: RG1_HUGE_SEED (default 12) and RG1_HUGE_LOG10_MAX (radii up
// to 10^that, default 12), the same for every fidelity, so each one runs a prefix of one sequence.
struct RandomSet {
  uint64_t seed = static_cast<uint64_t>(env_int("RG1_HUGE_SEED", 12));
  int log10_max = env_int("RG1_HUGE_LOG10_MAX", 12);
  std::vector<std::string> cases(int count) const {
    std::mt19937_64 rng(seed);
    std::vector<std::string> out;
    out.reserve(static_cast<size_t>(std::max(count, 0)));
    for (int i = 0; i < count; ++i) out.push_back(random_case(rng, 3.0, log10_max));
    return out;
  }
};

// One directed case: the scene and what the golden model is known to do with it.
struct Directed {
  std::string name;
  std::string text;
  bool covers_screen = false;  // seen from 5 units the plane fills the view (every pixel drawn)
};

// The issue's cases: the +-1e7 triangle from four eyes looking at the origin (fov 60, near 0.1,
// far 100), at 640x480 as reported for (0, 3, 5) and 320x240 for the others; the same triangle
// rotated three ways and scaled from 3e6 to 1e12; and the +-1e7 triangle itself rotated and
// scaled 1e5 and 1e12 (1e19 and 1e24 units).
inline std::vector<Directed> directed_cases() {
  std::vector<Directed> out;
  for (const char* eye : {"[0, 3, 5]", "[0, 0, 5]", "[4, -3, 5]", "[0, 3, 0.2]"}) {
    const bool first = std::string(eye) == "[0, 3, 5]";
    const int width = first ? 640 : 320, height = first ? 480 : 240;
    out.push_back({std::string("eye ") + eye,
                   std::string(R"({ "viewport": {"width": )") + std::to_string(width) + R"(, "height": )" +
                       std::to_string(height) + R"(},
      "camera": {"eye": )" + eye + R"(, "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.1, "far": 100},
      "state": {"cull": "none"},
      "objects": [{"mesh": {"positions": [[-1e7, -1e7, 0], [1e7, -1e7, 0], [0, 1e7, 0]], "indices": [0, 1, 2]}}] })",
                   first || std::string(eye) == "[0, 0, 5]"});
  }
  auto rotated = [](const std::string& positions, double scale, const char* rot) {
    std::ostringstream t;
    t.precision(17);
    t << R"({ "viewport": {"width": 160, "height": 120},
        "camera": {"eye": [0, 3, 5], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.1, "far": 100},
        "state": {"cull": "none"},
        "objects": [{"mesh": {"positions": )" << positions << R"(, "indices": [0, 1, 2]},
          "transform": {"rotate_deg": )" << rot << R"(, "scale": )" << scale << "}}] }";
    return t.str();
  };
  for (double scale : {3e6, 1e8, 1e10, 1e12}) {
    for (const char* rot : {"[30, 0, 0]", "[0, 40, 10]", "[-60, 20, 5]"}) {
      std::ostringstream name;
      name << "unit triangle rotated " << rot << " scaled " << scale;
      out.push_back({name.str(), rotated("[[-1, -1, 0], [1, -1, 0], [0, 1, 0]]", scale, rot), false});
    }
  }
  for (const auto& [scale, rot] : {std::pair<double, const char*>{1e5, "[30, 0, 0]"}, {1e12, "[-60, 20, 5]"}}) {
    std::ostringstream name;
    name << "1e7 triangle rotated " << rot << " scaled " << scale;
    out.push_back({name.str(), rotated("[[-1e7, -1e7, 0], [1e7, -1e7, 0], [0, 1e7, 0]]", scale, rot), false});
  }
  return out;
}

}  // namespace rg1::test::huge
