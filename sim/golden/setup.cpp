#include "sim/golden/setup.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/golden/numeric.h"

namespace rg1::golden {

int64_t snap16(double window_coord) { return round_half_up(window_coord * 16.0); }

int64_t quantise_88(double a) { return round_half_up(clamp01(a) * 255.0 * 256.0); }

int64_t quantise_fog(double f) { return round_half_up(clamp01(f) * 256.0 * 256.0); }

int64_t round_plane(i128 num, int64_t den) {
  const i128 d = static_cast<i128>(den);
  const i128 n = 2 * num + 256 * d, q = 512 * d;
  // Operands below 2^62 (every plane of a 640 x 480 frame) divide in 64 bits: the same integer
  // quotient and remainder, hence the same floor, at a fraction of a 128-bit division's cost.
  constexpr i128 kFits = static_cast<i128>(1) << 62;
  if (n > -kFits && n < kFits && q > -kFits && q < kFits && q != 0) {
    const int64_t a = static_cast<int64_t>(n), b = static_cast<int64_t>(q);
    const int64_t t = a / b;
    return (a % b != 0 && a < 0) ? t - 1 : t;
  }
  return static_cast<int64_t>(floor_div128(n, q));
}

namespace {

int64_t quantise_z(DepthStore s, double zw) {
  // Clipping leaves zw in [0, 1] up to rounding; the clamp keeps a vertex on the near plane
  // from reaching -0.4 LSB and becoming a negative integer.
  switch (s) {
    case DepthStore::Z16:
      return round_half_up(clamp01(zw) * 65535.0 * 256.0);
    case DepthStore::Z24:
      return round_half_up(clamp01(zw) * 16777215.0) * 256;
    default:
      return 0;
  }
}

}  // namespace

SetupStatus setup_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                           const SetupParams& p, SetupTriangle& t) {
  const ClipVertex* v[3] = {&a, &b, &c};
  const double W = p.width, H = p.height;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec4& cl = v[k]->clip;
    const double xn = cl.x / cl.w, yn = cl.y / cl.w;
    t.xw[k] = (xn + 1.0) / 2.0 * W;
    t.yw[k] = (1.0 - yn) / 2.0 * H;
    t.zw[k] = cl.z / cl.w;
    t.inv_w[k] = 1.0 / cl.w;
    t.xs[k] = snap16(t.xw[k]);
    t.ys[k] = snap16(t.yw[k]);
  }

  // Signed area on what setup sees: the snapped grid in Spec mode, the exact positions in
  // Ideal mode. Counter-clockwise in NDC (front) is a negative area in window coordinates.
  double sign = 0.0;
  if (p.spec) {
    t.area2 = (t.xs[1] - t.xs[0]) * (t.ys[2] - t.ys[0]) - (t.ys[1] - t.ys[0]) * (t.xs[2] - t.xs[0]);
    sign = static_cast<double>(t.area2);
  } else {
    t.area2_d = (t.xw[1] - t.xw[0]) * (t.yw[2] - t.yw[0]) - (t.yw[1] - t.yw[0]) * (t.xw[2] - t.xw[0]);
    sign = t.area2_d;
  }
  if (sign == 0.0 || std::isnan(sign)) return SetupStatus::ZeroArea;
  const bool front = sign < 0.0;
  if ((p.cull == scene::CullMode::Back && !front) || (p.cull == scene::CullMode::Front && front))
    return SetupStatus::Culled;

  int order[3] = {0, 1, 2};
  if (front) {
    std::swap(order[1], order[2]);
    std::swap(t.xw[1], t.xw[2]);
    std::swap(t.yw[1], t.yw[2]);
    std::swap(t.zw[1], t.zw[2]);
    std::swap(t.inv_w[1], t.inv_w[2]);
    std::swap(t.xs[1], t.xs[2]);
    std::swap(t.ys[1], t.ys[2]);
    t.area2 = -t.area2;
    t.area2_d = -t.area2_d;
  }
  for (int k = 0; k < 3; ++k) {
    const ClipVertex& s = *v[order[k]];
    t.world[k] = s.world;
    t.normal[k] = s.normal;
    t.color[k] = s.color;
    t.fog[k] = s.fog;
    t.dist[k] = s.dist;
    for (int ch = 0; ch < 3; ++ch) t.color88[k][ch] = quantise_88(s.color[ch]);
    t.fog88[k] = quantise_fog(s.fog);
    t.z_fixed[k] = quantise_z(p.depth, t.zw[k]);
  }

  if (p.spec) {
    t.min_xs = std::min({t.xs[0], t.xs[1], t.xs[2]});
    t.max_xs = std::max({t.xs[0], t.xs[1], t.xs[2]});
    t.min_ys = std::min({t.ys[0], t.ys[1], t.ys[2]});
    t.max_ys = std::max({t.ys[0], t.ys[1], t.ys[2]});
    // Every sample lies in [0, 16W) x [0, 16H) in 1/16 pixel.
    if (t.max_xs < 0 || t.min_xs >= 16 * static_cast<int64_t>(p.width) || t.max_ys < 0 ||
        t.min_ys >= 16 * static_cast<int64_t>(p.height))
      return SetupStatus::Offscreen;
  } else {
    t.min_x = std::min({t.xw[0], t.xw[1], t.xw[2]});
    t.max_x = std::max({t.xw[0], t.xw[1], t.xw[2]});
    t.min_y = std::min({t.yw[0], t.yw[1], t.yw[2]});
    t.max_y = std::max({t.yw[0], t.yw[1], t.yw[2]});
    if (t.max_x < 0.0 || t.min_x >= W || t.max_y < 0.0 || t.min_y >= H) return SetupStatus::Offscreen;
  }
  return SetupStatus::Ok;
}

}  // namespace rg1::golden
