#include "rtl_model/core/clip.h"

namespace rg1::core {

Clipper::Clipper(int width, int height) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  kx_lo = 1.0f + 2.0f * kGuardBandPixels / w;
  kx_hi = 2.0f * kGuardBandPixels / w - 1.0f;
  ky_lo = 1.0f + 2.0f * kGuardBandPixels / h;
  ky_hi = 2.0f * kGuardBandPixels / h - 1.0f;
}

double Clipper::distance(int p, const ClipVertex& v) const {
  const double x = v.clip[0], y = v.clip[1], z = v.clip[2], w = v.clip[3];
  switch (p) {
    case 0: return z;                                    // near: z >= 0 (exact)
    case 1: return w - z;                                // far: z <= w
    case 2: return w - static_cast<double>(kMinW);       // w > 0
    case 3: return x + static_cast<double>(kx_lo) * w;   // left guard band
    case 4: return static_cast<double>(kx_hi) * w - x;   // right
    case 5: return y + static_cast<double>(ky_hi) * w;   // window y <= +4096 (NDC y points up)
    default: return static_cast<double>(ky_lo) * w - y;  // window y >= -4096
  }
}

uint32_t Clipper::outcode(const ClipVertex& v) const {
  for (double q : v.clip)
    if (!(q - q == 0.0)) return kNonFiniteCode;
  uint32_t code = 0;
  for (int p = 0; p < kClipPlanes; ++p) code |= (distance(p, v) < 0.0 ? 1u : 0u) << p;
  return code;
}

ClipVertex intersect_edge(const ClipVertex& a, const ClipVertex& b, double da, double db) {
  // A weighted mean of the two ends with weights |db| and |da| (da and db have opposite signs,
  // so den does not cancel): unlike a + t*(b - a) no term is rounded at the scale of the ends,
  // so a new w of 0.1 between ends at 10^7 keeps its relative precision. For the near plane
  // (d = z) the new z is exactly 0.
  const double den = db - da;
  ClipVertex n;
  for (int k = 0; k < 4; ++k) {
    n.clip[k] = (db * a.clip[k] - da * b.clip[k]) / den;
    n.a[kX + k] = round_to_binary32_sat(n.clip[k]);
  }
  for (int k = kR; k < kAttrCount; ++k) {
    const double num = db * static_cast<double>(a.a[k]) - da * static_cast<double>(b.a[k]);
    n.a[k] = static_cast<float>(num / den);
  }
  return n;
}

void Clipper::clamp_inside(ClipVertex& v) const {
  float& x = v.a[kX];
  float& y = v.a[kY];
  float& z = v.a[kZ];
  float& w = v.a[kW];
  w = max_nan_lo(w, kMinW);
  z = min_nan_hi(max_nan_lo(z, 0.0f), w);
  x = min_nan_hi(max_nan_lo(x, 0.0f - kx_lo * w), kx_hi * w);
  y = min_nan_hi(max_nan_lo(y, 0.0f - ky_hi * w), ky_lo * w);
}

ClipOutcome Clipper::test(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, uint32_t& out_any) const {
  const ClipVertex* tri[3] = {&a, &b, &c};
  for (const ClipVertex* v : tri) {
    for (double q : v->clip) {
      if (!(q - q == 0.0)) return ClipOutcome::NonFinite;  // NaN or Inf
    }
  }
  out_any = 0;
  for (int p = 0; p < kClipPlanes; ++p) {
    int outside = 0;
    for (const ClipVertex* v : tri) outside += distance(p, *v) < 0.0 ? 1 : 0;
    if (outside == 3) return ClipOutcome::Rejected;
    if (outside) out_any |= 1u << p;
  }
  return out_any == 0 ? ClipOutcome::Accepted : ClipOutcome::Clipped;
}

ClipOutcome Clipper::clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          ClipPolygon& out) const {
  uint32_t out_any = 0;
  const ClipOutcome o = test(a, b, c, out_any);
  if (o == ClipOutcome::NonFinite || o == ClipOutcome::Rejected) return o;
  out.count = 3;
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  if (o == ClipOutcome::Accepted) return o;

  ClipPolygon tmp;
  for (int p = 0; p < kClipPlanes; ++p) {
    if (!((out_any >> p) & 1u)) continue;
    tmp.count = 0;
    for (int i = 0; i < out.count; ++i) {
      const ClipVertex& v0 = out.v[i];
      const ClipVertex& v1 = out.v[(i + 1) % out.count];
      const double d0 = distance(p, v0), d1 = distance(p, v1);
      if (d0 >= 0.0) tmp.v[tmp.count++] = v0;
      if ((d0 >= 0.0) != (d1 >= 0.0)) tmp.v[tmp.count++] = intersect_edge(v0, v1, d0, d1);
    }
    out = tmp;
    if (out.count < 3) return ClipOutcome::Rejected;
  }
  // A new vertex is rounded to binary32 and can land a unit of the last place outside the
  // plane it was cut against (or one cut before it); clamping restores the invariant setup
  // relies on.
  for (int i = 0; i < out.count; ++i) clamp_inside(out.v[i]);
  return ClipOutcome::Clipped;
}

}  // namespace rg1::core
