// The golden model: an independent double-precision reference renderer.
//
// It reads the Scene (never the chip's register stream) so a driver bug shows as a mismatch
// instead of being reproduced on both sides, and it shares no code with rtl_model/.
//
//   Mode::Spec   follows every row of docs/arithmetic.md with doubles where the chip has
//                floats: 1/16 px snap, top-left rule, centres at +0.5, culling on snapped
//                positions, near/far/guard-band clipping, 8.8 vertex attributes evaluated as
//                exact planes with the contract's output rounding, Z16/Z24 quantisation, the
//                fog blend and colour write of the contract, the sample patterns and resolve
//                of its "Supersampling" section.
//   Mode::Ideal  no snapping, perspective-correct attributes, depth and colour in double, and
//                by default a dense jittered-stratified sample pattern; the only quantisation
//                is the final 8-bit output.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "sim/compare/image.h"
#include "sim/scene/scene.h"

namespace rg1::golden {

enum class Mode { Spec, Ideal };

// Overrides of the scene's render state, so one scene can be rendered in every configuration
// of the quality table. An unset field takes the scene's value, except where noted for Ideal.
struct Options {
  Mode mode = Mode::Spec;
  std::optional<scene::Shading> shading;
  // Ideal mode: unset means the dense reference (ideal_samples_per_axis^2 jittered-stratified
  // samples per pixel); set means that pattern's sample positions, unsnapped.
  std::optional<scene::AAMode> aa;
  // Ideal mode: unset means exact (double) depth; set quantises each sample's exact depth.
  std::optional<scene::DepthFormat> depth;
  // Ideal mode: unset means 8 bits per channel; set applies that format to the resolved pixel.
  std::optional<scene::ColorFormat> color;
  std::optional<bool> dither;  // RGB565 only
  std::optional<bool> fog_per_pixel;
  int ideal_samples_per_axis = 8;  // clamped to [1, 64]
  bool want_linear_rgb = false;    // fill Result::linear_rgb
};

// Work counts, by the stage that dropped the work.
struct Counts {
  int64_t triangles_in = 0;     // index triples submitted
  int64_t nonfinite = 0;        // NaN/Inf in a clip-space coordinate (or a bad index): dropped
  int64_t clip_rejected = 0;    // outside one clip plane, or nothing left after clipping
  int64_t clipped = 0;          // needed real clipping (then counted per fan piece below)
  int64_t setup_triangles = 0;  // triangles (fan pieces) that reached setup
  int64_t back = 0;             // culled by facing (back faces, or front faces for cull=Front)
  int64_t zero_area = 0;        // zero signed area (after snapping in Spec mode)
  int64_t offscreen = 0;        // bounding box misses the viewport
  int64_t rasterized = 0;       // triangles that went on to the sample loops
  int64_t samples_covered = 0;  // sample positions inside a triangle, summed over all samples
  int64_t pixels_drawn = 0;     // fragments that passed the depth test and were written
};

struct Result {
  Image image;
  // Window z of the visible surface per pixel (row-major), NaN where nothing was drawn. Spec
  // mode gives the stored depth divided by the format's full scale (Z16: value / 65535), so
  // `depth * 65535` is the exact Z16 integer. Only for one-sample patterns; empty otherwise.
  std::vector<double> depth;
  // 1 per pixel where two surfaces were within the visibility tolerance of each other (spec
  // mode, Z16 and Z24, one-sample patterns; empty otherwise): the chip may show either.
  std::vector<uint8_t> ambiguous;
  // 1 per pixel where the geometry leaves coverage open (spec mode, every sample pattern; empty
  // in ideal mode): one of the pixel's samples lies within the snap error of a triangle edge
  // (the edge's ends moved by one 1/16-pixel step could move it across the sample) and that
  // triangle's fragment could be visible there. The chip may draw such a pixel either way.
  std::vector<uint8_t> edge;
  // RGB per pixel in [0, 1] before the final 8-bit rounding and the output colour format
  // (Spec mode: the resolved 8-bit sample values / 255), when Options::want_linear_rgb.
  std::vector<float> linear_rgb;
  Counts counts;
  double wall_seconds = 0.0;
};

// The matrices of one frame: view, projection and one model matrix per scene object.
struct FrameMatrices {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  std::vector<glm::dmat4> model;
};

// The scene's own matrices for `frame` (rg1::scene::model_matrix / view_matrix /
// projection_matrix), so the golden derives the matrices the way the chip path does.
FrameMatrices frame_matrices(const scene::Scene& scene, int frame);

// Renders frame `frame` of the scene.
Result render(const scene::Scene& scene, const Options& opt, int frame = 0);

// The same with explicit matrices (the model matrices in object order). Lighting, fog and the
// viewer still come from the scene's camera, lights and state.
Result render(const scene::Scene& scene, const Options& opt, const FrameMatrices& matrices);

}  // namespace rg1::golden
