// The lecture's lighting equation, evaluated in world space in double.
//
// The chip lights in eye space; lighting in world space keeps the golden model independent of
// the driver's view transform of the lights (the two agree because the view matrix is rigid).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "sim/scene/scene.h"

namespace rg1::golden {

struct PreparedLight {
  scene::LightType type = scene::LightType::Directional;
  glm::dvec3 position{0.0};
  glm::dvec3 to_light{0.0};  // directional: unit vector towards the light, normalize(-direction)
  glm::dvec3 spot_dir{0.0};  // spot: unit vector the way the spot points, or 0 if it has none
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
  double range = 0.0;
  double att0 = 1.0, att1 = 0.0, att2 = 0.0;
  double falloff = 0.0;  // already clamped to >= 0
};

struct LightingSetup {
  bool enabled = true;
  bool specular_needs_ndotl = true;
  bool local_viewer = true;
  glm::dvec3 global_ambient{0.0};
  glm::dvec3 eye{0.0};       // local viewer: V = normalize(eye - p)
  glm::dvec3 view_dir{0.0};  // infinite viewer: the camera's backward axis in world space
  std::vector<PreparedLight> lights;
};

LightingSetup prepare_lighting(const scene::Scene& scene);

// The colour of a surface point p (world space) with unit (or zero) normal n, clamped to [0,1]
// once after the sum, NaN channels 0. With lighting off it is the material's diffuse colour.
glm::dvec3 shade(const LightingSetup& setup, const scene::Material& m, const glm::dvec3& p,
                 const glm::dvec3& n);

}  // namespace rg1::golden
