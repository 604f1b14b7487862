// Image comparison metrics: how far a test image (the chip's output) is from a reference image
// (the golden model's output).
//
// Conventions shared by every metric here:
//   - The first image is the reference, the second the test image. The only asymmetric result is
//     the edge/interior split, which is classified on the reference.
//   - Only R, G and B are compared; alpha is ignored. The chip writes A = 255 in RGBA8888 and has
//     no alpha in RGB565, so alpha carries no rendering result, and a PNG tool that drops or adds
//     an alpha channel should not make two renderings "differ".
//   - A channel error is |a - b| in 8-bit units (LSB); a pixel's error is the largest of its three
//     channel errors.
#pragma once

#include <limits>

#include "sim/compare/image.h"

namespace rg1 {

// Neighbour contrast (largest RGB channel difference, in LSB) above which a reference pixel counts
// as an edge pixel. 16 sits above the +-1 LSB steps of RGB565 dither expanded to 8 bits (8 or 9
// LSB) and above the per-pixel slope of ordinary Gouraud shading, and below the contrast of almost
// every geometric edge. An edge softer than this is classified as interior, so a coverage error
// on it can reach the interior statistics with at most about this size.
inline constexpr int kDefaultEdgeThreshold = 16;

struct ChannelStats {
  double max_abs = 0;   // largest |a - b| of the channel over all pixels
  double mean_abs = 0;  // mean |a - b| of the channel over all pixels
};

// Statistics over one class of pixels (edges or interiors).
struct RegionStats {
  int pixels = 0;              // pixels in the class
  double mean_abs_error = 0;   // mean |a - b| over the class's R, G and B samples; 0 if empty
  int max_abs_error = 0;       // largest channel error in the class
  int differing_pixels = 0;    // pixels of the class with any RGB channel different
};

struct Comparison {
  int width = 0;
  int height = 0;
  int threshold = 1;                             // as passed to compare()
  int edge_threshold = kDefaultEdgeThreshold;    // as passed to compare()
  ChannelStats r, g, b;
  int max_abs_error = 0;       // largest channel error over R, G, B
  double mean_abs_error = 0;   // mean over all 3 * width * height RGB samples
  // 10 log10(255^2 / MSE), MSE over all RGB samples. +infinity when the images are identical in
  // RGB (std::numeric_limits<double>::infinity()); to_json() writes that as null.
  double psnr_db = std::numeric_limits<double>::infinity();
  // Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of the R, G and B planes, averaged over
  // the three (luma alone scores two flat images of equal luma and different colour as 1),
  // 11x11 Gaussian window with sigma 1.5, C1 = (0.01 * 255)^2, C2 = (0.03 * 255)^2, averaged over
  // every window position that lies wholly inside the image (no padding). An image narrower or
  // shorter than 11 pixels uses the window cut down to the image size in that direction
  // (Gaussian weights renormalised), so tiny images still get a value. 1 when identical.
  double ssim = 1;
  int differing_pixels = 0;       // pixels with any RGB channel different
  int pixels_over_threshold = 0;  // pixels whose largest channel error is > threshold
  RegionStats edges, interiors;

  bool identical() const { return differing_pixels == 0; }
};

// Compares reference `a` with test image `b`.
//
// Edge classification: a pixel is an edge pixel if any of its 8 neighbours in the *reference*
// (only those inside the image) differs from it by more than `edge_threshold` in some RGB
// channel; every other pixel is an interior pixel. Both sides of a step are marked, so a
// coverage difference of one pixel on either side of a polygon edge falls into `edges`.
//
// Throws std::invalid_argument if the sizes differ (the message gives both sizes), if either
// image's rgba buffer does not hold width * height * 4 bytes, or if a threshold is negative.
Comparison compare(const Image& a, const Image& b, int threshold = 1,
                   int edge_threshold = kDefaultEdgeThreshold);

// Comparison::ssim: the mean of the R, G and B planes' SSIM. Same size rules as compare().
double ssim_rgb(const Image& a, const Image& b);
// The same SSIM on luma Y = 0.299 R + 0.587 G + 0.114 B alone. Same size rules as compare().
double ssim_luma(const Image& a, const Image& b);

// Colour of the heat map for a pixel error `d` (largest RGB channel difference) when errors of
// `full_scale` or more are drawn red:
//   d == 0                   -> black
//   0 < d, t = ln d / ln full_scale (t = 1 when full_scale <= 1), clamped to [0, 1], on the
//   ramp blue (0,0,255) at t = 0 -> cyan (0,255,255) at 1/4 -> green (0,255,0) at 1/2 ->
//   yellow (255,255,0) at 3/4 -> red (255,0,0) at 1, linear between the stops, so some channel
//   is always 255. With full_scale 16: 1 LSB blue, 2 cyan, 4 green, 8 yellow, 16 and up red.
// The log scale is what makes 1 LSB visible (pure blue) even when one coverage error of 255 sets
// the top of the scale, and keeps 1, 2, 4 LSB apart instead of squashing them into one shade.
// Alpha is 255.
void heat_map_colour(int d, int full_scale, uint8_t rgba_out[4]);

// Per-pixel error picture of `b` against `a`, coloured by heat_map_colour(). `full_scale` is
// the error drawn red; 0 (the default) means the largest error in this pair of images, so the
// worst pixel is red. Pass a fixed value to make maps from different runs comparable. Same size
// rules as compare(); throws std::invalid_argument if full_scale is negative.
Image diff_heat_map(const Image& a, const Image& b, int full_scale = 0);

}  // namespace rg1
