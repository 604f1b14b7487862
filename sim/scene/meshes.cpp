#include "sim/scene/meshes.h"

#include <algorithm>
#include <cmath>

namespace rg1::scene {

Mesh make_cube() {
  struct Face {
    glm::dvec3 n, u, v;  // u x v == n, which makes the corner order below counter-clockwise
  };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  const double su[4] = {-1, 1, 1, -1};
  const double sv[4] = {-1, -1, 1, 1};
  Mesh m;
  m.name = "cube";
  for (const Face& f : faces) {
    const auto base = static_cast<uint32_t>(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      m.positions.push_back(0.5 * (f.n + su[k] * f.u + sv[k] * f.v));
      m.normals.push_back(f.n);
    }
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + k);
  }
  return m;
}

Mesh make_sphere(int segments, int rings) {
  Mesh m;
  m.name = "sphere";
  const double pi = std::acos(-1.0);
  const auto seg = static_cast<uint32_t>(segments);
  const auto rng = static_cast<uint32_t>(rings);
  // phi = 0 lies on +z, the side a default camera sees, and phi grows towards +x; with that
  // orientation the orders below are counter-clockwise from outside.
  auto point = [&](uint32_t ring, uint32_t s) {
    const double theta = pi * static_cast<double>(ring) / static_cast<double>(rng);
    const double phi = 2.0 * pi * static_cast<double>(s % seg) / static_cast<double>(seg);
    return glm::dvec3(std::sin(theta) * std::sin(phi), std::cos(theta),
                      std::sin(theta) * std::cos(phi));
  };
  m.positions.push_back({0.0, 1.0, 0.0});
  for (uint32_t r = 1; r < rng; ++r)
    for (uint32_t s = 0; s < seg; ++s) m.positions.push_back(point(r, s));
  m.positions.push_back({0.0, -1.0, 0.0});
  m.normals = m.positions;  // radius 1: the position is the unit outward normal

  const uint32_t top = 0;
  const auto bottom = static_cast<uint32_t>(m.positions.size() - 1);
  auto v = [&](uint32_t r, uint32_t s) { return 1 + (r - 1) * seg + s % seg; };
  auto tri = [&](uint32_t a, uint32_t b, uint32_t c) {
    m.indices.push_back(a);
    m.indices.push_back(b);
    m.indices.push_back(c);
  };
  for (uint32_t s = 0; s < seg; ++s) tri(top, v(1, s), v(1, s + 1));
  for (uint32_t r = 1; r + 1 < rng; ++r) {
    for (uint32_t s = 0; s < seg; ++s) {
      tri(v(r, s), v(r + 1, s), v(r + 1, s + 1));
      tri(v(r, s), v(r + 1, s + 1), v(r, s + 1));
    }
  }
  for (uint32_t s = 0; s < seg; ++s) tri(v(rng - 1, s), bottom, v(rng - 1, s + 1));
  return m;
}

Mesh make_plane(int subdivisions) {
  Mesh m;
  m.name = "plane";
  const auto n = static_cast<uint32_t>(subdivisions);
  for (uint32_t j = 0; j <= n; ++j) {
    for (uint32_t i = 0; i <= n; ++i) {
      m.positions.push_back({-0.5 + static_cast<double>(i) / static_cast<double>(n), 0.0,
                             -0.5 + static_cast<double>(j) / static_cast<double>(n)});
      m.normals.push_back({0.0, 1.0, 0.0});
    }
  }
  auto v = [&](uint32_t i, uint32_t j) { return j * (n + 1) + i; };
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      // Seen from +y, going from (i, j) towards +z and then to +x is counter-clockwise.
      for (uint32_t k : {v(i, j), v(i, j + 1), v(i + 1, j), v(i + 1, j), v(i, j + 1),
                         v(i + 1, j + 1)})
        m.indices.push_back(k);
    }
  }
  return m;
}

std::vector<glm::dvec3> compute_smooth_normals(const std::vector<glm::dvec3>& positions,
                                               const std::vector<uint32_t>& indices) {
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    // Twice the triangle's area in length: the area weighting comes for free.
    const glm::dvec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    sum[a] += face;
    sum[b] += face;
    sum[c] += face;
  }
  for (glm::dvec3& n : sum) {
    // Dividing by the largest component first keeps the length from overflowing for huge
    // coordinates (or underflowing for tiny ones).
    const double big = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (!(std::isfinite(big) && big > 0.0)) {
      n = glm::dvec3(0.0);
      continue;
    }
    n /= big;
    n /= glm::length(n);
  }
  return sum;
}

}  // namespace rg1::scene
