// Transform and lighting: one vertex in, one clip-space vertex with colour and fog out.
// Plain C++ (no SystemC), float32 arithmetic in the order of docs/arithmetic.md.
#pragma once

#include <array>
#include <cstdint>

#include "rtl_model/core/vec.h"

namespace rg1::core {

enum class LightKind : uint8_t { Directional = 0, Point = 1, Spot = 2 };
enum class FogKind : uint8_t { Off = 0, Linear = 1, Exp = 2, Exp2 = 3 };

struct LightState {
  LightKind kind = LightKind::Directional;
  V3 position;   // eye space
  V3 direction;  // eye space: travel direction (directional) or spot axis
  V3 diffuse, specular;
  float att0 = 1, att1 = 0, att2 = 0;
  float range = 1e30f;
  float falloff = 0;
};

struct TnlState {
  M4 modelview, projection;
  M3 normal_matrix;
  V3 global_ambient;
  V3 emissive, ambient, diffuse, specular;
  float shininess = 0;
  bool lighting = true;
  bool spec_needs_ndotl = true;
  bool local_viewer = true;
  uint32_t light_mask = 0;
  std::array<LightState, 8> lights{};
  FogKind fog = FogKind::Off;
  bool fog_radial = false;
  float fog_start = 0, fog_end = 1, fog_density = 1;
};

// Attributes of a vertex after T&L, in the order the clipper interpolates them. a[kX..kW] is
// the clip position rounded to binary32, which setup reads; `clip` is the same position as the
// 53-bit position path computes it (docs/arithmetic.md, Transform: position path), which the
// clipper reads, so that the near and far offsets of a vertex 10^7 away survive.
enum Attr : int { kX, kY, kZ, kW, kR, kG, kB, kFog, kDist, kAttrCount };
struct ClipVertex {
  float a[kAttrCount] = {};
  double clip[4] = {};  // x, y, z, w
};

// The position path: clip = P * (MV * p) in binary64 from the binary32 registers and position
// (every product of two binary32 values exact, each sum rounded once to binary64).
// binary64 to binary32, round to nearest even, a finite value beyond the range saturating to
// +-FLT_MAX (NaN and Inf stay).
float round_to_binary32_sat(double v);

void clip_position(const M4& modelview, const M4& projection, V3 p, double out[4]);

struct VertexIn {
  V3 position;
  V3 normal;
};

// Fog amount f (0 = clear, 1 = all fog) at eye distance d; NaN gives 0. The per-pixel fog
// unit evaluates the same function, so it takes the parameters on their own too.
float fog_amount(FogKind kind, float start, float end, float density, float d);
inline float fog_amount(const TnlState& s, float d) {
  return fog_amount(s.fog, s.fog_start, s.fog_end, s.fog_density, d);
}

// Lit colour, each channel in [0, 1].
V3 light_vertex(const TnlState& s, V3 p_eye, V3 n_eye);

ClipVertex transform_and_light(const TnlState& s, const VertexIn& v);

}  // namespace rg1::core
