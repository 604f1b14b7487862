// Triangle setup: window transform, 1/16-pixel snap, integer edge functions, culling, and the
// exact attribute plane equations the interpolator evaluates (docs/arithmetic.md, Setup and
// Interpolation).
#pragma once

#include <cstdint>

#include "rtl_model/core/fixed.h"
#include "rtl_model/core/tnl.h"

namespace rg1::core {

constexpr int kSubpixelBits = 4;  // 1/16 pixel
constexpr int kPlaneExtraBits = 16;  // fraction bits the plane equations carry beyond the LSB

enum class CullFace : uint8_t { None = 0, Back = 1, Front = 2 };
enum class SetupOutcome : uint8_t { Ok, CulledBack, ZeroArea, Offscreen };

// Attribute slots of a plane set. Colour in 8.8 (0..255*256), Z in 16.8 (Z16) or 24.8 (Z24),
// fog amount in 0.16 (0..65536 is 0..1). Per-pixel fog instead carries Q = w_min / w and
// DQ = (d / d_max) * Q, both in 0.24, which are affine in screen space; d = d_max * DQ / Q.
enum PlaneAttr : int { kPlaneR, kPlaneG, kPlaneB, kPlaneZ, kPlaneFog, kPlaneQ, kPlaneDQ, kPlaneCount };

struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

struct SetupState {
  int width = 640, height = 480;
  Rect scissor{0, 0, 2048, 2048};
  CullFace cull = CullFace::Back;
  bool flat = false;
  bool z24 = false;  // Z attribute scale: 2^24 - 1 instead of 2^16 - 1
  bool fog_per_vertex = false;
  bool fog_per_pixel = false;
};

struct Plane {
  i128 nx = 0, ny = 0, nc = 0;  // a(p) = (nx*px + ny*py + nc) / area2, p in 1/16 px
  int64_t dx = 0, dy = 0;       // per pixel, with kPlaneExtraBits more fraction bits
};

struct Triangle {
  int32_t x[3], y[3];     // snapped, 1/16 px, oriented so that area2 > 0
  int64_t area2 = 0;
  int64_t A[3], B[3], C[3];  // edge k from vertex k to k+1: E = A*px + B*py + C
  int64_t bias[3];           // 0 on top and left edges (E == 0 is inside), else 1
  Rect bbox;                 // pixels, clipped to viewport and scissor
  Plane plane[kPlaneCount];
  int plane_count = 0;       // kPlaneZ + 1 without fog, kPlaneFog + 1 per vertex, kPlaneCount per pixel
  // Planes [plane_first, plane_count) are built. kPlaneZ for a flat-shaded triangle from
  // setup_triangle(): one colour needs no plane, and flat_rgb holds what its plane would give
  // at every sample (the 8.8 value << kPlaneExtraBits). setup_fixed() builds them all (0).
  int plane_first = 0;
  int64_t flat_rgb[3] = {};
  float fog_dmax = 0;        // per-pixel fog: the largest vertex eye distance
  bool front = true;         // signed area < 0 in window coordinates, before orientation
};

struct WindowVertex {
  float xw, yw, zw;  // window coordinates, y down
  int32_t xs, ys;    // snapped
};

WindowVertex to_window(const ClipVertex& v, int width, int height);

// Setup's integer half, what its RTL twin (rtl_model/rtl/rg1_setup.sv) takes: the snapped
// vertices in the primitive's order and their attribute values in the plane formats above
// (colour 8.8, Z 16.8 / 24.8, fog 0.16, Q and DQ 0.24), all in [0, 2^32]. The binary32 half
// (window transform, snap, quantisation) is setup_input(); it stays C++ like T&L.
struct SetupInput {
  int32_t xs[3] = {}, ys[3] = {};        // 1/16 px, |v| <= 2^16 + 2^15 after the guard band
  int64_t val[kPlaneCount][3] = {};      // [attribute][vertex]; Q, DQ only with per-pixel fog
  float fog_dmax = 0;                    // carried into Triangle::fog_dmax, not computed on
};

// The binary32 half of setup: window transform, snap and the attribute values of each vertex.
// `flat_color` is the colour of the primitive's first vertex when flat shading is on.
void setup_input(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                 const ClipVertex& v2, const float* flat_color, SetupInput& out);

// The integer half: area, culling, orientation, bounding box, edge functions, fill-rule bias
// and the plane equations (two rounded 128-bit divisions per plane). Fields of `out` beyond
// what the outcome needed are left as they were.
SetupOutcome setup_fixed(const SetupState& s, const SetupInput& in, Triangle& out);

// Setup of one triangle: setup_input() then setup_fixed(), except that with flat shading on
// (s.flat and a flat_color) it builds no colour plane: plane_first = kPlaneZ, the colour goes
// to flat_rgb and plane[kPlaneR..kPlaneB] are left as they were.
SetupOutcome setup_triangle(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                            const ClipVertex& v2, const float* flat_color, Triangle& out);
// The same with the caller's SetupInput as scratch (its contents before and after are unspecified),
// which spares zeroing a fresh one per triangle.
SetupOutcome setup_triangle(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                            const ClipVertex& v2, const float* flat_color, Triangle& out, SetupInput& scratch);
// The same with each vertex's window transform given: win[i] must be to_window(v_i, s.width,
// s.height), which a caller that shares vertices between triangles computes once per vertex.
SetupOutcome setup_triangle(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                            const ClipVertex& v2, const WindowVertex win[3], const float* flat_color, Triangle& out,
                            SetupInput& scratch);

// The plane's value (with kPlaneExtraBits fraction bits) at the sample (16*px + ox, 16*py + oy).
// In 64 bits where the plane's numerators fit (setup.cpp says which bounds), else as
// plane_at_reference().
int64_t plane_at(const Triangle& t, int attr, int px, int py, int ox, int oy);
// plane_at(t, p, t.bbox.x0, t.bbox.y0, ox, oy) into out[p] for every built plane p in
// [plane_first, plane_count): the walker's box origins.
void plane_origins(const Triangle& t, int ox, int oy, int64_t out[kPlaneCount]);

// The definitions the 64-bit paths are held to, bit for bit (Setup.*FastPath* tests): plane_at
// in 128 bits, and the plane through the values v (in t's vertex order, t's edges set up) with
// 128-bit sums and divisions. setup_fixed() takes them for what the 64-bit bounds leave out.
int64_t plane_at_reference(const Triangle& t, int attr, int px, int py, int ox, int oy);
void plane_reference(const Triangle& t, const int64_t v[3], Plane& out);

}  // namespace rg1::core
