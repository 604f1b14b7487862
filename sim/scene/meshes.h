// The built-in meshes and the normal generator shared by the inline and OBJ meshes.
//
// All meshes are counter-clockwise seen from outside, with outward normals, so back-face culling
// of a closed built-in mesh draws exactly its visible side.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sim/scene/scene.h"

namespace rg1::scene {

// Side 1, centred at the origin; 24 vertices (4 per face) so each face has its own flat normal.
Mesh make_cube();

// Radius 1, centred at the origin, poles on the y axis. `segments` slices around y (>= 3),
// `rings` bands from pole to pole (>= 2). One vertex per pole and no seam duplicates, so
// 2 + (rings - 1) * segments vertices and 2 * segments * (rings - 1) triangles; the normal of
// each vertex is its position (smooth shading).
Mesh make_sphere(int segments, int rings);

// Side 1 in the xz plane (y = 0), centred at the origin, normal +y, facing up. `subdivisions`
// (>= 1) cells per side, so (subdivisions + 1)^2 vertices; finer grids help per-vertex effects
// such as point lights and fog.
Mesh make_plane(int subdivisions);

// Smooth vertex normals: each vertex gets the normalized sum of the unnormalized face normals
// (p1 - p0) x (p2 - p0) of the triangles that use it, so larger triangles weigh more. A vertex
// whose sum is zero or not finite (no triangles, only degenerate ones, or ones that cancel) gets
// (0, 0, 0), which the chip lights as "no diffuse, no specular" (docs/arithmetic.md). The face
// vectors are computed in double, so a triangle with edges beyond about 1e154 overflows and counts
// as degenerate.
std::vector<glm::dvec3> compute_smooth_normals(const std::vector<glm::dvec3>& positions,
                                               const std::vector<uint32_t>& indices);

}  // namespace rg1::scene
