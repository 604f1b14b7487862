#include "sim/golden/fog.h"

#include <cmath>

#include "sim/golden/numeric.h"

namespace rg1::golden {

FogSetup prepare_fog(const scene::Scene& scene) {
  FogSetup f;
  f.mode = scene.fog.mode;
  f.start = scene.fog.start;
  f.end = scene.fog.end;
  f.density = scene.fog.density;
  f.color = scene.fog.color;
  f.radial = scene.fog.radial;
  f.eye = scene.camera.eye;
  f.back = normalize_or_zero(scene.camera.eye - scene.camera.target);
  return f;
}

double fog_distance(const FogSetup& fog, const glm::dvec3& world_p) {
  const glm::dvec3 rel = world_p - fog.eye;
  if (fog.radial) return std::sqrt(glm::dot(rel, rel));
  // Signed eye depth, positive in front of the eye: |z| for everything visible, and linear, so
  // interpolating it across a vertex behind the eye stays exact (docs/arithmetic.md, Fog).
  return -glm::dot(rel, fog.back);
}

double fog_amount(const FogSetup& fog, double d) {
  double f = 0.0;
  switch (fog.mode) {
    case scene::FogMode::Off:
      return 0.0;
    case scene::FogMode::Linear:
      // start == end would divide by zero: the limit of the ramp is a step at d = start.
      // start > end is taken literally: a falling ramp (fog near the eye, clear far away).
      if (fog.start == fog.end) {
        f = d >= fog.start ? 1.0 : 0.0;
      } else {
        f = (d - fog.start) / (fog.end - fog.start);
      }
      break;
    case scene::FogMode::Exp:
      // A negative density (or NaN) is taken as 0, as negative exponents are in lighting;
      // otherwise exp2 would square the sign away and exp would give a negative amount.
      f = 1.0 - std::exp(-max0(fog.density) * d);
      break;
    case scene::FogMode::Exp2: {
      const double rd = max0(fog.density) * d;
      f = 1.0 - std::exp(-(rd * rd));
      break;
    }
  }
  return clamp01(f);
}

}  // namespace rg1::golden
