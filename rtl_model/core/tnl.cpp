#include "rtl_model/core/tnl.h"

#include "rtl_model/core/features.h"

namespace rg1::core {

namespace {

V3 clamp01(V3 c) { return {core::clamp01(c.x), core::clamp01(c.y), core::clamp01(c.z)}; }

// One light's contribution (diffuse + specular, times spot / Atten), or zero.
V3 light_term(const TnlState& s, const LightState& l, V3 p, V3 n, V3 v) {
  V3 L;
  float scale = 1.0f;  // spot / Atten
  if (l.kind == LightKind::Directional) {
    L = normalize(V3{} - l.direction);
  } else {
    const V3 to_light = l.position - p;
    const float d2 = dot(to_light, to_light);
    const float d = __builtin_sqrtf(d2);
    if (!(d <= l.range)) return {};
    const float atten = (l.att0 + l.att1 * d) + l.att2 * d2;
    if (!(atten > 0.0f) || !is_finite(atten)) return {};
    L = normalize(to_light);
    scale = rcp(atten);
    if (l.kind == LightKind::Spot) {
      const V3 axis = normalize(l.direction);
      if (dot(axis, axis) == 0.0f) return {};
      const float cos_a = max_nan_lo(0.0f - dot(L, axis), 0.0f);
      scale = pow_core(cos_a, max_nan_lo(l.falloff, 0.0f)) * scale;
    }
  }
  const float n_dot_l = dot(n, L);
  const float diff = max_nan_lo(n_dot_l, 0.0f);
  float spec = 0.0f;
  if (n_dot_l > 0.0f || !s.spec_needs_ndotl) {
    const V3 h = normalize(L + v);
    spec = pow_core(max_nan_lo(dot(n, h), 0.0f), max_nan_lo(s.shininess, 0.0f));
  }
  const V3 term = (s.diffuse * l.diffuse) * diff + (s.specular * l.specular) * spec;
  return term * scale;
}

// Row r of m times v in binary64, in the order of mul(M4, V4).
double row_dot(const M4& m, int r, const double v[4]) {
  const float* a = &m.m[4 * r];
  return ((static_cast<double>(a[0]) * v[0] + static_cast<double>(a[1]) * v[1]) + static_cast<double>(a[2]) * v[2]) +
         static_cast<double>(a[3]) * v[3];
}

}  // namespace

float round_to_binary32_sat(double v) {
  constexpr double kMax = 3.4028234663852886e38;  // FLT_MAX
  if (v > kMax) return v == __builtin_inf() ? __builtin_inff() : 3.4028234663852886e38f;
  if (v < -kMax) return v == -__builtin_inf() ? -__builtin_inff() : -3.4028234663852886e38f;
  return static_cast<float>(v);
}

void clip_position(const M4& modelview, const M4& projection, V3 p, double out[4]) {
  const double obj[4] = {p.x, p.y, p.z, 1.0};
  double eye[4];
  for (int r = 0; r < 4; ++r) eye[r] = row_dot(modelview, r, obj);
  for (int r = 0; r < 4; ++r) out[r] = row_dot(projection, r, eye);
}

float fog_amount(FogKind kind, float start, float end, float density, float d) {
  // A negative density would make exp2 fog grow with distance after squaring: taken as 0.
  density = max_nan_lo(density, 0.0f);
  float f = 0.0f;
  switch (kind) {
    case FogKind::Off:
      return 0.0f;
    case FogKind::Linear:
      if (end == start) {
        f = d >= start ? 1.0f : 0.0f;  // a step at d = start
      } else {
        f = (d - start) * rcp(end - start);
      }
      break;
    case FogKind::Exp:
      f = 1.0f - exp_core(0.0f - density * d);
      break;
    case FogKind::Exp2: {
      const float rd = density * d;
      f = 1.0f - exp_core(0.0f - rd * rd);
      break;
    }
  }
  return core::clamp01(f);
}

V3 light_vertex(const TnlState& s, V3 p, V3 n) {
  const V3 v = s.local_viewer ? normalize(V3{} - p) : V3{0.0f, 0.0f, 1.0f};
  V3 c = s.emissive + s.ambient * s.global_ambient;
  for (uint32_t i = 0; i < s.lights.size(); ++i) {
    if ((s.light_mask >> i) & 1u) c = c + light_term(s, s.lights[i], p, n, v);
  }
  return clamp01(c);
}

TnlLighting prepare_lighting(const TnlState& s) {
  TnlLighting p;
  p.base = s.emissive + s.ambient * s.global_ambient;
  p.shininess = max_nan_lo(s.shininess, 0.0f);
  p.spec_needs_ndotl = s.spec_needs_ndotl;
  p.local_viewer = s.local_viewer;
  for (uint32_t i = 0; i < s.lights.size(); ++i) {
    if (!((s.light_mask >> i) & 1u)) continue;
    const LightState& l = s.lights[i];
    TnlLighting::Light& o = p.lights[static_cast<size_t>(p.count++)];
    o.kind = l.kind;
    o.position = l.position;
    o.l_dir = normalize(V3{} - l.direction);
    o.h_dir = normalize(o.l_dir + V3{0.0f, 0.0f, 1.0f});
    o.axis = normalize(l.direction);
    o.diffuse = s.diffuse * l.diffuse;
    o.specular = s.specular * l.specular;
    // pow_core(x, y) with x = max(n·H, 0) < 2 and 0 <= y < 128 is finite (y·log2 x < 128): n
    // and H come out of normalize(), at most √1.5 long even where v·v is a denormal. So
    // specular ⊗ pow is a zero of some sign; adding it changes at most the sign of a zero, which
    // the final clamp01 makes +0 either way, and a NaN or infinite attenuation scale gives NaN
    // with or without it.
    o.specular_on = !(o.specular.x == 0.0f && o.specular.y == 0.0f && o.specular.z == 0.0f && p.shininess < 128.0f);
    o.att0 = l.att0;
    o.att1 = l.att1;
    o.att2 = l.att2;
    o.range = l.range;
    o.falloff = max_nan_lo(l.falloff, 0.0f);
  }
  return p;
}

namespace {

// light_term() with the per-draw constants of TnlLighting, split at its pows so that one vertex's
// pows (specular, spot falloff) run side by side in pow_core4's lanes: the same operations in the
// same order, with each pow's argument and exponent recorded instead of evaluated on the spot.
struct PendingLight {  // every field written by light_pending(): no per-vertex zeroing of eight
  V3 L;
  float scale, diff;
  bool none;  // light_term() returned zero
  int spot_pow, spec_pow;  // index into the pow batch, -1 for none
};

struct PowBatch {
  float x[16], y[16], r[16];
  int count = 0;
  int add(float xv, float yv) {
    x[count] = xv;
    y[count] = yv;
    return count++;
  }
  void run() {
    if (count == 1) {  // one pow (a single specular light): a lane step would cost more
      r[0] = pow_core(x[0], y[0]);
      return;
    }
    for (int i = count; i % 4 != 0; ++i) x[i] = y[i] = 1.0f;  // padding, results unused
    for (int i = 0; i < count; i += 4) pow_core4(&x[i], &y[i], &r[i]);
  }
};

void light_pending(const TnlLighting& s, const TnlLighting::Light& l, V3 p, V3 n, V3 v, PendingLight& o,
                   PowBatch& pows) {
  o.scale = 1.0f;
  o.diff = 0.0f;
  o.none = false;
  o.spot_pow = o.spec_pow = -1;
  if (l.kind != LightKind::Directional) {
    const V3 to_light = l.position - p;
    const float d2 = dot(to_light, to_light);
    const float d = __builtin_sqrtf(d2);
    const float atten = (l.att0 + l.att1 * d) + l.att2 * d2;
    if (!(d <= l.range) || !(atten > 0.0f) || !is_finite(atten) ||
        (l.kind == LightKind::Spot && dot(l.axis, l.axis) == 0.0f)) {
      o.none = true;
      return;
    }
    o.L = normalize(to_light);
    o.scale = rcp(atten);
    if (l.kind == LightKind::Spot) o.spot_pow = pows.add(max_nan_lo(0.0f - dot(o.L, l.axis), 0.0f), l.falloff);
  } else {
    o.L = l.l_dir;
  }
  const float n_dot_l = dot(n, o.L);
  o.diff = max_nan_lo(n_dot_l, 0.0f);
  if (kBuildSpecular && l.specular_on && (n_dot_l > 0.0f || !s.spec_needs_ndotl)) {
    const V3 h = (l.kind == LightKind::Directional && !s.local_viewer) ? l.h_dir : normalize(o.L + v);
    o.spec_pow = pows.add(max_nan_lo(dot(n, h), 0.0f), s.shininess);
  }
}

V3 light_finish(const TnlLighting::Light& l, const PendingLight& o, const PowBatch& pows) {
  if (o.none) return {};
  const float scale = o.spot_pow >= 0 ? pows.r[o.spot_pow] * o.scale : o.scale;
  if (!kBuildSpecular || !l.specular_on) return (l.diffuse * o.diff) * scale;
  const float spec = o.spec_pow >= 0 ? pows.r[o.spec_pow] : 0.0f;
  return (l.diffuse * o.diff + l.specular * spec) * scale;
}

}  // namespace

V3 light_vertex(const TnlLighting& s, V3 p, V3 n) {
  const V3 v = s.local_viewer ? normalize(V3{} - p) : V3{0.0f, 0.0f, 1.0f};
  PendingLight pending[8];  // no initialiser: light_pending() writes each one it uses
  PowBatch pows;
  for (int i = 0; i < s.count; ++i) light_pending(s, s.lights[static_cast<size_t>(i)], p, n, v, pending[i], pows);
  pows.run();
  V3 c = s.base;
  for (int i = 0; i < s.count; ++i) c = c + light_finish(s.lights[static_cast<size_t>(i)], pending[i], pows);
  return clamp01(c);
}

namespace {

// T&L of one vertex; `lit` null lights by the definition.
ClipVertex tnl_vertex(const TnlState& s, const TnlLighting* lit, const VertexIn& in) {
  const V4 p4 = mul(s.modelview, V4{in.position.x, in.position.y, in.position.z, 1.0f});
  const V3 p{p4.x, p4.y, p4.z};
  ClipVertex out;
  // Lighting keeps the binary32 eye position p; the clipper reads the 53-bit clip position and
  // setup its binary32 rounding (saturated: only the clipper's output reaches setup, and that
  // lies inside the frustum and the guard band).
  clip_position(s.modelview, s.projection, in.position, out.clip);
  for (int k = 0; k < 4; ++k) out.a[kX + k] = round_to_binary32_sat(out.clip[k]);
  V3 c = s.diffuse;
  if (kBuildLighting && s.lighting) {
    const V3 n = normalize(mul(s.normal_matrix, in.normal));
    c = lit ? light_vertex(*lit, p, n) : light_vertex(s, p, n);
  } else {
    c = clamp01(c);
  }
  out.a[kR] = c.x;
  out.a[kG] = c.y;
  out.a[kB] = c.z;
  if (kBuildFog && s.fog != FogKind::Off) {
    // Eye depth is signed (positive in front) so that the clipper's interpolation across the
    // eye plane stays exact; for every visible point it equals |z|.
    const float d = s.fog_radial ? __builtin_sqrtf(dot(p, p)) : 0.0f - p.z;
    out.a[kDist] = d;
    out.a[kFog] = fog_amount(s, d);
  }
  return out;
}

}  // namespace

ClipVertex transform_and_light(const TnlState& s, const VertexIn& in) { return tnl_vertex(s, nullptr, in); }

ClipVertex transform_and_light(const TnlState& s, const TnlLighting& l, const VertexIn& in) {
  return tnl_vertex(s, &l, in);
}

}  // namespace rg1::core
