// The scene description: what the scene file says, after validation.
//
// Both the chip path (sim/render -> driver -> rtl_model) and the golden model (sim/golden) read
// this and nothing else, so a driver bug shows as a mismatch instead of being reproduced by both.
// All values are double here; each side converts with its own arithmetic (docs/arithmetic.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sim/scene/error.h"

namespace rg1::scene {

// Right-handed world, y up. The camera looks from eye towards target.
struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  bool orthographic = false;
  double fov_y_deg = 60.0;     // perspective: full vertical field of view
  double ortho_height = 2.0;   // orthographic: height of the view volume in world units
  double near_plane = 0.1;     // > 0
  double far_plane = 100.0;    // > near_plane
};

// An indexed triangle list with one normal per vertex (normals.size() == positions.size()).
// Winding: counter-clockwise seen from the front, as in OpenGL.
struct Mesh {
  std::string name;  // "cube", "sphere", "plane", the OBJ path, or "inline"
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;
  std::vector<uint32_t> indices;  // 3 per triangle, each < positions.size()
  // Where the scene file defines it (the object's "mesh" value or the "meshes" entry) and that
  // place's path ("objects[2].mesh"): a mesh the board cannot hold is reported there.
  SourcePos defined_at;
  std::string defined_as;
};

struct Material {
  glm::dvec3 emissive{0.0};
  glm::dvec3 ambient{0.2};
  glm::dvec3 diffuse{0.8};
  glm::dvec3 specular{0.0};
  double shininess = 0.0;  // the lecture's S; any finite value, 0^0 = 1
};

// Model matrix = translate * rotate_z * rotate_y * rotate_x * scale, unless `matrix` is given.
// `spin_deg_per_frame` is added to rotate_deg once per frame (frame f uses rotate + f * spin).
struct Transform {
  glm::dvec3 translate{0.0};
  glm::dvec3 rotate_deg{0.0};
  glm::dvec3 scale{1.0};
  glm::dvec3 spin_deg_per_frame{0.0};
  bool has_matrix = false;
  glm::dmat4 matrix{1.0};  // column-major, as GLM; the scene file spells it row by row
};

struct Object {
  std::string name;
  uint32_t mesh = 0;  // index into Scene::meshes
  Transform transform;
  Material material;
};

enum class LightType { Directional, Point, Spot };

struct Light {
  LightType type = LightType::Directional;
  glm::dvec3 position{0.0, 0.0, 0.0};    // world space; point and spot
  glm::dvec3 direction{0.0, 0.0, -1.0};  // world space, the way the light travels (directional)
                                         // or the way the spot points (spot); need not be unit
  glm::dvec3 diffuse{1.0};
  glm::dvec3 specular{1.0};
  double range = 1e30;  // point and spot: no light beyond this distance
  double att0 = 1.0, att1 = 0.0, att2 = 0.0;  // Atten = a0 + a1 d + a2 d^2
  double spot_falloff = 0.0;                  // spot = max(-L.d_spot, 0)^f
};

enum class FogMode { Off, Linear, Exp, Exp2 };

struct Fog {
  FogMode mode = FogMode::Off;
  double start = 0.0, end = 1.0;  // linear
  double density = 1.0;           // exp, exp2
  glm::dvec3 color{0.5};
  bool per_pixel = false;  // false: f computed per vertex and interpolated
  bool radial = false;     // false: eye-space |z|; true: eye-space distance
};

enum class Shading { Flat, Gouraud, Phong };  // Phong: golden model only
enum class CullMode { None, Back, Front };
enum class DepthFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class DepthFormat { Z16, Z24, Z32F };
enum class ColorFormat { RGBA8888, RGB565 };
enum class AAMode { None, Grid2x2, Grid4x4, Rotated4, Random, Quincunx };

struct RenderState {
  Shading shading = Shading::Gouraud;
  CullMode cull = CullMode::Back;
  bool depth_test = true;
  bool depth_write = true;
  DepthFunc depth_func = DepthFunc::LessEqual;
  DepthFormat depth_format = DepthFormat::Z16;
  ColorFormat color_format = ColorFormat::RGBA8888;
  bool dither = true;  // RGB565 only
  AAMode aa = AAMode::None;
  // Random AA: sample offsets inside the pixel in 1/16 pixel, 0..15 each, from the scene file.
  std::vector<glm::ivec2> jitter;
  bool lighting = true;                // false: the vertex colour is the material diffuse
  bool specular_needs_ndotl = true;    // drop specular where n.L <= 0 (GL/D3D); false: lecture
  bool local_viewer = true;            // false: V = (0,0,1) in eye space
  glm::dvec3 clear_color{0.0};
  double clear_depth = 1.0;
  int swap_interval = 1;
  int buffers = 2;  // display buffers: 2 (double buffering) or 3 (triple)
};

struct Viewport {
  int width = 640;
  int height = 480;
};

struct Scene {
  std::string path;  // the file it came from, for messages
  Viewport viewport;
  // Where the viewport was set (the top-level object when the file has none): errors found
  // later, such as a framebuffer the board's memory cannot hold, point there.
  SourcePos viewport_at;
  Camera camera;
  glm::dvec3 global_ambient{0.2};  // the lecture's La
  std::vector<Mesh> meshes;
  std::vector<Object> objects;
  std::vector<Light> lights;  // at most 8
  Fog fog;
  RenderState state;
  int frames = 1;
  bool allow_nonfinite = false;  // the file opted in to NaN/Inf for stability tests
};

// Matrices both sides derive from the scene the same way (the math, not the arithmetic: the chip
// rounds them to float32, the golden model keeps double).
glm::dmat4 model_matrix(const Transform& t, int frame);
glm::dmat4 view_matrix(const Camera& c);
// Clip space z in [0, w] for depth in [near, far] (D3D style), y up, right-handed eye space.
glm::dmat4 projection_matrix(const Camera& c, const Viewport& v);

}  // namespace rg1::scene
