// The driver's client for a scene: turns the scene description into driver calls (the
// "high-level context" of docs/architecture.md). Matrices and light positions are computed in
// double here and rounded to float32 once, as a real driver would hand them to the chip.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "driver/device.h"
#include "sim/scene/scene.h"

namespace rg1::render {

class ScenePlayer {
 public:
  ScenePlayer(const scene::Scene& s, driver::Device& dev);
  // Framebuffer layout and the upload of every mesh an object draws; once per run. A mesh that
  // does not fit throws MeshOutOfMemory.
  void upload();
  // Clears, draws every object and swaps.
  void frame(int f);

 private:
  const scene::Scene& s_;
  driver::Device& dev_;
  std::vector<std::optional<driver::MeshBuffer>> meshes_;  // by Scene::meshes index; empty: drawn by no object
};

// A mesh the board's memory cannot hold, with where the scene defines it: the driver knows
// buffers, not scene files, so the player adds the place (rg1 render reports the error there).
struct MeshOutOfMemory : driver::OutOfMemory {
  MeshOutOfMemory(const driver::OutOfMemory& e, const scene::Mesh& m)
      : driver::OutOfMemory(e), defined_at(m.defined_at), defined_as(m.defined_as) {}
  scene::SourcePos defined_at;
  std::string defined_as;
};

driver::FramebufferConfig framebuffer_config(const scene::Scene& s);
// The chip's vertex layout: position xyz then normal xyz, float32, interleaved (VB_BASE).
std::vector<float> interleave_vertices(const scene::Mesh& m);
uint32_t clear_depth_value(const scene::Scene& s);

}  // namespace rg1::render
