// The scene's matrices, in double. Both the driver and the golden model start from these, so the
// chip and the reference can only differ in arithmetic, never in convention.
#include <glm/gtc/matrix_transform.hpp>

#include "sim/scene/scene.h"

namespace rg1::scene {

glm::dmat4 model_matrix(const Transform& t, int frame) {
  if (t.has_matrix) return t.matrix;
  const glm::dvec3 deg = t.rotate_deg + static_cast<double>(frame) * t.spin_deg_per_frame;
  const glm::dvec3 rad = glm::radians(deg);
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), t.translate);
  // Applied to a vertex right to left: scale, then x, y, z rotations, then translation.
  m = glm::rotate(m, rad.z, glm::dvec3(0.0, 0.0, 1.0));
  m = glm::rotate(m, rad.y, glm::dvec3(0.0, 1.0, 0.0));
  m = glm::rotate(m, rad.x, glm::dvec3(1.0, 0.0, 0.0));
  return glm::scale(m, t.scale);
}

glm::dmat4 view_matrix(const Camera& c) { return glm::lookAtRH(c.eye, c.target, c.up); }

glm::dmat4 projection_matrix(const Camera& c, const Viewport& v) {
  const double aspect = static_cast<double>(v.width) / static_cast<double>(v.height);
  // _ZO: depth 0 at near and w at far, as D3D and the chip's Z buffer expect, whatever GLM's
  // default clip convention (GLM_FORCE_DEPTH_ZERO_TO_ONE) is.
  if (c.orthographic) {
    const double h = c.ortho_height * 0.5;
    const double w = h * aspect;
    return glm::orthoRH_ZO(-w, w, -h, h, c.near_plane, c.far_plane);
  }
  return glm::perspectiveRH_ZO(glm::radians(c.fov_y_deg), aspect, c.near_plane, c.far_plane);
}

}  // namespace rg1::scene
