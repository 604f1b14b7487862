// Triangle setup: window transform, 1/16-pixel snap, culling, bounding box, and the per-vertex
// quantisation of the attributes (docs/arithmetic.md, "Triangle setup", "Interpolation").
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "sim/golden/clip.h"
#include "sim/golden/depth.h"
#include "sim/golden/numeric.h"
#include "sim/scene/scene.h"

namespace rg1::golden {

// A triangle ready for the sample loops, its vertices in raster order (positive signed area in
// window coordinates, y down), so the inside of every edge is where its edge function is > 0.
struct SetupTriangle {
  double xw[3] = {}, yw[3] = {};   // window position, unsnapped (Ideal)
  int64_t xs[3] = {}, ys[3] = {};  // snapped, in 1/16 pixel (Spec)
  int64_t area2 = 0;               // Spec: E_01(v2) on the snapped vertices
  double area2_d = 0.0;            // Ideal: the same on the unsnapped ones
  double zw[3] = {};
  double inv_w[3] = {};
  glm::dvec3 world[3]{};
  double dist[3]{};  // fog distance per vertex (spec mode's per-pixel fog interpolates it)
  glm::dvec3 normal[3]{};
  glm::dvec3 color[3]{};
  double fog[3] = {};
  // Spec: 8.8 colour, fog on the 0..256 scale with 8 fraction bits, Z16 in 16.8 or Z24 in 24.8
  // (a unit is 1/256 of the output LSB).
  int64_t color88[3][3] = {};
  int64_t fog88[3] = {};
  int64_t z_fixed[3] = {};
  // Flat shading: the first vertex of the original triangle, whatever clipping left.
  glm::dvec3 flat_color{0.0};
  int flat_rgb8[3] = {};
  const scene::Material* material = nullptr;
  // Bounding box: Spec in 1/16 pixel, Ideal in pixels.
  int64_t min_xs = 0, max_xs = 0, min_ys = 0, max_ys = 0;
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;
};

enum class SetupStatus { Ok, Culled, ZeroArea, Offscreen };

struct SetupParams {
  bool spec = true;
  int width = 0, height = 0;
  scene::CullMode cull = scene::CullMode::Back;
  DepthStore depth = DepthStore::Z16;
};

// The contract's snap: floor(xw * 16 + 0.5), in 1/16 pixel.
int64_t snap16(double window_coord);

// An 8.8 vertex attribute: clamp to [0, 1], then round(a * 255 * 256).
int64_t quantise_88(double a);

// A per-vertex fog amount: clamp to [0, 1], then round(f * 256 * 256) (the 0..256 scale of the
// blend, with 8 fraction bits).
int64_t quantise_fog(double f);

// The attribute plane at a sample, in the output's LSBs: floor(num / den / 256 + 1/2), where
// num / den is the exact value in 1/256 LSB (the contract's "(a + 2^23) >> 24").
int64_t round_plane(i128 num, int64_t den);

SetupStatus setup_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                           const SetupParams& p, SetupTriangle& t);

}  // namespace rg1::golden
