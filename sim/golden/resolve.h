// Resolve: the weighted sum of a pixel's samples, and the final output conversion.
#pragma once

#include <vector>

#include "sim/compare/image.h"
#include "sim/golden/raster.h"
#include "sim/golden/samples.h"

namespace rg1::golden {

struct Accumulator {
  int width = 0, height = 0;
  std::vector<double> sum;  // 3 per pixel: the weighted sum of the sample colours
};

void accumulator_init(Accumulator& acc, int width, int height);

// Adds a finished layer, each sample with the layer's weight; a quincunx pixel adds the four
// corner samples around it (clamped to the last column and row).
void accumulate(const SampleLayer& layer, const LayerBuffers& buf, Accumulator& acc);
// The same for the pixels of rows [y0, y1) only (each pixel adds the samples it reads, so
// bands of rows may run on different threads).
void accumulate(const SampleLayer& layer, const LayerBuffers& buf, Accumulator& acc, int y0, int y1);

struct OutputFormat {
  bool spec = true;        // sums of 8-bit integers, resolved by integer rounding
  // The resolved pixel is written in RGB565 (with the ordered dither at the pixel when set)
  // and read back as 8 bits: the resolve of a supersampled RGB565 buffer in Spec mode, and
  // Ideal mode's output with an RGB565 override.
  bool color565 = false;
  bool dither = false;
};

// The image (alpha 255) and, when `linear` is not null, RGB per pixel in [0, 1] before the
// final rounding.
void resolve_output(const Accumulator& acc, int weight_den, const OutputFormat& fmt, Image& image,
                    std::vector<float>* linear);

}  // namespace rg1::golden
