#include "sim/golden/clip.h"

#include <algorithm>
#include <cmath>

namespace rg1::golden {

namespace {

constexpr double kMinW = 1.0 / 1048576.0;  // 2^-20
constexpr double kGuard = 8192.0;          // twice the 4096-pixel guard band, in NDC units * W

bool finite4(const glm::dvec4& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

// The point of edge (a, b) on a plane, from the ends' distances da >= 0 > db: the weighted mean
// (db*a - da*b) / (db - da) (contract, "intersection"). Unlike a + t*(b - a) it rounds nothing
// at the scale of the ends, so a new w of 0.1 between ends at 10^7 keeps its relative precision.
template <typename T>
T weighted(const T& a, const T& b, double da, double db) {
  return (db * a - da * b) / (db - da);
}
ClipVertex intersect(const ClipVertex& a, const ClipVertex& b, double da, double db) {
  ClipVertex r;
  r.clip = weighted(a.clip, b.clip, da, db);
  r.world = weighted(a.world, b.world, da, db);
  r.normal = weighted(a.normal, b.normal, da, db);
  r.color = weighted(a.color, b.color, da, db);
  r.fog = weighted(a.fog, b.fog, da, db);
  r.dist = weighted(a.dist, b.dist, da, db);
  return r;
}

// Pulls a vertex made by an intersection back inside every plane: computed from coordinates near
// 1e7 it can land a few ulps outside, and setup relies on the guard band's range (contract,
// "after clipping").
void clamp_into_planes(glm::dvec4& c, double width, double height) {
  c.w = std::max(c.w, kMinW);
  c.z = std::clamp(c.z, 0.0, c.w);
  c.x = std::clamp(c.x, -(1.0 + kGuard / width) * c.w, (kGuard / width - 1.0) * c.w);
  c.y = std::clamp(c.y, -(kGuard / height - 1.0) * c.w, (1.0 + kGuard / height) * c.w);
}

}  // namespace

double clip_plane_distance(int plane, const glm::dvec4& c, double width, double height) {
  switch (plane) {
    case 0: return c.z;
    case 1: return c.w - c.z;
    case 2: return c.w - kMinW;
    // Window x = (x/w + 1)/2 * W >= -4096  <=>  x >= -(1 + 8192/W) w.
    case 3: return c.x + (1.0 + kGuard / width) * c.w;
    case 4: return (kGuard / width - 1.0) * c.w - c.x;
    // y is flipped on the way to the window: window y = (1 - y/w)/2 * H >= -4096 is the top.
    case 5: return (1.0 + kGuard / height) * c.w - c.y;
    default: return c.y + (kGuard / height - 1.0) * c.w;
  }
}

ClipOutcome clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          double width, double height, ClipPolygon& out) {
  if (!finite4(a.clip) || !finite4(b.clip) || !finite4(c.clip)) return ClipOutcome::NonFinite;

  bool all_inside = true;
  for (int p = 0; p < kClipPlanes; ++p) {
    const double da = clip_plane_distance(p, a.clip, width, height);
    const double db = clip_plane_distance(p, b.clip, width, height);
    const double dc = clip_plane_distance(p, c.clip, width, height);
    if (da < 0.0 && db < 0.0 && dc < 0.0) return ClipOutcome::Rejected;
    if (da < 0.0 || db < 0.0 || dc < 0.0) all_inside = false;
  }
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  out.n = 3;
  if (all_inside) return ClipOutcome::Inside;

  ClipPolygon tmp;
  for (int p = 0; p < kClipPlanes && out.n >= 3; ++p) {
    tmp.n = 0;
    for (int i = 0; i < out.n; ++i) {
      const ClipVertex& cur = out.v[i];
      const ClipVertex& nxt = out.v[(i + 1) % out.n];
      const double dcur = clip_plane_distance(p, cur.clip, width, height);
      const double dnxt = clip_plane_distance(p, nxt.clip, width, height);
      const bool in_cur = dcur >= 0.0;
      const bool in_nxt = dnxt >= 0.0;
      if (tmp.n + 2 > ClipPolygon::kCapacity) return ClipOutcome::Rejected;
      if (in_cur) tmp.v[tmp.n++] = cur;
      // Always interpolate from the inside vertex, so an edge shared by two triangles is cut
      // at the same point whichever way round they traverse it.
      if (in_cur != in_nxt) {
        tmp.v[tmp.n++] = in_cur ? intersect(cur, nxt, dcur, dnxt) : intersect(nxt, cur, dnxt, dcur);
      }
    }
    out = tmp;
  }
  // Only once every plane has cut: clamping a new vertex into planes still to come would move it
  // off its edge and bend the triangle's outline.
  for (int i = 0; i < out.n; ++i) clamp_into_planes(out.v[i].clip, width, height);
  return out.n >= 3 ? ClipOutcome::Clipped : ClipOutcome::Rejected;
}

}  // namespace rg1::golden
