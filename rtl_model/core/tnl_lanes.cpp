// transform_and_light4: the prepared T&L of tnl.cpp with each SSE2 lane a vertex. Every lane runs
// the scalar path's binary32 operations in its order (the project builds with -ffp-contract=off,
// and intrinsics are never contracted); where the scalar path branches per vertex (a light out
// of range, a specular term skipped, a zero-length normal), the lanes compute both sides and
// select, which gives the same bits because the side not taken is discarded whole: a zero term
// from a skipped light is added exactly as the scalar path adds V3{}. A pow or exp2 lane the
// scalar path would not evaluate gets a harmless operand, so that it does not push the group
// onto the scalar fallback of lanes::pow.
#include <emmintrin.h>

#include "rtl_model/core/features.h"
#include "rtl_model/core/fmath_lanes.h"
#include "rtl_model/core/tnl.h"

namespace rg1::core {

namespace {

using F = __m128;
using D = __m128d;

struct F3 {
  F x, y, z;
};

inline F splat(float v) { return _mm_set1_ps(v); }
inline F3 splat(V3 v) { return {splat(v.x), splat(v.y), splat(v.z)}; }
inline F3 operator+(F3 a, F3 b) { return {_mm_add_ps(a.x, b.x), _mm_add_ps(a.y, b.y), _mm_add_ps(a.z, b.z)}; }
inline F3 operator-(F3 a, F3 b) { return {_mm_sub_ps(a.x, b.x), _mm_sub_ps(a.y, b.y), _mm_sub_ps(a.z, b.z)}; }
inline F3 operator*(F3 a, F3 b) { return {_mm_mul_ps(a.x, b.x), _mm_mul_ps(a.y, b.y), _mm_mul_ps(a.z, b.z)}; }
inline F3 operator*(F3 a, F s) { return {_mm_mul_ps(a.x, s), _mm_mul_ps(a.y, s), _mm_mul_ps(a.z, s)}; }
inline F3 masked(F m, F3 a) { return {_mm_and_ps(m, a.x), _mm_and_ps(m, a.y), _mm_and_ps(m, a.z)}; }
inline F dot(F3 a, F3 b) { return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a.x, b.x), _mm_mul_ps(a.y, b.y)), _mm_mul_ps(a.z, b.z)); }

// All ones where (bits & exponent) is the all-ones exponent: Inf or NaN.
inline F nonfinite(F x) {
  const __m128i e = _mm_set1_epi32(0x7F800000);
  return _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(x), e), e));
}
// max_nan_lo(x, 0): x where x > 0, else +0 (NaN fails the comparison).
inline F max0(F x) { return _mm_and_ps(_mm_cmpgt_ps(x, _mm_setzero_ps()), x); }
inline F select(F m, F a, F b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
inline F clamp01(F x) {
  const F one = splat(1.0f), t = max0(x);
  return select(_mm_cmplt_ps(t, one), t, one);  // min_nan_hi(t, 1)
}

// normalize(): v * (1 / sqrt(v·v)), or +0 where v·v is not a positive finite number.
inline F3 normalize(F3 v) {
  const F len2 = dot(v, v);
  const F ok = _mm_andnot_ps(nonfinite(len2), _mm_cmpgt_ps(len2, _mm_setzero_ps()));
  const F r = _mm_div_ps(splat(1.0f), _mm_sqrt_ps(len2));
  return masked(ok, v * r);
}

// pow_core(x, y) in the lanes of `live`; the others get 1/2, a straight-path operand, and an
// unspecified result. A zero exponent is pow_core's first case: 1 whatever x.
inline F pow_live(F x, float y, F live) {
  if (y == 0.0f) return splat(1.0f);
  return lanes::pow(select(live, x, splat(0.5f)), splat(y));
}

// Row r of m times v in binary64, in row_dot()'s order (tnl.cpp), two vertices a register.
inline D row_dot(const M4& m, int r, const D v[4]) {
  const float* a = &m.m[4 * r];
  auto c = [](float f) { return _mm_set1_pd(static_cast<double>(f)); };
  return _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(c(a[0]), v[0]), _mm_mul_pd(c(a[1]), v[1])), _mm_mul_pd(c(a[2]), v[2])),
                    _mm_mul_pd(c(a[3]), v[3]));
}

// round_to_binary32_sat() of two lanes, in the low half: a finite value beyond FLT_MAX becomes
// +-FLT_MAX before the conversion (which is exact for it); Inf and NaN convert as they are.
inline F round_sat(D v) {
  const D sign = _mm_set1_pd(-0.0);
  const D mag = _mm_andnot_pd(sign, v);
  const D k_max = _mm_set1_pd(3.4028234663852886e38);
  const D sat = _mm_and_pd(_mm_cmpgt_pd(mag, k_max), _mm_cmpneq_pd(mag, _mm_set1_pd(__builtin_inf())));
  const D clamped = _mm_or_pd(_mm_and_pd(v, sign), k_max);
  return _mm_cvtpd_ps(_mm_or_pd(_mm_and_pd(sat, clamped), _mm_andnot_pd(sat, v)));
}

}  // namespace

void transform_and_light4(const TnlState& s, const TnlLighting& l, const VertexIn in[4], ClipVertex out[4]) {
  alignas(16) float px[4], py[4], pz[4], nx[4], ny[4], nz[4];
  for (int i = 0; i < 4; ++i) {
    px[i] = in[i].position.x;
    py[i] = in[i].position.y;
    pz[i] = in[i].position.z;
    nx[i] = in[i].normal.x;
    ny[i] = in[i].normal.y;
    nz[i] = in[i].normal.z;
  }
  const F3 obj{_mm_load_ps(px), _mm_load_ps(py), _mm_load_ps(pz)};
  const F one = splat(1.0f), zero = _mm_setzero_ps();

  // Eye position in binary32, mul(M4, V4{p, 1}) (w is not needed).
  F3 p;
  {
    const float* m = s.modelview.m;
    F* dst[3] = {&p.x, &p.y, &p.z};
    for (int r = 0; r < 3; ++r) {
      const float* a = m + 4 * r;
      *dst[r] = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(splat(a[0]), obj.x), _mm_mul_ps(splat(a[1]), obj.y)),
                                      _mm_mul_ps(splat(a[2]), obj.z)),
                           _mm_mul_ps(splat(a[3]), one));
    }
  }

  // The position path (clip_position) in binary64, lanes 0-1 and 2-3.
  alignas(16) double clip[4][4];  // [coordinate][vertex]
  alignas(16) float clip32[4][4];
  for (int half = 0; half < 2; ++half) {
    auto widen = [half](F f) { return _mm_cvtps_pd(half ? _mm_movehl_ps(f, f) : f); };
    const D o[4] = {widen(obj.x), widen(obj.y), widen(obj.z), _mm_set1_pd(1.0)};
    D eye[4], c[4];
    for (int r = 0; r < 4; ++r) eye[r] = row_dot(s.modelview, r, o);
    for (int r = 0; r < 4; ++r) c[r] = row_dot(s.projection, r, eye);
    for (int r = 0; r < 4; ++r) {
      _mm_store_pd(&clip[r][2 * half], c[r]);
      _mm_storel_pi(reinterpret_cast<__m64*>(&clip32[r][2 * half]), round_sat(c[r]));
    }
  }

  F3 c;
  if (kBuildLighting && s.lighting) {
    F3 n;
    {
      const float* m = s.normal_matrix.m;
      const F3 nin{_mm_load_ps(nx), _mm_load_ps(ny), _mm_load_ps(nz)};
      F* dst[3] = {&n.x, &n.y, &n.z};
      for (int r = 0; r < 3; ++r) {
        const float* a = m + 3 * r;
        *dst[r] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(splat(a[0]), nin.x), _mm_mul_ps(splat(a[1]), nin.y)),
                             _mm_mul_ps(splat(a[2]), nin.z));
      }
      n = normalize(n);
    }
    const F3 v = l.local_viewer ? normalize(F3{zero, zero, zero} - p) : F3{zero, zero, one};
    c = splat(l.base);
    const F all = _mm_cmpeq_ps(zero, zero);
    for (int i = 0; i < l.count; ++i) {
      const TnlLighting::Light& li = l.lights[static_cast<size_t>(i)];
      F3 L;
      F scale = one, live = all;
      if (li.kind != LightKind::Directional) {
        const F3 to_light = splat(li.position) - p;
        const F d2 = dot(to_light, to_light);
        const F d = _mm_sqrt_ps(d2);
        const F atten = _mm_add_ps(_mm_add_ps(splat(li.att0), _mm_mul_ps(splat(li.att1), d)), _mm_mul_ps(splat(li.att2), d2));
        live = _mm_and_ps(_mm_cmple_ps(d, splat(li.range)), _mm_andnot_ps(nonfinite(atten), _mm_cmpgt_ps(atten, zero)));
        if (li.kind == LightKind::Spot && dot(li.axis, li.axis) == 0.0f) live = zero;
        L = normalize(to_light);
        scale = _mm_div_ps(one, atten);
        if (li.kind == LightKind::Spot) {
          const F cos_a = max0(_mm_sub_ps(zero, dot(L, splat(li.axis))));
          scale = _mm_mul_ps(pow_live(cos_a, li.falloff, live), scale);
        }
      } else {
        L = splat(li.l_dir);
      }
      const F n_dot_l = dot(n, L);
      const F diff = max0(n_dot_l);
      F3 term;
      if (kBuildSpecular && li.specular_on) {
        const F want = _mm_and_ps(live, l.spec_needs_ndotl ? _mm_cmpgt_ps(n_dot_l, zero) : all);
        const F3 h = (li.kind == LightKind::Directional && !l.local_viewer) ? splat(li.h_dir) : normalize(L + v);
        const F spec = _mm_and_ps(want, pow_live(max0(dot(n, h)), l.shininess, want));
        term = (splat(li.diffuse) * diff + splat(li.specular) * spec) * scale;
      } else {
        term = (splat(li.diffuse) * diff) * scale;
      }
      c = c + masked(live, term);
    }
    c = {clamp01(c.x), clamp01(c.y), clamp01(c.z)};
  } else {
    c = splat(V3{core::clamp01(s.diffuse.x), core::clamp01(s.diffuse.y), core::clamp01(s.diffuse.z)});
  }

  alignas(16) float r[4], g[4], b[4], fog[4] = {}, dist[4] = {};
  _mm_store_ps(r, c.x);
  _mm_store_ps(g, c.y);
  _mm_store_ps(b, c.z);
  if (kBuildFog && s.fog != FogKind::Off) {
    const F d = s.fog_radial ? _mm_sqrt_ps(dot(p, p)) : _mm_sub_ps(zero, p.z);
    const float density = max_nan_lo(s.fog_density, 0.0f);
    F f;
    bool lanes_done = true;
    switch (s.fog) {
      case FogKind::Linear:
        f = s.fog_end == s.fog_start ? _mm_and_ps(_mm_cmpge_ps(d, splat(s.fog_start)), one)
                                     : _mm_mul_ps(_mm_sub_ps(d, splat(s.fog_start)), splat(rcp(s.fog_end - s.fog_start)));
        break;
      case FogKind::Exp:
        f = _mm_sub_ps(one, lanes::exp2(_mm_mul_ps(_mm_sub_ps(zero, _mm_mul_ps(splat(density), d)), splat(1.44269504f))));
        break;
      case FogKind::Exp2: {
        const F rd = _mm_mul_ps(splat(density), d);
        f = _mm_sub_ps(one, lanes::exp2(_mm_mul_ps(_mm_sub_ps(zero, _mm_mul_ps(rd, rd)), splat(1.44269504f))));
        break;
      }
      default:
        f = zero;
        lanes_done = false;
        break;
    }
    _mm_store_ps(dist, d);
    _mm_store_ps(fog, clamp01(f));
    if (!lanes_done)
      for (int i = 0; i < 4; ++i) fog[i] = fog_amount(s, dist[i]);
  }

  for (int i = 0; i < 4; ++i) {
    ClipVertex& o = out[i];
    for (int k = 0; k < 4; ++k) {
      o.clip[k] = clip[k][i];
      o.a[kX + k] = clip32[k][i];
    }
    o.a[kR] = r[i];
    o.a[kG] = g[i];
    o.a[kB] = b[i];
    o.a[kFog] = fog[i];
    o.a[kDist] = dist[i];
  }
}

}  // namespace rg1::core
