// Sample patterns (docs/arithmetic.md, "Supersampling").
//
// A pattern is a list of layers; a layer is one sample per grid cell, a full-resolution buffer
// of its own. Rendering one layer at a time keeps memory at one layer whatever the sample count.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "sim/scene/scene.h"

namespace rg1::golden {

struct SampleLayer {
  int nx = 0, ny = 0;  // cells across and down: the viewport
  // Pattern layers: the sample of cell (i, j) is at (16 i + ox16, 16 j + oy16) in 1/16 pixel.
  int ox16 = 8, oy16 = 8;
  // The dense reference: stratum (sx, sy) of an n x n grid, jittered per cell by a fixed hash.
  bool stratified = false;
  int sx = 0, sy = 0, n = 1;
  int weight = 1;             // resolve weight (numerator)
  bool corner_splat = false;  // quincunx corner: read by the pixel and its left/upper neighbours
};

struct SamplePattern {
  std::vector<SampleLayer> layers;
  int weight_den = 1;  // sum of the weights every pixel receives
};

// The sample offsets (1/16 pixel from the pixel's top-left corner) of a mode; quincunx lists
// its centre and its corner sample. Random takes the scene's jitter table (clamped to 0..15;
// an empty table gives the 1x sample).
std::vector<glm::ivec2> pattern_offsets(scene::AAMode mode, const std::vector<glm::ivec2>& jitter);

SamplePattern make_pattern(scene::AAMode mode, const std::vector<glm::ivec2>& jitter, int width,
                           int height);
SamplePattern make_stratified(int n, int width, int height);

// The jitter of cell (i, j) in stratum (sx, sy), each coordinate in [0, 1): a fixed hash, so the
// reference is deterministic.
glm::dvec2 stratified_jitter(int i, int j, int sx, int sy);

// Sample position of cell (i, j) in pixels (double).
inline glm::dvec2 sample_position(const SampleLayer& l, int i, int j) {
  if (l.stratified) {
    const glm::dvec2 u = stratified_jitter(i, j, l.sx, l.sy);
    return {i + (l.sx + u.x) / l.n, j + (l.sy + u.y) / l.n};
  }
  return {i + l.ox16 / 16.0, j + l.oy16 / 16.0};
}

}  // namespace rg1::golden
