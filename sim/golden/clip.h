// Homogeneous clipping of one triangle (docs/arithmetic.md, "Clipping").
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace rg1::golden {

// A vertex with every attribute the later stages interpolate. Clipping interpolates all of
// them linearly in clip space, where they are linear along an edge.
struct ClipVertex {
  glm::dvec4 clip{0.0};
  glm::dvec3 world{0.0};
  glm::dvec3 normal{0.0};
  glm::dvec3 color{0.0};
  double fog = 0.0;
  double dist = 0.0;  // fog distance at the vertex, interpolated by the clipper like the chip's
};

// Each of the seven planes adds at most one vertex to a convex polygon (3 + 7); the spare room
// is for rounding that makes a nearly degenerate polygon look non-convex to a plane.
struct ClipPolygon {
  static constexpr int kCapacity = 24;
  std::array<ClipVertex, kCapacity> v{};
  int n = 0;
};

enum class ClipOutcome { Inside, Clipped, Rejected, NonFinite };

// Planes in the contract's order: near z >= 0, far z <= w, w >= 2^-20, then the guard band
// (window x and y in [-4096, 4096] for a width x height viewport): left, right, top, bottom.
constexpr int kClipPlanes = 7;
double clip_plane_distance(int plane, const glm::dvec4& c, double width, double height);

// Sutherland-Hodgman against the seven planes. `out` holds the polygon (fan it from its first
// vertex) unless the outcome is Rejected or NonFinite.
ClipOutcome clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          double width, double height, ClipPolygon& out);

}  // namespace rg1::golden
