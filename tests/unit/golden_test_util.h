// Helpers for the golden model's tests: scenes built in code, and the scene matrices computed
// here with GLM from their definitions in sim/scene/scene.h, so the tests pin the golden model
// down against closed forms without depending on the scene loader.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "sim/golden/golden.h"
#include "sim/scene/scene.h"

namespace golden_test {

using rg1::scene::Scene;
using rg1::scene::Mesh;
using rg1::scene::Material;
using rg1::scene::Light;
using rg1::scene::LightType;

constexpr double kPi = 3.14159265358979323846;

// Model = translate * rotate_z * rotate_y * rotate_x * scale, the angles advanced by the spin.
inline glm::dmat4 test_model_matrix(const rg1::scene::Transform& t, int frame) {
  if (t.has_matrix) return t.matrix;
  const glm::dvec3 deg = t.rotate_deg + static_cast<double>(frame) * t.spin_deg_per_frame;
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), t.translate);
  m = glm::rotate(m, glm::radians(deg.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(deg.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(deg.x), glm::dvec3(1, 0, 0));
  return glm::scale(m, t.scale);
}

inline glm::dmat4 test_view_matrix(const rg1::scene::Camera& c) {
  return glm::lookAt(c.eye, c.target, c.up);
}

// D3D-style depth: z_clip in [0, w] for eye depth in [near, far]; y up; right-handed.
inline glm::dmat4 test_projection_matrix(const rg1::scene::Camera& c, const rg1::scene::Viewport& v) {
  const double aspect = static_cast<double>(v.width) / static_cast<double>(v.height);
  const double n = c.near_plane, f = c.far_plane;
  glm::dmat4 p(0.0);
  if (c.orthographic) {
    p[0][0] = 2.0 / (c.ortho_height * aspect);
    p[1][1] = 2.0 / c.ortho_height;
    p[2][2] = 1.0 / (n - f);
    p[3][2] = n / (n - f);
    p[3][3] = 1.0;
  } else {
    const double g = 1.0 / std::tan(glm::radians(c.fov_y_deg) / 2.0);
    p[0][0] = g / aspect;
    p[1][1] = g;
    p[2][2] = f / (n - f);
    p[3][2] = n * f / (n - f);
    p[2][3] = -1.0;
  }
  return p;
}

inline rg1::golden::FrameMatrices matrices(const Scene& s, int frame = 0) {
  rg1::golden::FrameMatrices m;
  m.view = test_view_matrix(s.camera);
  m.projection = test_projection_matrix(s.camera, s.viewport);
  for (const auto& o : s.objects) m.model.push_back(test_model_matrix(o.transform, frame));
  return m;
}

inline rg1::golden::Result draw(const Scene& s, const rg1::golden::Options& o = {}, int frame = 0) {
  return rg1::golden::render(s, o, matrices(s, frame));
}

inline rg1::golden::Options ideal(int samples_per_axis = 8) {
  rg1::golden::Options o;
  o.mode = rg1::golden::Mode::Ideal;
  o.ideal_samples_per_axis = samples_per_axis;
  return o;
}

// An orthographic camera on +z looking at the origin whose view volume is exactly the viewport:
// world (x, y, z) lands on window (x + W/2, H/2 - y) at eye depth 10 - z. near 1, far 21, so
// the plane z = 0 has window depth (10 - 1) / 20 = 0.45.
inline Scene ortho_scene(int w, int h) {
  Scene s;
  s.viewport.width = w;
  s.viewport.height = h;
  s.camera.eye = {0.0, 0.0, 10.0};
  s.camera.target = {0.0, 0.0, 0.0};
  s.camera.orthographic = true;
  s.camera.ortho_height = h;
  s.camera.near_plane = 1.0;
  s.camera.far_plane = 21.0;
  s.state.cull = rg1::scene::CullMode::None;
  s.state.color_format = rg1::scene::ColorFormat::RGBA8888;
  return s;
}

// A perspective camera on +z at distance `dist`, looking at the origin.
inline Scene persp_scene(int w, int h, double dist = 5.0, double fov = 60.0) {
  Scene s;
  s.viewport.width = w;
  s.viewport.height = h;
  s.camera.eye = {0.0, 0.0, dist};
  s.camera.target = {0.0, 0.0, 0.0};
  s.camera.fov_y_deg = fov;
  s.camera.near_plane = 0.5;
  s.camera.far_plane = 50.0;
  s.state.cull = rg1::scene::CullMode::None;
  s.state.color_format = rg1::scene::ColorFormat::RGBA8888;
  return s;
}

// The window position of world point p under an ortho_scene of size w x h.
inline glm::dvec2 ortho_window(int w, int h, const glm::dvec3& p) {
  return {p.x + w / 2.0, h / 2.0 - p.y};
}
// The world point (on z) that lands at window position (xw, yw) under an ortho_scene.
inline glm::dvec3 ortho_world(int w, int h, double xw, double yw, double z = 0.0) {
  return {xw - w / 2.0, h / 2.0 - yw, z};
}

inline Mesh triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                     const glm::dvec3& n = {0, 0, 1}) {
  Mesh m;
  m.name = "inline";
  m.positions = {a, b, c};
  m.normals = {n, n, n};
  m.indices = {0, 1, 2};
  return m;
}

// A quad in the plane z, counter-clockwise seen from +z, normal +z.
inline Mesh quad(double x0, double y0, double x1, double y1, double z = 0.0,
                 const glm::dvec3& n = {0, 0, 1}) {
  Mesh m;
  m.name = "inline";
  m.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  m.normals = {n, n, n, n};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A UV sphere with outward normals, counter-clockwise from outside.
inline Mesh sphere(int stacks, int slices, double r = 1.0) {
  Mesh m;
  m.name = "sphere";
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2.0 * kPi * j / slices;
      const glm::dvec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
      m.positions.push_back(r * n);
      m.normals.push_back(n);
    }
  }
  const uint32_t row = static_cast<uint32_t>(slices + 1);
  for (uint32_t i = 0; i < static_cast<uint32_t>(stacks); ++i) {
    for (uint32_t j = 0; j < static_cast<uint32_t>(slices); ++j) {
      const uint32_t a = i * row + j, b = a + row;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

// A material whose colour is `diffuse` with lighting on (as the emissive term, no lights needed)
// or off (as the diffuse colour).
inline Material unlit_material(const glm::dvec3& diffuse) {
  Material m;
  m.emissive = diffuse;
  m.ambient = glm::dvec3(0.0);
  m.diffuse = diffuse;
  m.specular = glm::dvec3(0.0);
  return m;
}

inline void add(Scene& s, const Mesh& mesh, const Material& mat = Material{},
                const rg1::scene::Transform& tr = rg1::scene::Transform{}) {
  s.meshes.push_back(mesh);
  rg1::scene::Object o;
  o.name = mesh.name;
  o.mesh = static_cast<uint32_t>(s.meshes.size() - 1);
  o.material = mat;
  o.transform = tr;
  s.objects.push_back(o);
}

// A grid of (n x n) quads in the plane y = 0 over [-h, h]^2, normal +y, counter-clockwise from
// above.
inline Mesh floor_grid(int n, double h) {
  Mesh m;
  m.name = "floor";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.positions.push_back({-h + 2.0 * h * i / n, 0.0, h - 2.0 * h * j / n});
      m.normals.push_back({0, 1, 0});
    }
  const uint32_t row = static_cast<uint32_t>(n + 1);
  for (uint32_t j = 0; j < static_cast<uint32_t>(n); ++j)
    for (uint32_t i = 0; i < static_cast<uint32_t>(n); ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  return m;
}

// Something like the demo: 640 x 480, a floor, two spheres and a box (about 2,900 triangles),
// a directional, a point and a spot light, linear fog, Gouraud, Z16, RGB565 with dither.
inline Scene demo_like_scene() {
  Scene s;
  s.viewport = {640, 480};
  s.camera.eye = {0.0, 3.0, 8.0};
  s.camera.target = {0.0, 0.5, 0.0};
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 100.0;
  s.state.cull = rg1::scene::CullMode::Back;
  s.state.color_format = rg1::scene::ColorFormat::RGB565;
  s.state.dither = true;
  s.state.clear_color = {0.1, 0.1, 0.2};
  s.fog.mode = rg1::scene::FogMode::Linear;
  s.fog.start = 6.0;
  s.fog.end = 30.0;
  s.fog.color = {0.5, 0.5, 0.6};
  Light sun;
  sun.direction = {-0.3, -1.0, -0.5};
  sun.diffuse = glm::dvec3(0.6);
  sun.specular = glm::dvec3(0.6);
  Light lamp;
  lamp.type = LightType::Point;
  lamp.position = {2.0, 2.5, 2.0};
  lamp.diffuse = {0.8, 0.6, 0.3};
  lamp.att1 = 0.2;
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {-3.0, 5.0, 1.0};
  spot.direction = glm::dvec3(0.0, 0.5, 0.0) - spot.position;
  spot.spot_falloff = 12.0;
  spot.diffuse = {0.3, 0.4, 1.0};
  s.lights = {sun, lamp, spot};
  Material floor_m;
  floor_m.diffuse = {0.6, 0.6, 0.55};
  add(s, floor_grid(20, 10.0), floor_m);
  Material red;
  red.diffuse = {0.8, 0.15, 0.1};
  red.specular = glm::dvec3(0.7);
  red.shininess = 40.0;
  rg1::scene::Transform a;
  a.translate = {-1.2, 1.0, 0.0};
  add(s, sphere(16, 32), red, a);
  Material blue = red;
  blue.diffuse = {0.1, 0.2, 0.8};
  blue.shininess = 8.0;
  rg1::scene::Transform b;
  b.translate = {1.5, 0.7, -1.5};
  b.scale = glm::dvec3(0.7);
  add(s, sphere(16, 32), blue, b);
  // A box from six quads.
  Mesh box;
  box.name = "box";
  const glm::dvec3 nrm[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& n : nrm) {
    const glm::dvec3 u = std::fabs(n.y) > 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 v = glm::cross(n, u);
    const uint32_t base = static_cast<uint32_t>(box.positions.size());
    for (const auto& c : {-u - v, u - v, u + v, -u + v}) {
      box.positions.push_back(0.5 * (n + c));
      box.normals.push_back(n);
    }
    box.indices.insert(box.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  Material green;
  green.diffuse = {0.2, 0.7, 0.25};
  rg1::scene::Transform c;
  c.translate = {0.8, 0.5, 1.8};
  c.rotate_deg = {0, 30, 0};
  add(s, box, green, c);
  return s;
}

inline glm::ivec3 px(const rg1::golden::Result& r, int x, int y) {
  const uint8_t* p = r.image.at(x, y);
  return {p[0], p[1], p[2]};
}

// The contract's two-step rounding of a per-vertex colour: 8.8, then the output rounding.
inline int spec8(double c) {
  const double cl = c < 0 ? 0 : (c > 1 ? 1 : c);
  const int64_t c88 = static_cast<int64_t>(std::floor(cl * 255.0 * 256.0 + 0.5));
  return static_cast<int>((c88 * 65536 + (int64_t{1} << 23)) >> 24);
}

inline int round8(double c) {
  const double cl = c < 0 ? 0 : (c > 1 ? 1 : c);
  return static_cast<int>(std::floor(cl * 255.0 + 0.5));
}

inline int count_pixels(const rg1::golden::Result& r, const std::function<bool(glm::ivec3)>& pred) {
  int n = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) n += pred(px(r, x, y)) ? 1 : 0;
  return n;
}

// Mean absolute difference over all channels, in 8-bit LSBs.
inline double mean_abs_diff(const rg1::Image& a, const rg1::Image& b) {
  double s = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    s += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
    ++n;
  }
  return s / static_cast<double>(n);
}

}  // namespace golden_test
