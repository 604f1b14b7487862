#include "rtl_model/core/clip.h"

namespace rg1::core {

Clipper::Clipper(int width, int height) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  kx_lo = 1.0f + 2.0f * kGuardBandPixels / w;
  kx_hi = 2.0f * kGuardBandPixels / w - 1.0f;
  ky_lo = 1.0f + 2.0f * kGuardBandPixels / h;
  ky_hi = 2.0f * kGuardBandPixels / h - 1.0f;
}

float Clipper::distance(int p, const ClipVertex& v) const {
  const float x = v.a[kX], y = v.a[kY], z = v.a[kZ], w = v.a[kW];
  switch (p) {
    case 0: return z;                  // near: z >= 0
    case 1: return w - z;              // far: z <= w
    case 2: return w - kMinW;          // w > 0
    case 3: return x + kx_lo * w;      // left guard band
    case 4: return kx_hi * w - x;      // right
    case 5: return y + ky_hi * w;      // window y <= +4096 (NDC y points up)
    default: return ky_lo * w - y;     // window y >= -4096
  }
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

ClipOutcome Clipper::clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                          ClipPolygon& out) const {
  const ClipVertex* tri[3] = {&a, &b, &c};
  for (const ClipVertex* v : tri) {
    for (int k = kX; k <= kW; ++k) {
      if (!is_finite(v->a[k])) return ClipOutcome::NonFinite;
    }
  }
  uint32_t out_any = 0;
  for (int p = 0; p < kClipPlanes; ++p) {
    int outside = 0;
    for (const ClipVertex* v : tri) outside += distance(p, *v) < 0.0f ? 1 : 0;
    if (outside == 3) return ClipOutcome::Rejected;
    if (outside) out_any |= 1u << p;
  }
  out.count = 3;
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  if (out_any == 0) return ClipOutcome::Accepted;

  ClipPolygon tmp;
  for (int p = 0; p < kClipPlanes; ++p) {
    if (!((out_any >> p) & 1u)) continue;
    tmp.count = 0;
    for (int i = 0; i < out.count; ++i) {
      const ClipVertex& v0 = out.v[i];
      const ClipVertex& v1 = out.v[(i + 1) % out.count];
      const float d0 = distance(p, v0), d1 = distance(p, v1);
      if (d0 >= 0.0f) tmp.v[tmp.count++] = v0;
      if ((d0 >= 0.0f) != (d1 >= 0.0f)) {
        // Always interpolate from the inside vertex so the new vertex does not depend on the
        // direction the edge is walked: shared edges of neighbours clip identically.
        const bool in0 = d0 >= 0.0f;
        const ClipVertex& vi = in0 ? v0 : v1;
        const ClipVertex& vo = in0 ? v1 : v0;
        const float di = in0 ? d0 : d1, dout = in0 ? d1 : d0;
        const float t = di / (di - dout);
        ClipVertex& n = tmp.v[tmp.count++];
        for (int k = 0; k < kAttrCount; ++k) n.a[k] = vi.a[k] + t * (vo.a[k] - vi.a[k]);
      }
    }
    out = tmp;
    if (out.count < 3) return ClipOutcome::Rejected;
  }
  // An intersection computed from coordinates of 1e7 can land a few units of the last place
  // outside the plane it was cut against; clamping restores the invariant setup relies on.
  for (int i = 0; i < out.count; ++i) clamp_inside(out.v[i]);
  return ClipOutcome::Clipped;
}

}  // namespace rg1::core
