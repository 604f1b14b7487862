#include "sim/golden/lighting.h"

#include <cmath>

#include "sim/golden/numeric.h"

namespace rg1::golden {

namespace {

glm::dvec3 clamp01(const glm::dvec3& c) {
  return {golden::clamp01(c.x), golden::clamp01(c.y), golden::clamp01(c.z)};
}

}  // namespace

LightingSetup prepare_lighting(const scene::Scene& scene) {
  LightingSetup s;
  s.enabled = scene.state.lighting;
  s.specular_needs_ndotl = scene.state.specular_needs_ndotl;
  s.local_viewer = scene.state.local_viewer;
  s.global_ambient = scene.global_ambient;
  s.eye = scene.camera.eye;
  s.view_dir = normalize_or_zero(scene.camera.eye - scene.camera.target);
  for (const scene::Light& l : scene.lights) {
    PreparedLight p;
    p.type = l.type;
    p.position = l.position;
    p.to_light = normalize_or_zero(-l.direction);
    p.spot_dir = normalize_or_zero(l.direction);
    p.diffuse = l.diffuse;
    p.specular = l.specular;
    p.range = l.range;
    p.att0 = l.att0;
    p.att1 = l.att1;
    p.att2 = l.att2;
    p.falloff = max0(l.spot_falloff);
    s.lights.push_back(p);
  }
  return s;
}

glm::dvec3 shade(const LightingSetup& s, const scene::Material& m, const glm::dvec3& p,
                 const glm::dvec3& n) {
  if (!s.enabled) return clamp01(m.diffuse);

  const glm::dvec3 v = s.local_viewer ? normalize_or_zero(s.eye - p) : s.view_dir;
  const double shininess = max0(m.shininess);
  glm::dvec3 c = m.emissive + m.ambient * s.global_ambient;

  for (const PreparedLight& l : s.lights) {
    glm::dvec3 to_light = l.to_light;
    double atten = 1.0;
    double spot = 1.0;
    if (l.type != scene::LightType::Directional) {
      const glm::dvec3 dv = l.position - p;
      const double d = std::sqrt(glm::dot(dv, dv));
      if (d > l.range) continue;
      to_light = normalize_or_zero(dv);
      atten = l.att0 + l.att1 * d + l.att2 * d * d;
      // A non-positive or non-finite attenuation would flip or blow up the light: it
      // contributes nothing instead (contract, "attenuation").
      if (!(atten > 0.0) || !std::isfinite(atten)) continue;
      if (l.type == scene::LightType::Spot) {
        if (l.spot_dir == glm::dvec3(0.0)) continue;
        spot = pow_rule(max0(-glm::dot(to_light, l.spot_dir)), l.falloff);
      }
    }
    const double ndotl = glm::dot(n, to_light);
    const glm::dvec3 diffuse = max0(ndotl) * (m.diffuse * l.diffuse);
    glm::dvec3 specular(0.0);
    if (!s.specular_needs_ndotl || ndotl > 0.0) {
      const glm::dvec3 h = normalize_or_zero(to_light + v);
      specular = pow_rule(max0(glm::dot(n, h)), shininess) * (m.specular * l.specular);
    }
    c += spot * (diffuse + specular) / atten;
  }
  return clamp01(c);
}

}  // namespace rg1::golden
