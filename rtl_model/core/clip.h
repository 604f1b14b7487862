// Homogeneous clipper: near, far, w > 0 and the guard band, so that every vertex reaching
// setup has 0 <= z <= w, w > 0 and window coordinates inside the band where setup's integer
// arithmetic is exact (docs/arithmetic.md, Clipping).
//
// The clipper reads the 53-bit clip position of the position path (ClipVertex::clip): its
// distances and intersections are binary64 (53-bit significand, 11-bit exponent), so that no
// distance overflows for any finite input and a new vertex is accurate relative to itself
// rather than to its ends: a near-plane point at w = 0.1 cut from an edge whose ends are at
// 10^7 keeps its w. Colour, fog and distance are interpolated in the same datapath and rounded
// to binary32; new positions are rounded to binary32 (a[kX..kW]) for setup.
#pragma once

#include <cstdint>

#include "rtl_model/core/tnl.h"

namespace rg1::core {

constexpr float kGuardBandPixels = 4096.0f;
constexpr float kMinW = 1.0f / 1048576.0f;  // 2^-20
constexpr int kClipPlanes = 7;
// Sutherland-Hodgman adds at most one vertex per plane.
constexpr int kMaxClipVertices = 3 + kClipPlanes;

enum class ClipOutcome : uint8_t { Accepted, Clipped, Rejected, NonFinite };

struct ClipPolygon {
  ClipVertex v[kMaxClipVertices];
  int count = 0;
};

struct Clipper {
  // Guard-band planes: -kx_lo*w <= xc <= kx_hi*w and -ky_hi*w <= yc <= ky_lo*w, which is window
  // x and y in [-4096, 4096] (window y grows downwards, clip y upwards). binary32 constants.
  float kx_lo = 0, kx_hi = 0, ky_lo = 0, ky_hi = 0;

  Clipper(int width, int height);
  // Clips one triangle; on Accepted or Clipped, `out` holds a convex polygon to fan from v[0].
  ClipOutcome clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                   ClipPolygon& out) const;
  // clip()'s outcome without the polygon: NonFinite, Rejected or Accepted as clip() returns them,
  // and Clipped where clip() would cut (its result may still be Rejected: then call clip()).
  // An accepted triangle is its own polygon, so a caller can skip the copy into one.
  ClipOutcome classify(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) const {
    uint32_t out_any = 0;
    return test(a, b, c, out_any);
  }
  // classify() from the corners' outcodes, which a caller can compute once per shared vertex:
  // the same outcome (test()'s trivial tests read each vertex on its own).
  static constexpr uint32_t kNonFiniteCode = 1u << kClipPlanes;
  uint32_t outcode(const ClipVertex& v) const;  // bit p: outside plane p; kNonFiniteCode: NaN or Inf
  static ClipOutcome classify_codes(uint32_t a, uint32_t b, uint32_t c) {
    if ((a | b | c) & kNonFiniteCode) return ClipOutcome::NonFinite;
    if (a & b & c) return ClipOutcome::Rejected;
    return (a | b | c) ? ClipOutcome::Clipped : ClipOutcome::Accepted;
  }
  // Signed distance to plane `p` (inside when >= 0), binary64 from the 53-bit position.
  double distance(int p, const ClipVertex& v) const;

 private:
  // The trivial tests: non-finite input, a plane with all three outside, none outside; otherwise
  // Clipped with the planes some vertex is outside of in out_any.
  ClipOutcome test(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, uint32_t& out_any) const;
  void clamp_inside(ClipVertex& v) const;
};

// The point where the edge (a, b) crosses a plane, given the plane distances da and db of its
// ends (of opposite signs): every attribute is (db*a - da*b) / (db - da) in binary64. Swapping the ends negates numerator and denominator exactly, so
// the result does not depend on the direction the edge is walked, bit for bit.
ClipVertex intersect_edge(const ClipVertex& a, const ClipVertex& b, double da, double db);

}  // namespace rg1::core
