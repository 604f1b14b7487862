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

// Lit colour, each channel in [0, 1]. The definition; light_vertex(TnlLighting, ...) below is
// the same function with the draw's constants taken out of the vertex loop.
V3 light_vertex(const TnlState& s, V3 p_eye, V3 n_eye);

// What the lighting formula takes from the state alone, computed once per draw by the very
// binary32 operations light_vertex() performs at every vertex, so the lit colour is the same bit
// for bit (Tnl.PreparedLightingMatchesTheDefinition): material ⊗ light products, a directional
// light's L (and H for an infinite viewer), the spot axis, the clamped exponents.
struct TnlLighting {
  struct Light {
    LightKind kind = LightKind::Directional;
    V3 position;
    V3 l_dir, h_dir;  // directional: L, and H when the viewer is infinite
    V3 axis;          // spot: normalize(direction); zero contributes nothing
    V3 diffuse, specular;  // material ⊗ light
    // False when the material ⊗ light specular is zero and the exponent is below 128: then the
    // specular term is a zero whatever pow gives (a finite value, see tnl.cpp), so it is skipped.
    bool specular_on = true;
    float att0 = 1, att1 = 0, att2 = 0, range = 0, falloff = 0;
  };
  V3 base;  // emissive + ambient ⊗ global ambient
  float shininess = 0;
  bool spec_needs_ndotl = true, local_viewer = true;
  int count = 0;  // enabled lights, in index order
  std::array<Light, 8> lights{};
};
TnlLighting prepare_lighting(const TnlState& s);
// n_eye as transform_and_light() passes it, out of normalize() (the pow skip relies on it).
V3 light_vertex(const TnlLighting& l, V3 p_eye, V3 n_eye);

// T&L of one vertex: the definition, and the same with the draw's lighting constants prepared.
ClipVertex transform_and_light(const TnlState& s, const VertexIn& v);
ClipVertex transform_and_light(const TnlState& s, const TnlLighting& l, const VertexIn& v);

// The prepared transform_and_light() of four vertices at once, out[i] the same bits as
// transform_and_light(s, l, in[i]): the same binary32 (and binary64 position) operations in the
// same order, each lane a vertex, in SSE2 (tnl_lanes.cpp, Tnl.LanesMatchTheDefinition). `l` is
// prepare_lighting(s).
void transform_and_light4(const TnlState& s, const TnlLighting& l, const VertexIn in[4], ClipVertex out[4]);

}  // namespace rg1::core
