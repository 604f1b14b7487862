// The entry points that take the scene's own matrices. Kept apart from golden.cpp so a program
// that passes its own FrameMatrices does not need rg1_scene's matrix functions.
#include "sim/golden/golden.h"

namespace rg1::golden {

FrameMatrices frame_matrices(const scene::Scene& scene, int frame) {
  FrameMatrices m;
  m.view = scene::view_matrix(scene.camera);
  m.projection = scene::projection_matrix(scene.camera, scene.viewport);
  m.model.reserve(scene.objects.size());
  for (const scene::Object& o : scene.objects) m.model.push_back(scene::model_matrix(o.transform, frame));
  return m;
}

Result render(const scene::Scene& scene, const Options& opt, int frame) {
  return render(scene, opt, frame_matrices(scene, frame));
}

}  // namespace rg1::golden
