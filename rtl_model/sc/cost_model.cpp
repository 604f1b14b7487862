#include "rtl_model/sc/cost_model.h"

namespace rg1::sc {

namespace {
bool nonzero(const core::V3& v) { return v.x != 0.0f || v.y != 0.0f || v.z != 0.0f; }
}  // namespace

uint32_t vertex_cycles(const CostParams& p, const core::TnlState& s) {
  uint32_t c = p.tnl_per_vertex;
  if (s.fog != core::FogKind::Off) c += p.tnl_per_fog;
  if (!s.lighting) return c;
  const bool specular = nonzero(s.specular);
  for (uint32_t n = 0; n < s.lights.size(); ++n) {
    if (!(s.light_mask & (1u << n))) continue;
    const core::LightState& l = s.lights[n];
    switch (l.kind) {
      case core::LightKind::Directional: c += p.tnl_per_directional; break;
      case core::LightKind::Point: c += p.tnl_per_point; break;
      case core::LightKind::Spot: c += p.tnl_per_spot; break;
    }
    if (specular && nonzero(l.specular)) c += p.tnl_per_specular;
  }
  return c;
}

uint64_t tnl_cycles(const CostParams& p, const chip::TriangleWork& t, uint32_t per_vertex) {
  return uint64_t{p.tnl_per_index} * t.indices + uint64_t{per_vertex} * t.shaded;
}

uint64_t clip_cycles(const CostParams& p, const chip::TriangleWork& t) {
  if (!t.assembled) return 0;
  return p.setup_per_triangle + (t.clipped ? uint64_t{p.setup_per_clipped} : 0);
}

uint64_t setup_cycles(const CostParams& p, const chip::TriangleWork& t, int planes) {
  if (!t.assembled) return 0;
  uint64_t c = clip_cycles(p, t);
  c += uint64_t{p.setup_per_piece} * t.pieces;
  c += (uint64_t{p.setup_per_survivor} + uint64_t{p.setup_per_plane} * static_cast<uint64_t>(planes)) * t.rasterized;
  return c;
}

}  // namespace rg1::sc
