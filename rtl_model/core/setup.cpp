#include "rtl_model/core/setup.h"

#include <algorithm>

#include "rtl_model/core/features.h"

namespace rg1::core {

namespace {

// Vertex attribute as the integer the plane equation carries (docs/arithmetic.md).
int64_t color_fixed(float c) {  // 8.8
  const float v = clamp01(c) * 65280.0f + 0.5f;
  return floor_to_i32(v);
}
int64_t z_fixed(float zw, bool z24) {
  const float scale = z24 ? 16777215.0f : 65535.0f;
  // 256 * scale * zw exceeds float32's mantissa for Z24: compute in double, which represents
  // every product of a binary32 and a 24-bit integer exactly.
  const double v = static_cast<double>(clamp01(zw)) * static_cast<double>(scale) * 256.0 + 0.5;
  return static_cast<int64_t>(v);  // v >= 0.5: truncation is floor
}
int64_t fog_fixed(float f) {  // 0.16
  return floor_to_i32(clamp01(f) * 65536.0f + 0.5f);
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
  t.bbox.x0 = std::max({floor_div<int32_t>(xmin, 16), 0, s.scissor.x0});
  t.bbox.y0 = std::max({floor_div<int32_t>(ymin, 16), 0, s.scissor.y0});
  t.bbox.x1 = std::min({floor_div<int32_t>(xmax, 16) + 1, s.width, s.scissor.x1});
  t.bbox.y1 = std::min({floor_div<int32_t>(ymax, 16) + 1, s.height, s.scissor.y1});
  if (t.bbox.empty()) return SetupOutcome::Offscreen;
  return SetupOutcome::Ok;
}

// The rest of setup_fixed(): edge functions, fill-rule bias and the plane equations, from
// plane `first` on (kPlaneZ leaves the colour planes out, see setup_triangle()).
void setup_planes(const SetupState& s, const SetupInput& in, const int order[3], int first, Triangle& t) {
  for (int k = 0; k < 3; ++k) {
    const int a = k, b = (k + 1) % 3;
    t.A[k] = static_cast<int64_t>(t.y[a]) - t.y[b];
    t.B[k] = static_cast<int64_t>(t.x[b]) - t.x[a];
    t.C[k] = -(t.A[k] * t.x[a] + t.B[k] * t.y[a]);
    const bool left = t.y[b] < t.y[a];
    const bool top = t.y[b] == t.y[a] && t.x[b] > t.x[a];
    t.bias[k] = (left || top) ? 0 : 1;
  }

  t.plane_count = !kBuildFog ? kPlaneZ + 1 : (s.fog_per_pixel ? kPlaneCount : (s.fog_per_vertex ? kPlaneFog + 1 : kPlaneZ + 1));
  t.plane_first = first;
  t.fog_dmax = in.fog_dmax;
  // Vertex i's barycentric weight is the edge function of the opposite edge.
  const int opp[3] = {1, 2, 0};
  const i128 scale = static_cast<i128>(1) << kPlaneExtraBits;
  // A plane whose three values are equal (every colour plane of a flat-shaded triangle) is
  // that value everywhere: the A and B of the edges sum to 0, so nx = ny = 0 and nc = v * sum(C),
  // exactly what the general sums give, without their products and divisions.
  const int64_t sum_c = t.C[0] + t.C[1] + t.C[2];
  for (int p = first; p < t.plane_count; ++p) {
    Plane& pl = t.plane[p];
    if (in.val[p][0] == in.val[p][1] && in.val[p][1] == in.val[p][2]) {
      pl.nx = pl.ny = 0;
      pl.nc = static_cast<i128>(in.val[p][0]) * sum_c;
      pl.dx = pl.dy = 0;
      continue;
    }
    pl.nx = pl.ny = pl.nc = 0;
    for (int i = 0; i < 3; ++i) {
      const int64_t v = in.val[p][order[i]];
      pl.nx += static_cast<i128>(v) * t.A[opp[i]];
      pl.ny += static_cast<i128>(v) * t.B[opp[i]];
      pl.nc += static_cast<i128>(v) * t.C[opp[i]];
    }
    pl.dx = static_cast<int64_t>(round_div_i128(pl.nx * 16 * scale, t.area2));
    pl.dy = static_cast<int64_t>(round_div_i128(pl.ny * 16 * scale, t.area2));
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

int64_t plane_at(const Triangle& t, int attr, int px, int py, int ox, int oy) {
  const Plane& pl = t.plane[attr];
  const i128 sx = static_cast<i128>(px) * 16 + ox, sy = static_cast<i128>(py) * 16 + oy;
  const i128 n = (pl.nx * sx + pl.ny * sy + pl.nc) * (static_cast<i128>(1) << kPlaneExtraBits);
  return static_cast<int64_t>(round_div_i128(n, t.area2));
}

}  // namespace rg1::core
