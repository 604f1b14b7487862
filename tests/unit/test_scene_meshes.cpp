// The built-in meshes are closed (where they should be), wound counter-clockwise from outside,
// with outward normals; the normal generator weights by area and zeroes degenerate vertices.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "sim/scene/meshes.h"

using namespace rg1::scene;

namespace {

const double kPi = std::acos(-1.0);

glm::dvec3 face_normal(const Mesh& m, size_t t) {
  const glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                   c = m.positions[m.indices[t + 2]];
  return glm::cross(b - a, c - a);
}

double signed_volume(const Mesh& m) {
  double v = 0.0;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    v += glm::dot(m.positions[m.indices[t]],
                  glm::cross(m.positions[m.indices[t + 1]], m.positions[m.indices[t + 2]]));
  return v / 6.0;
}

// Closed and consistently oriented: every directed edge appears once and its reverse once.
// Vertices are matched by position, since the cube repeats corners for its flat normals.
void expect_closed_and_consistent(const Mesh& m) {
  std::map<std::array<double, 3>, int> id;
  auto key = [&](uint32_t i) {
    const glm::dvec3 p = m.positions[i];
    return id.emplace(std::array<double, 3>{p.x, p.y, p.z}, static_cast<int>(id.size())).first->second;
  };
  std::map<std::pair<int, int>, int> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k)
      ++edges[{key(m.indices[t + static_cast<size_t>(k)]), key(m.indices[t + static_cast<size_t>((k + 1) % 3)])}];
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "->" << e.second << " used " << n << " times";
    const auto rev = edges.find({e.second, e.first});
    EXPECT_TRUE(rev != edges.end() && rev->second == 1) << "edge " << e.first << "->" << e.second << " has no twin";
  }
}

// Counter-clockwise from outside: for a mesh around the origin, each triangle's geometric normal
// points away from the centre and agrees with the normals of its vertices.
void expect_ccw_outward(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 f = face_normal(m, t);
    ASSERT_GT(glm::length(f), 0.0) << "degenerate triangle " << t / 3;
    const glm::dvec3 centroid =
        (m.positions[m.indices[t]] + m.positions[m.indices[t + 1]] + m.positions[m.indices[t + 2]]) / 3.0;
    EXPECT_GT(glm::dot(f, centroid), 0.0) << "triangle " << t / 3 << " faces inwards";
    for (size_t k = 0; k < 3; ++k)
      EXPECT_GT(glm::dot(f, m.normals[m.indices[t + k]]), 0.0) << "triangle " << t / 3 << " corner " << k;
  }
}

}  // namespace

TEST(SceneMeshes, CubeShape) {
  const Mesh m = make_cube();
  EXPECT_EQ(m.name, "cube");
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.indices.size(), 36u);
  std::map<std::array<double, 3>, int> per_normal;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::dvec3 p = m.positions[i], n = m.normals[i];
    EXPECT_EQ(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 0.5);
    EXPECT_EQ(std::abs(p.x), 0.5);  // side 1: every coordinate is +-0.5
    EXPECT_EQ(std::abs(p.y), 0.5);
    EXPECT_EQ(std::abs(p.z), 0.5);
    EXPECT_EQ(glm::length(n), 1.0);
    EXPECT_EQ(glm::dot(p, n), 0.5) << "vertex " << i << " is not on the face its normal names";
    ++per_normal[{n.x, n.y, n.z}];
  }
  EXPECT_EQ(per_normal.size(), 6u);
  for (const auto& [n, count] : per_normal) EXPECT_EQ(count, 4);
  EXPECT_DOUBLE_EQ(signed_volume(m), 1.0);
}

TEST(SceneMeshes, CubeWindingAndNormals) {
  const Mesh m = make_cube();
  expect_ccw_outward(m);
  expect_closed_and_consistent(m);
  // Flat shading needs the face normal exactly: each triangle's corners share it.
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 f = glm::normalize(face_normal(m, t));
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(m.normals[m.indices[t + k]], f);
  }
}

TEST(SceneMeshes, SphereShape) {
  for (auto [seg, rings] : {std::pair{32, 16}, std::pair{3, 2}, std::pair{7, 5}}) {
    SCOPED_TRACE(std::to_string(seg) + "x" + std::to_string(rings));
    const Mesh m = make_sphere(seg, rings);
    EXPECT_EQ(m.name, "sphere");
    EXPECT_EQ(m.positions.size(), static_cast<size_t>(2 + (rings - 1) * seg));
    EXPECT_EQ(m.indices.size(), static_cast<size_t>(3 * 2 * seg * (rings - 1)));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      EXPECT_NEAR(glm::length(m.positions[i]), 1.0, 1e-15);  // radius 1
      EXPECT_EQ(m.normals[i], m.positions[i]);               // smooth: the normal is the radius
    }
    for (uint32_t i : m.indices) EXPECT_LT(i, m.positions.size());
  }
}

TEST(SceneMeshes, SphereWindingAndNormals) {
  for (auto [seg, rings] : {std::pair{32, 16}, std::pair{3, 2}, std::pair{6, 3}}) {
    SCOPED_TRACE(std::to_string(seg) + "x" + std::to_string(rings));
    const Mesh m = make_sphere(seg, rings);
    expect_ccw_outward(m);
    expect_closed_and_consistent(m);
    EXPECT_GT(signed_volume(m), 0.0);
  }
  // Fine tessellation approaches the ball's volume from below (an inscribed polyhedron).
  const double v = signed_volume(make_sphere(64, 32));
  EXPECT_LT(v, 4.0 / 3.0 * kPi);
  EXPECT_GT(v, 0.98 * 4.0 / 3.0 * kPi);
}

TEST(SceneMeshes, SphereFacesTheDefaultCamera) {
  // The vertex straight in front of a camera on +z is on the sphere's +z side at the equator.
  const Mesh m = make_sphere(8, 4);
  bool found = false;
  for (const glm::dvec3& p : m.positions) found = found || glm::length(p - glm::dvec3(0, 0, 1)) < 1e-15;
  EXPECT_TRUE(found);
}

TEST(SceneMeshes, PlaneShape) {
  for (int n : {1, 4}) {
    SCOPED_TRACE(n);
    const Mesh m = make_plane(n);
    EXPECT_EQ(m.name, "plane");
    EXPECT_EQ(m.positions.size(), static_cast<size_t>((n + 1) * (n + 1)));
    EXPECT_EQ(m.indices.size(), static_cast<size_t>(6 * n * n));
    double area = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::dvec3 f = face_normal(m, t);
      // CCW seen from above: the geometric normal is +y.
      EXPECT_EQ(f.x, 0.0);
      EXPECT_GT(f.y, 0.0);
      EXPECT_EQ(f.z, 0.0);
      area += 0.5 * glm::length(f);
    }
    EXPECT_DOUBLE_EQ(area, 1.0);
    glm::dvec3 lo(1e9), hi(-1e9);
    for (size_t i = 0; i < m.positions.size(); ++i) {
      EXPECT_EQ(m.normals[i], glm::dvec3(0, 1, 0));
      lo = glm::min(lo, m.positions[i]);
      hi = glm::max(hi, m.positions[i]);
    }
    EXPECT_EQ(lo, glm::dvec3(-0.5, 0.0, -0.5));
    EXPECT_EQ(hi, glm::dvec3(0.5, 0.0, 0.5));
  }
}

TEST(SceneMeshes, SmoothNormalsAreAreaWeighted) {
  // Vertex 0 is shared by a triangle of area 2 facing +z and one of area 0.5 facing +y; an
  // unweighted or angle-weighted average would give (0, 1, 1) / sqrt(2).
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0}};
  const std::vector<glm::dvec3> n = compute_smooth_normals(p, {0, 1, 2, 0, 3, 4});
  ASSERT_EQ(n.size(), 5u);
  EXPECT_NEAR(glm::length(n[0] - glm::dvec3(0, 1, 4) / std::sqrt(17.0)), 0.0, 1e-15);
  EXPECT_EQ(n[1], glm::dvec3(0, 0, 1));
  EXPECT_EQ(n[3], glm::dvec3(0, 1, 0));
}

TEST(SceneMeshes, SmoothNormalsOfDegenerateVerticesAreZero) {
  const double nan = std::nan("");
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0},  // collinear
                                     {0, 0, 0}, {nan, 0, 0}, {0, 1, 0},  // NaN
                                     {7, 7, 7}};                          // unused
  const std::vector<glm::dvec3> n = compute_smooth_normals(p, {0, 1, 2, 3, 4, 5});
  for (size_t i = 0; i < n.size(); ++i) EXPECT_EQ(n[i], glm::dvec3(0.0)) << i;
}

TEST(SceneMeshes, SmoothNormalsSurviveExtremeScales) {
  // The face vectors are about 1e300 and 1e-300 here: finite, but their squared length is not.
  for (double s : {1e150, 1e-150}) {
    const std::vector<glm::dvec3> p = {{0, 0, 0}, {s, 0, 0}, {0, s, 0}};
    const std::vector<glm::dvec3> n = compute_smooth_normals(p, {0, 1, 2});
    for (const glm::dvec3& v : n) EXPECT_EQ(v, glm::dvec3(0, 0, 1)) << s;
  }
}

TEST(SceneMeshes, SmoothNormalsOfBuiltinsMatchTheirOwn) {
  // The sphere's generated normals are exact; recomputing them from the triangles must agree
  // closely, which ties the winding to the normal generator used for OBJ and inline meshes.
  const Mesh m = make_sphere(48, 24);
  const std::vector<glm::dvec3> n = compute_smooth_normals(m.positions, m.indices);
  for (size_t i = 0; i < n.size(); ++i) EXPECT_GT(glm::dot(n[i], m.normals[i]), 0.999) << i;
}
