// Fog: the amount f (0 = clear, 1 = fog colour) as a function of the eye distance.
#pragma once

#include <glm/glm.hpp>

#include "sim/scene/scene.h"

namespace rg1::golden {

struct FogSetup {
  scene::FogMode mode = scene::FogMode::Off;
  double start = 0.0, end = 1.0, density = 1.0;
  glm::dvec3 color{0.0};
  bool radial = false;
  glm::dvec3 eye{0.0};
  glm::dvec3 back{0.0, 0.0, 1.0};  // the camera's backward axis: eye z = dot(p - eye, back)
};

FogSetup prepare_fog(const scene::Scene& scene);

// The distance fog uses: eye-space |z|, or the eye-space length for radial fog.
double fog_distance(const FogSetup& fog, const glm::dvec3& world_p);

// The fog amount at distance d, in [0, 1]; NaN gives 0 (docs/arithmetic.md, "Fog").
double fog_amount(const FogSetup& fog, double d);

}  // namespace rg1::golden
