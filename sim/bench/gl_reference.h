// The scene through Mesa's fixed-function pipeline (OSMesa, llvmpipe), as the benchmark's
// yardstick: the same meshes, matrices, light, materials and render state the scene player
// hands the chip, expressed in legacy GL 1.x calls.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/compare/image.h"
#include "sim/scene/scene.h"

namespace rg1::bench {

// One OSMesa context for the process. Gallium picks its driver from GALLIUM_DRIVER and llvmpipe
// reads LP_NUM_THREADS when the screen is made, so the constructor sets both before creating the
// context; a second instance in the same process would get the first one's driver and threads.
// `driver` is "llvmpipe" (the JIT rasterizer, lp_threads workers; 0 draws on the calling thread)
// or "softpipe" (Mesa's reference rasterizer: no JIT, always on the calling thread).
class GlReference {
 public:
  // Throws std::runtime_error if OSMesa cannot create the context or the scene needs what the
  // reference cannot express (Z24/Z32F depth is rounded to the 16-bit buffer, anti-aliasing is
  // ignored: both leave the work per frame about the same, and the demo uses neither).
  GlReference(const scene::Scene& s, int lp_threads = 1, const std::string& driver = "llvmpipe");
  ~GlReference();
  GlReference(const GlReference&) = delete;
  GlReference& operator=(const GlReference&) = delete;

  // Meshes into buffer objects; once per run.
  void upload();
  // Clears, sets the state, draws every object, glFinish: the same work as ScenePlayer::frame.
  void frame(int f);
  // The colour buffer after the last frame, RGBA8, row 0 at the top (as the chip's capture).
  Image image() const;
  // Samples that passed the depth test in one frame, from an occlusion query (GL 1.5). Not for
  // timed loops: the query's result read stalls the pipeline.
  uint64_t samples_passed(int f);

  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  // Threads of this process whose name starts with "llvmpipe-": the rasterizer workers.
  static int llvmpipe_threads();

 private:
  struct GpuMesh {
    unsigned vbo = 0, ibo = 0;
    int count = 0;
    bool u32 = false;
  };
  void draw_objects(int f);

  const scene::Scene& s_;
  void* ctx_ = nullptr;  // OSMesaContext; kept opaque so users do not need the GL headers
  std::vector<uint8_t> color_;
  std::vector<GpuMesh> meshes_;
};

}  // namespace rg1::bench
