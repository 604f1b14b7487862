#include "rtl_model/core/setup.h"

#include <algorithm>

#include "rtl_model/core/features.h"

namespace rg1::core {

namespace {

// Vertex attribute as the integer the plane equation carries (docs/arithmetic.md).
// color_fixed() and fog_fixed() round half up as floor(x + 0.5) with x >= 0 (clamp01 maps NaN
// to 0), so the argument is at least 0.5 and truncation towards zero is that floor.
int64_t color_fixed(float c) {  // 8.8
  const float v = clamp01(c) * 65280.0f + 0.5f;
  return static_cast<int32_t>(v);
}
int64_t z_fixed(float zw, bool z24) {
  const float scale = z24 ? 16777215.0f : 65535.0f;
  // 256 * scale * zw exceeds float32's mantissa for Z24: compute in double, which represents
  // every product of a binary32 and a 24-bit integer exactly.
  const double v = static_cast<double>(clamp01(zw)) * static_cast<double>(scale) * 256.0 + 0.5;
  return static_cast<int64_t>(v);  // v >= 0.5: truncation is floor
}
int64_t fog_fixed(float f) {  // 0.16
  return static_cast<int32_t>(clamp01(f) * 65536.0f + 0.5f);
}

}  // namespace

WindowVertex to_window(const ClipVertex& v, int width, int height) {
  const float inv_w = rcp(v.a[kW]);
  const float xn = v.a[kX] * inv_w, yn = v.a[kY] * inv_w;
  WindowVertex o;
  o.xw = (xn + 1.0f) * (0.5f * static_cast<float>(width));
  o.yw = (1.0f - yn) * (0.5f * static_cast<float>(height));
  o.zw = v.a[kZ] * inv_w;
  o.xs = floor_to_i32_sat(o.xw * 16.0f + 0.5f);
  o.ys = floor_to_i32_sat(o.yw * 16.0f + 0.5f);
  return o;
}

namespace {

// The vertex attributes in the plane formats, from the vertices and their window depths zw.
void setup_attributes(const SetupState& s, const ClipVertex* const cv[3], const float zw[3], const float* flat_color,
                      SetupInput& in) {
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& v = *cv[i];
    const float* col = (s.flat && flat_color) ? flat_color : &v.a[kR];
    in.val[kPlaneR][i] = color_fixed(col[0]);
    in.val[kPlaneG][i] = color_fixed(col[1]);
    in.val[kPlaneB][i] = color_fixed(col[2]);
    in.val[kPlaneZ][i] = z_fixed(zw[i], s.z24);
    in.val[kPlaneFog][i] = fog_fixed(v.a[kFog]);
    in.val[kPlaneQ][i] = in.val[kPlaneDQ][i] = 0;
  }
  in.fog_dmax = 0;
  if (kBuildFog && s.fog_per_pixel) {
    // Normalised so both planes use the 24 bits; w >= 2^-20 after clipping, d >= 0.
    float wmin = cv[0]->a[kW], dmax = 0.0f;
    for (int i = 0; i < 3; ++i) {
      wmin = std::min(wmin, cv[i]->a[kW]);
      dmax = std::max(dmax, max_nan_lo(cv[i]->a[kDist], 0.0f));
    }
    in.fog_dmax = dmax;
    for (int i = 0; i < 3; ++i) {
      const ClipVertex& v = *cv[i];
      const float q = wmin / v.a[kW];
      // d == dmax is 1 by definition, not d / dmax: a distance that overflowed binary32 (+inf)
      // would make that NaN. For finite d the two agree (x / x == 1).
      const float d = max_nan_lo(v.a[kDist], 0.0f);
      const float dn = dmax > 0.0f ? (d >= dmax ? 1.0f : d / dmax) : 0.0f;
      in.val[kPlaneQ][i] = std::max<int64_t>(1, static_cast<int64_t>(__builtin_floorf(q * 16777216.0f + 0.5f)));
      in.val[kPlaneDQ][i] = static_cast<int64_t>(__builtin_floorf(dn * q * 16777216.0f + 0.5f));
    }
  }
}

// The part of setup_fixed() that needs only the snapped positions: area, culling, orientation
// (`order`, the primitive's vertex behind each of t's) and the bounding box.
SetupOutcome setup_geometry(const SetupState& s, const SetupInput& in, Triangle& t, int order[3]) {
  const int64_t signed_area = static_cast<int64_t>(in.xs[1] - in.xs[0]) * (in.ys[2] - in.ys[0]) -
                              static_cast<int64_t>(in.xs[2] - in.xs[0]) * (in.ys[1] - in.ys[0]);
  if (signed_area == 0) return SetupOutcome::ZeroArea;
  t.front = signed_area < 0;  // counter-clockwise in NDC (y up) is clockwise in window space
  if ((s.cull == CullFace::Back && !t.front) || (s.cull == CullFace::Front && t.front)) {
    return SetupOutcome::CulledBack;
  }
  order[0] = 0;
  order[1] = 1;
  order[2] = 2;
  if (signed_area < 0) std::swap(order[1], order[2]);
  for (int i = 0; i < 3; ++i) {
    t.x[i] = in.xs[order[i]];
    t.y[i] = in.ys[order[i]];
  }
  t.area2 = signed_area < 0 ? -signed_area : signed_area;

  // Pixels whose area the snapped bounding box touches; sample positions inside a pixel are
  // then decided exactly by the edge functions.
  const int32_t xmin = std::min({t.x[0], t.x[1], t.x[2]}), xmax = std::max({t.x[0], t.x[1], t.x[2]});
  const int32_t ymin = std::min({t.y[0], t.y[1], t.y[2]}), ymax = std::max({t.y[0], t.y[1], t.y[2]});
  // >> kSubpixelBits is floor division by 16: GCC and Clang shift a negative value arithmetically
  // (C++20 requires it).
  t.bbox.x0 = std::max({xmin >> kSubpixelBits, 0, s.scissor.x0});
  t.bbox.y0 = std::max({ymin >> kSubpixelBits, 0, s.scissor.y0});
  t.bbox.x1 = std::min({(xmax >> kSubpixelBits) + 1, s.width, s.scissor.x1});
  t.bbox.y1 = std::min({(ymax >> kSubpixelBits) + 1, s.height, s.scissor.y1});
  if (t.bbox.empty()) return SetupOutcome::Offscreen;
  return SetupOutcome::Ok;
}

// The edge functions and fill-rule bias of t's oriented vertices.
void setup_edges(Triangle& t) {
  for (int k = 0; k < 3; ++k) {
    const int a = k, b = (k + 1) % 3;
    t.A[k] = static_cast<int64_t>(t.y[a]) - t.y[b];
    t.B[k] = static_cast<int64_t>(t.x[b]) - t.x[a];
    t.C[k] = -(t.A[k] * t.x[a] + t.B[k] * t.y[a]);
    const bool left = t.y[b] < t.y[a];
    const bool top = t.y[b] == t.y[a] && t.x[b] > t.x[a];
    t.bias[k] = (left || top) ? 0 : 1;
  }
}

// Vertex i's barycentric weight is the edge function of the opposite edge.
constexpr int kOpposite[3] = {1, 2, 0};

// The bounds the 64-bit plane path rests on. Inside the RTL port's range (|x|, |y| < 2^17, the
// contract's 2^16 + 2^15 after the guard band included), |A|, |B| < 2^18 and area2 < 2^37;
// with values in [0, 2^33) (the port's; colour, Z, fog, Q and DQ are all below 2^33), every
// product v * A or v * B is below 2^51 and the sums nx, ny below 2^53.
constexpr int64_t kFitCoord = int64_t{1} << 17;
constexpr int64_t kFitValue = int64_t{1} << 33;
// A gradient numerator n = nx * 2^20 (16 per pixel, kPlaneExtraBits) divides in 64 bits as
// round_div(n, area2) = floor((2n + area2) / (2 * area2)) when |nx| < 2^40: then |2n + area2| <
// 2^61 + 2^37, inside SharedDivisor's 2^62.
constexpr int64_t kFitGradient = int64_t{1} << 40;

bool coords_fit(const Triangle& t) {
  bool fit = true;
  for (int i = 0; i < 3; ++i) fit &= (t.x[i] > -kFitCoord) & (t.x[i] < kFitCoord) & (t.y[i] > -kFitCoord) & (t.y[i] < kFitCoord);
  return fit;
}
bool values_fit(const int64_t v[3]) {
  return (static_cast<uint64_t>(v[0]) < kFitValue) & (static_cast<uint64_t>(v[1]) < kFitValue) &
         (static_cast<uint64_t>(v[2]) < kFitValue);
}

// The constant plane through three equal values v: the A and B of the edges sum to 0, so
// nx = ny = 0 and nc = v * sum(C), exactly what the general sums give, without their products
// and divisions.
void constant_plane(int64_t v, const Triangle& t, Plane& pl) {
  pl.nx = pl.ny = 0;
  pl.nc = static_cast<i128>(v) * (t.C[0] + t.C[1] + t.C[2]);
  pl.dx = pl.dy = 0;
}

// round_div(n * 2^20, area2), the gradient of numerator n, by the triangle's shared divisor
// 2 * area2 when |n| < kFitGradient, else in 128 bits.
int64_t gradient(int64_t n, const Triangle& t, const SharedDivisor& two_area) {
  if (n > -kFitGradient && n < kFitGradient) return two_area.floor(n * (int64_t{16} << kPlaneExtraBits) * 2 + t.area2);
  return static_cast<int64_t>(round_div_i128(static_cast<i128>(n) * (int64_t{16} << kPlaneExtraBits), t.area2));
}

// The plane through values v (t's vertex order) with coords_fit(t) and values_fit(v): nx and ny
// are exact in 64 bits (the bounds above), nc stays 128 bits (v * C reaches 2^68).
void plane_fast(const int64_t v[3], const Triangle& t, const SharedDivisor& two_area, Plane& pl) {
  int64_t nx = 0, ny = 0;
  i128 nc = 0;
  for (int i = 0; i < 3; ++i) {
    nx += v[i] * t.A[kOpposite[i]];
    ny += v[i] * t.B[kOpposite[i]];
    nc += static_cast<i128>(v[i]) * t.C[kOpposite[i]];
  }
  pl.nx = nx;
  pl.ny = ny;
  pl.nc = nc;
  pl.dx = gradient(nx, t, two_area);
  pl.dy = gradient(ny, t, two_area);
}

// The rest of setup_fixed(): edge functions, fill-rule bias and the plane equations, from
// plane `first` on (kPlaneZ leaves the colour planes out, see setup_triangle()).
void setup_planes(const SetupState& s, const SetupInput& in, const int order[3], int first, Triangle& t) {
  setup_edges(t);
  t.plane_count = !kBuildFog ? kPlaneZ + 1 : (s.fog_per_pixel ? kPlaneCount : (s.fog_per_vertex ? kPlaneFog + 1 : kPlaneZ + 1));
  t.plane_first = first;
  t.fog_dmax = in.fog_dmax;
  // One divisor for every plane's two gradients; its bound (2 * area2 < 2^62) holds with the
  // coordinates' (area2 < 2^37).
  const bool fast = coords_fit(t);
  const SharedDivisor two_area(fast ? 2 * t.area2 : 1);
  for (int p = first; p < t.plane_count; ++p) {
    Plane& pl = t.plane[p];
    const int64_t v[3] = {in.val[p][order[0]], in.val[p][order[1]], in.val[p][order[2]]};
    if (v[0] == v[1] && v[1] == v[2]) {
      constant_plane(v[0], t, pl);
    } else if (fast && values_fit(v)) {
      plane_fast(v, t, two_area, pl);
    } else {
      plane_reference(t, v, pl);
    }
  }
}

}  // namespace

void setup_input(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                 const ClipVertex& v2, const float* flat_color, SetupInput& in) {
  const ClipVertex* const cv[3] = {&v0, &v1, &v2};
  float zw[3];
  for (int i = 0; i < 3; ++i) {
    const WindowVertex w = to_window(*cv[i], s.width, s.height);
    in.xs[i] = w.xs;
    in.ys[i] = w.ys;
    zw[i] = w.zw;
  }
  setup_attributes(s, cv, zw, flat_color, in);
}

SetupOutcome setup_fixed(const SetupState& s, const SetupInput& in, Triangle& t) {
  int order[3];
  const SetupOutcome o = setup_geometry(s, in, t, order);
  if (o != SetupOutcome::Ok) return o;
  setup_planes(s, in, order, kPlaneR, t);
  return SetupOutcome::Ok;
}

SetupOutcome setup_triangle(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                            const ClipVertex& v2, const float* flat_color, Triangle& t) {
  SetupInput in;
  return setup_triangle(s, v0, v1, v2, flat_color, t, in);
}

SetupOutcome setup_triangle(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                            const ClipVertex& v2, const float* flat_color, Triangle& t, SetupInput& in) {
  const WindowVertex win[3] = {to_window(v0, s.width, s.height), to_window(v1, s.width, s.height),
                               to_window(v2, s.width, s.height)};
  return setup_triangle(s, v0, v1, v2, win, flat_color, t, in);
}

SetupOutcome setup_triangle(const SetupState& s, const ClipVertex& v0, const ClipVertex& v1,
                            const ClipVertex& v2, const WindowVertex win[3], const float* flat_color, Triangle& t,
                            SetupInput& in) {
  // setup_input() then setup_fixed(), with the culling tests moved before the attributes they
  // do not read: a culled triangle (half of a closed mesh) quantises nothing. Every field of `in`
  // that setup_geometry() and setup_planes() read is written first (setup_attributes() writes
  // all planes' values and fog_dmax).
  const ClipVertex* const cv[3] = {&v0, &v1, &v2};
  float zw[3];
  for (int i = 0; i < 3; ++i) {
    in.xs[i] = win[i].xs;
    in.ys[i] = win[i].ys;
    zw[i] = win[i].zw;
  }
  int order[3];
  const SetupOutcome o = setup_geometry(s, in, t, order);
  if (o != SetupOutcome::Ok) return o;
  setup_attributes(s, cv, zw, flat_color, in);
  // A flat triangle's colour is one value: the constant plane through it evaluates to
  // value * sum(C) / area2 << kPlaneExtraBits, and sum(C) = area2 (the three edge functions
  // sum to twice the area everywhere), so the value itself is the plane's output at every
  // sample and no plane is built (Setup.FlatShadingBuildsNoColourPlanes).
  const bool flat = s.flat && flat_color;
  if (flat) {
    for (int k = 0; k < 3; ++k) t.flat_rgb[k] = in.val[kPlaneR + k][0] * (int64_t{1} << kPlaneExtraBits);
  }
  setup_planes(s, in, order, flat ? kPlaneZ : kPlaneR, t);
  return SetupOutcome::Ok;
}

void plane_reference(const Triangle& t, const int64_t v[3], Plane& pl) {
  const i128 scale = static_cast<i128>(1) << kPlaneExtraBits;
  pl.nx = pl.ny = pl.nc = 0;
  for (int i = 0; i < 3; ++i) {
    pl.nx += static_cast<i128>(v[i]) * t.A[kOpposite[i]];
    pl.ny += static_cast<i128>(v[i]) * t.B[kOpposite[i]];
    pl.nc += static_cast<i128>(v[i]) * t.C[kOpposite[i]];
  }
  pl.dx = static_cast<int64_t>(round_div_i128(pl.nx * 16 * scale, t.area2));
  pl.dy = static_cast<int64_t>(round_div_i128(pl.ny * 16 * scale, t.area2));
}

int64_t plane_at_reference(const Triangle& t, int attr, int px, int py, int ox, int oy) {
  const Plane& pl = t.plane[attr];
  const i128 sx = static_cast<i128>(px) * 16 + ox, sy = static_cast<i128>(py) * 16 + oy;
  const i128 n = (pl.nx * sx + pl.ny * sy + pl.nc) * (static_cast<i128>(1) << kPlaneExtraBits);
  return static_cast<int64_t>(round_div_i128(n, t.area2));
}

namespace {

// The bounds of the 64-bit evaluation: with |nx|, |ny| < 2^40, |sx|, |sy| < 2^21 and |nc| <
// 2^61, each of nx * sx, ny * sy and nc is below 2^61 and their sum below 2^63. The plane's
// value then divides in 64 bits when |n| < 2^44 and area2 < 2^60: |2 * n * 2^16 + area2| < 2^62.
// n is the value times area2 at the sample, so a scene's small triangles (area2 below 2^20,
// values below 2^24) stay well inside; Z24 values (2^32) on large triangles take the 128-bit
// path.
constexpr int64_t kFitN = int64_t{1} << 40, kFitS = int64_t{1} << 21, kFitNc = int64_t{1} << 61;
constexpr int64_t kFitSum = int64_t{1} << 44, kFitArea = int64_t{1} << 60;

bool within(i128 v, int64_t bound) { return v > -bound && v < bound; }
bool within(int64_t v, int64_t bound) { return v > -bound && v < bound; }

// The numerator nx * sx + ny * sy + nc of plane `pl` at sample (sx, sy) in 64 bits; false when
// the bounds above do not hold (the caller then takes the 128-bit path).
bool numerator64(const Plane& pl, int64_t sx, int64_t sy, int64_t& n) {
  if (!(within(pl.nx, kFitN) && within(pl.ny, kFitN) && within(pl.nc, kFitNc) && within(sx, kFitS) &&
        within(sy, kFitS)))
    return false;
  n = static_cast<int64_t>(pl.nx) * sx + static_cast<int64_t>(pl.ny) * sy + static_cast<int64_t>(pl.nc);
  return within(n, kFitSum);
}

}  // namespace

int64_t plane_at(const Triangle& t, int attr, int px, int py, int ox, int oy) {
  const int64_t sx = int64_t{px} * 16 + ox, sy = int64_t{py} * 16 + oy;
  int64_t n;
  if (t.area2 < kFitArea && numerator64(t.plane[attr], sx, sy, n))
    return round_div<int64_t>(n * (int64_t{1} << kPlaneExtraBits), t.area2);
  return plane_at_reference(t, attr, px, py, ox, oy);
}

void plane_origins(const Triangle& t, int ox, int oy, int64_t out[kPlaneCount]) {
  // One idiv per plane: a SharedDivisor for the walker's three or four divisions measured no
  // faster (its own 128 / 64 divide costs about what it saves here).
  for (int p = t.plane_first; p < t.plane_count; ++p) out[p] = plane_at(t, p, t.bbox.x0, t.bbox.y0, ox, oy);
}

}  // namespace rg1::core
