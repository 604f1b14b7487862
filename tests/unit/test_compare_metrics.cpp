// Compare.*: sim/compare/metrics.h on hand-built images whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "sim/compare/metrics.h"
#include "tests/unit/compare_test_support.h"

namespace rg1 {
namespace {

using testing_support::Lcg;
using testing_support::filled;
using testing_support::random_image;
using testing_support::set_rgb;

constexpr double kC1 = (0.01 * 255) * (0.01 * 255);

std::string invalid_argument_message(const Image& a, const Image& b) {
  try {
    compare(a, b);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "compare() did not throw";
  return "";
}

// A smooth horizontal ramp with a little vertical variation: low local variance, so SSIM reacts
// strongly to added structure.
Image gentle_gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int v = 60 + 2 * x + (y % 3);
      set_rgb(img, x, y, v, v, v);
      img.at(x, y)[3] = 255;
    }
  }
  return img;
}

// Adds +-amplitude (same sign on R, G and B, clamped) with a reproducible random sign.
Image with_noise(const Image& src, int amplitude, uint32_t seed) {
  Image out = src;
  Lcg rng(seed);
  for (int y = 0; y < src.height; ++y) {
    for (int x = 0; x < src.width; ++x) {
      const int d = (rng.next() & 1) ? amplitude : -amplitude;
      for (int c = 0; c < 3; ++c) {
        out.at(x, y)[c] = static_cast<uint8_t>(std::clamp(src.at(x, y)[c] + d, 0, 255));
      }
    }
  }
  return out;
}

// ---- basic error statistics ------------------------------------------------------------------

TEST(Compare, IdenticalImages) {
  const Image a = random_image(40, 30, 11);
  const Comparison c = compare(a, a);
  EXPECT_EQ(c.width, 40);
  EXPECT_EQ(c.height, 30);
  EXPECT_TRUE(c.identical());
  EXPECT_EQ(c.max_abs_error, 0);
  EXPECT_EQ(c.mean_abs_error, 0.0);
  EXPECT_TRUE(std::isinf(c.psnr_db) && c.psnr_db > 0);
  EXPECT_EQ(c.ssim, 1.0);
  EXPECT_EQ(c.differing_pixels, 0);
  EXPECT_EQ(c.pixels_over_threshold, 0);
  EXPECT_EQ(c.edges.pixels + c.interiors.pixels, 40 * 30);
  EXPECT_EQ(c.edges.differing_pixels + c.interiors.differing_pixels, 0);
}

TEST(Compare, OnePixelOffByThreeInEveryChannel) {
  const int w = 16, h = 12, n = w * h;
  Image a = random_image(w, h, 21, false);
  set_rgb(a, 5, 7, 100, 120, 140);
  Image b = a;
  set_rgb(b, 5, 7, 103, 117, 143);  // +3, -3, +3
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.max_abs_error, 3);
  EXPECT_DOUBLE_EQ(c.mean_abs_error, 3.0 / n);
  for (const ChannelStats* s : {&c.r, &c.g, &c.b}) {
    EXPECT_EQ(s->max_abs, 3.0);
    EXPECT_DOUBLE_EQ(s->mean_abs, 3.0 / n);
  }
  // MSE = 3 channels * 9 / (3 n) samples = 9 / n.
  EXPECT_NEAR(c.psnr_db, 10.0 * std::log10(255.0 * 255.0 / (9.0 / n)), 1e-9);
  EXPECT_EQ(c.differing_pixels, 1);
  EXPECT_EQ(c.pixels_over_threshold, 1);
  EXPECT_FALSE(c.identical());
  EXPECT_LT(c.ssim, 1.0);
  EXPECT_EQ(compare(a, b, 2).pixels_over_threshold, 1);
  EXPECT_EQ(compare(a, b, 3).pixels_over_threshold, 0);
}

TEST(Compare, OneChannelOff) {
  const int w = 10, h = 10, n = w * h;
  const Image a = filled(w, h, 50, 60, 70);
  Image b = a;
  set_rgb(b, 9, 9, 50, 63, 70);
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.max_abs_error, 3);
  EXPECT_DOUBLE_EQ(c.mean_abs_error, 1.0 / n);  // 3 over 3n samples
  EXPECT_EQ(c.r.max_abs, 0.0);
  EXPECT_EQ(c.r.mean_abs, 0.0);
  EXPECT_EQ(c.g.max_abs, 3.0);
  EXPECT_DOUBLE_EQ(c.g.mean_abs, 3.0 / n);
  EXPECT_EQ(c.b.max_abs, 0.0);
  EXPECT_NEAR(c.psnr_db, 10.0 * std::log10(255.0 * 255.0 * 3 * n / 9.0), 1e-9);
  EXPECT_EQ(c.differing_pixels, 1);
}

TEST(Compare, EveryChannelOffByOneGivesTextbookPsnr) {
  const Image a = random_image(8, 8, 3, false);
  Image b = a;
  for (size_t i = 0; i < b.rgba.size(); ++i) {
    if (i % 4 != 3) b.rgba[i] = static_cast<uint8_t>(a.rgba[i] < 255 ? a.rgba[i] + 1 : 254);
  }
  const Comparison c = compare(a, b);
  EXPECT_NEAR(c.psnr_db, 20.0 * std::log10(255.0), 1e-9);  // MSE = 1: 48.13 dB
  EXPECT_EQ(c.max_abs_error, 1);
  EXPECT_DOUBLE_EQ(c.mean_abs_error, 1.0);
  EXPECT_EQ(c.differing_pixels, 64);
  EXPECT_EQ(c.pixels_over_threshold, 0);
  EXPECT_EQ(compare(a, b, 0).pixels_over_threshold, 64);
}

TEST(Compare, ThresholdIsStrictlyGreater) {
  const Image a = filled(3, 1, 100, 100, 100);
  Image b = a;
  set_rgb(b, 0, 0, 101, 100, 100);
  set_rgb(b, 1, 0, 100, 98, 100);
  set_rgb(b, 2, 0, 100, 100, 97);
  EXPECT_EQ(compare(a, b, 0).pixels_over_threshold, 3);
  EXPECT_EQ(compare(a, b, 1).pixels_over_threshold, 2);
  EXPECT_EQ(compare(a, b, 2).pixels_over_threshold, 1);
  EXPECT_EQ(compare(a, b, 3).pixels_over_threshold, 0);
  EXPECT_EQ(compare(a, b, 3).differing_pixels, 3);
  EXPECT_EQ(compare(a, b, 2).threshold, 2);
}

TEST(Compare, ErrorIsSymmetricInSign) {
  const Image a = random_image(12, 9, 4, false);
  const Image b = with_noise(a, 5, 77);
  const Comparison ab = compare(a, b), ba = compare(b, a);
  EXPECT_EQ(ab.max_abs_error, ba.max_abs_error);
  EXPECT_DOUBLE_EQ(ab.mean_abs_error, ba.mean_abs_error);
  EXPECT_DOUBLE_EQ(ab.psnr_db, ba.psnr_db);
  EXPECT_NEAR(ab.ssim, ba.ssim, 1e-12);
  EXPECT_EQ(ab.differing_pixels, ba.differing_pixels);
}

TEST(Compare, AlphaIsIgnored) {
  const Image a = filled(4, 4, 10, 20, 30);
  Image b = a;
  for (int y = 0; y < 4; ++y) b.at(1, y)[3] = 0;
  const Comparison c = compare(a, b);
  EXPECT_TRUE(c.identical());
  EXPECT_EQ(c.max_abs_error, 0);
  EXPECT_TRUE(std::isinf(c.psnr_db));
  EXPECT_EQ(c.ssim, 1.0);
}

TEST(Compare, SizeMismatchThrowsWithBothSizes) {
  const std::string msg = invalid_argument_message(Image(4, 3), Image(5, 3));
  EXPECT_NE(msg.find("4x3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("5x3"), std::string::npos) << msg;
  EXPECT_THROW(diff_heat_map(Image(4, 3), Image(4, 2)), std::invalid_argument);
  EXPECT_THROW(ssim_luma(Image(1, 1), Image(2, 1)), std::invalid_argument);
}

TEST(Compare, MalformedImageThrows) {
  Image bad(4, 4);
  bad.rgba.pop_back();
  const std::string msg = invalid_argument_message(Image(4, 4), bad);
  EXPECT_NE(msg.find("test image"), std::string::npos) << msg;
  EXPECT_THROW(compare(bad, Image(4, 4)), std::invalid_argument);
}

TEST(Compare, NegativeThresholdsThrow) {
  EXPECT_THROW(compare(Image(2, 2), Image(2, 2), -1), std::invalid_argument);
  EXPECT_THROW(compare(Image(2, 2), Image(2, 2), 1, -1), std::invalid_argument);
  EXPECT_THROW(diff_heat_map(Image(2, 2), Image(2, 2), -1), std::invalid_argument);
}

TEST(Compare, EmptyImagesAreIdentical) {
  const Comparison c = compare(Image(), Image());
  EXPECT_TRUE(c.identical());
  EXPECT_TRUE(std::isinf(c.psnr_db));
  EXPECT_EQ(c.ssim, 1.0);
  EXPECT_EQ(c.edges.pixels + c.interiors.pixels, 0);
}

// ---- SSIM ------------------------------------------------------------------------------------

TEST(Compare, SsimIsOneForIdenticalImagesOfAnySize) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{3, 20}, std::pair{11, 11},
                             std::pair{64, 48}}) {
    const Image a = random_image(w, h, static_cast<uint32_t>(w + 100 * h));
    EXPECT_EQ(ssim_luma(a, a), 1.0) << w << "x" << h;
  }
}

// With both images constant, every window has zero variance and SSIM reduces to the luminance
// term (2 mu_a mu_b + C1) / (mu_a^2 + mu_b^2 + C1); this pins C1 and the luma weights.
TEST(Compare, SsimOfConstantImagesMatchesFormula) {
  const double expected = (2.0 * 100 * 110 + kC1) / (100.0 * 100 + 110.0 * 110 + kC1);
  for (const auto& [w, h] : {std::pair{20, 16}, std::pair{5, 5}}) {
    EXPECT_NEAR(ssim_luma(filled(w, h, 100, 100, 100), filled(w, h, 110, 110, 110)), expected,
                1e-12)
        << w << "x" << h;
  }
  // Luma weights: (255, 0, 0) has Y = 0.299 * 255.
  const double y_red = 0.299 * 255;
  EXPECT_NEAR(ssim_luma(filled(12, 12, 255, 0, 0), filled(12, 12, 0, 0, 0)),
              kC1 / (y_red * y_red + kC1), 1e-12);
}

// Two flat images of (nearly) equal luma and very different colour: luma SSIM says they match,
// which is what the report once printed (0.9987 beside a PSNR of 4.9 dB). compare() averages
// the SSIM of R, G and B, each of which is the flat-image formula of its channel.
TEST(Compare, SsimOfFlatImagesSeesColourNotOnlyLuma) {
  const Image red = filled(16, 16, 255, 0, 0), green = filled(16, 16, 0, 130, 0);
  EXPECT_GT(ssim_luma(red, green), 0.999);  // Y 76.2 against 76.3: luma cannot tell them apart
  const Comparison c = compare(red, green);
  EXPECT_LT(c.psnr_db, 5.0);
  auto flat = [](double a, double b) { return (2.0 * a * b + kC1) / (a * a + b * b + kC1); };
  const double expected = (flat(255, 0) + flat(0, 130) + flat(0, 0)) / 3.0;
  EXPECT_NEAR(c.ssim, expected, 1e-12);
  EXPECT_LT(c.ssim, 0.34);
  EXPECT_EQ(c.ssim, ssim_rgb(red, green));
  // Grey images are the luma case in every channel.
  EXPECT_NEAR(compare(filled(8, 8, 100, 100, 100), filled(8, 8, 110, 110, 110)).ssim, flat(100, 110), 1e-12);
  EXPECT_EQ(compare(red, red).ssim, 1.0);
}

// One changed pixel in a flat square exactly the window's size: there is one window, the
// reference has no variance and the covariance is 0, so SSIM has a closed form in the Gaussian
// weight w of that pixel: mu_b = 100 + 100 w, var_b = 100^2 w (1 - w). This pins the window
// size, sigma 1.5, the weight normalisation and C2. A 5x5 image does the same for the cut-down
// window.
TEST(Compare, SsimWindowIsGaussianElevenBySigmaOnePointFive) {
  constexpr double kC2 = (0.03 * 255) * (0.03 * 255);
  for (const auto& [n, px, py] : {std::tuple{11, 7, 4}, std::tuple{11, 5, 5},
                                  std::tuple{5, 1, 2}}) {
    std::vector<double> g(static_cast<size_t>(n));
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double d = i - (n - 1) / 2.0;
      g[static_cast<size_t>(i)] = std::exp(-d * d / (2 * 1.5 * 1.5));
      sum += g[static_cast<size_t>(i)];
    }
    const double w = g[static_cast<size_t>(px)] / sum * g[static_cast<size_t>(py)] / sum;
    const double mu_b = 100 + 100 * w;
    const double var_b = 100.0 * 100.0 * w * (1 - w);
    const double expected =
        (2 * 100 * mu_b + kC1) * kC2 / ((100 * 100 + mu_b * mu_b + kC1) * (var_b + kC2));
    const Image a = filled(n, n, 100, 100, 100);
    Image b = a;
    set_rgb(b, px, py, 200, 200, 200);
    EXPECT_NEAR(ssim_luma(a, b), expected, 1e-9) << n << "x" << n << " at " << px << "," << py;
  }
}

TEST(Compare, SsimFallsAsNoiseGrows) {
  const Image a = gentle_gradient(64, 48);
  double previous = 1.0;
  for (int amplitude : {1, 2, 4, 8, 16, 32}) {
    const double s = compare(a, with_noise(a, amplitude, 99)).ssim;
    EXPECT_LT(s, previous) << "amplitude " << amplitude;
    EXPECT_GT(s, 0.0) << "amplitude " << amplitude;
    previous = s;
  }
  EXPECT_LT(previous, 0.5);
}

// SSIM's point (Wang et al., fig. 2): at equal MSE a uniform brightness shift keeps structure
// and scores far higher than noise, which PSNR cannot tell apart.
TEST(Compare, SsimPrefersBrightnessShiftToNoiseAtEqualMse) {
  const Image a = gentle_gradient(64, 48);
  Image shifted = a;
  for (size_t i = 0; i < shifted.rgba.size(); ++i) {
    if (i % 4 != 3) shifted.rgba[i] = static_cast<uint8_t>(a.rgba[i] + 4);
  }
  const Image noisy = with_noise(a, 4, 5);
  const Comparison cs = compare(a, shifted), cn = compare(a, noisy);
  EXPECT_NEAR(cs.psnr_db, cn.psnr_db, 1e-9);
  EXPECT_GT(cs.ssim, 0.99);
  EXPECT_LT(cn.ssim, cs.ssim - 0.05);
}

// ---- edges and interiors ---------------------------------------------------------------------

TEST(Compare, HalfBlackHalfWhiteSplitsAtTheStep) {
  const int w = 8, h = 6;
  Image a = filled(w, h, 0, 0, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = w / 2; x < w; ++x) set_rgb(a, x, y, 255, 255, 255);
  }
  // Which class each pixel is in, seen by putting a 1-LSB error on it alone.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Image b = a;
      b.at(x, y)[1] = static_cast<uint8_t>(x < w / 2 ? 1 : 254);
      const Comparison c = compare(a, b);
      const bool expect_edge = x == w / 2 - 1 || x == w / 2;
      EXPECT_EQ(c.edges.differing_pixels, expect_edge ? 1 : 0) << x << "," << y;
      EXPECT_EQ(c.interiors.differing_pixels, expect_edge ? 0 : 1) << x << "," << y;
    }
  }

  Image b = a;
  set_rgb(b, 0, 0, 2, 2, 2);        // interior, error 2
  set_rgb(b, 3, 2, 50, 50, 50);     // edge (black side), error 50
  set_rgb(b, 4, 5, 248, 255, 255);  // edge (white side), error 7 in R only
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.edges.pixels, 2 * h);
  EXPECT_EQ(c.interiors.pixels, (w - 2) * h);
  EXPECT_EQ(c.edges.differing_pixels, 2);
  EXPECT_EQ(c.edges.max_abs_error, 50);
  EXPECT_DOUBLE_EQ(c.edges.mean_abs_error, (3.0 * 50 + 7) / (3.0 * 2 * h));
  EXPECT_EQ(c.interiors.differing_pixels, 1);
  EXPECT_EQ(c.interiors.max_abs_error, 2);
  EXPECT_DOUBLE_EQ(c.interiors.mean_abs_error, 6.0 / (3.0 * (w - 2) * h));
  EXPECT_EQ(c.max_abs_error, 50);
  EXPECT_EQ(c.differing_pixels, 3);
}

TEST(Compare, EdgeThresholdIsStrictAndUsesDiagonals) {
  // A single bright pixel: it and its 8 neighbours are edge pixels (diagonals included).
  Image a = filled(7, 7, 10, 10, 10);
  set_rgb(a, 3, 3, 10, 10, 10 + 17);
  EXPECT_EQ(compare(a, a).edges.pixels, 9);
  EXPECT_EQ(compare(a, a, 1, 17).edges.pixels, 0);  // contrast 17 is not > 17
  EXPECT_EQ(compare(a, a, 1, 16).edges.pixels, 9);
  // In a corner only 4 pixels exist around it.
  Image corner = filled(7, 7, 10, 10, 10);
  set_rgb(corner, 0, 0, 200, 10, 10);
  EXPECT_EQ(compare(corner, corner).edges.pixels, 4);
  EXPECT_EQ(compare(corner, corner).edge_threshold, kDefaultEdgeThreshold);
}

TEST(Compare, EdgesComeFromTheReferenceOnly) {
  const Image flat = filled(6, 6, 100, 100, 100);
  Image spotty = flat;
  set_rgb(spotty, 2, 2, 250, 250, 250);
  // Reference flat: the spot is an error in an interior.
  const Comparison c = compare(flat, spotty);
  EXPECT_EQ(c.edges.pixels, 0);
  EXPECT_EQ(c.interiors.max_abs_error, 150);
  // Reference spotty: the same error is on an edge.
  const Comparison d = compare(spotty, flat);
  EXPECT_EQ(d.edges.pixels, 9);
  EXPECT_EQ(d.edges.max_abs_error, 150);
  EXPECT_EQ(d.interiors.differing_pixels, 0);
}

// ---- heat map --------------------------------------------------------------------------------

TEST(Compare, HeatMapIsBlackWhereEqual) {
  const Image a = random_image(20, 10, 31);
  Image b = a;
  b.at(3, 4)[0] ^= 1;
  b.at(17, 9)[2] ^= 0x80;
  b.at(5, 5)[3] ^= 0xff;  // alpha only: not a difference
  const Image m = diff_heat_map(a, b);
  ASSERT_EQ(m.width, 20);
  ASSERT_EQ(m.height, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) {
      const uint8_t* p = m.at(x, y);
      const bool differs = (x == 3 && y == 4) || (x == 17 && y == 9);
      EXPECT_EQ(p[0] == 0 && p[1] == 0 && p[2] == 0, !differs) << x << "," << y;
      EXPECT_EQ(p[3], 255);
    }
  }
  EXPECT_EQ(diff_heat_map(a, a), filled(20, 10, 0, 0, 0));
}

TEST(Compare, HeatMapOneLsbIsBlueAndMaxIsRed) {
  const Image a = filled(3, 1, 0, 0, 0);
  Image b = a;
  set_rgb(b, 0, 0, 0, 1, 0);    // 1 LSB
  set_rgb(b, 1, 0, 0, 0, 255);  // the largest error
  const Image m = diff_heat_map(a, b);
  EXPECT_EQ(m.at(0, 0)[0], 0);
  EXPECT_EQ(m.at(0, 0)[1], 0);
  EXPECT_EQ(m.at(0, 0)[2], 255);
  EXPECT_EQ(m.at(1, 0)[0], 255);
  EXPECT_EQ(m.at(1, 0)[1], 0);
  EXPECT_EQ(m.at(1, 0)[2], 0);
  EXPECT_EQ(m.at(2, 0)[0] | m.at(2, 0)[1] | m.at(2, 0)[2], 0);
  // When every error is 1 LSB, 1 LSB is the maximum: red.
  Image c = a;
  set_rgb(c, 2, 0, 1, 0, 0);
  EXPECT_EQ(diff_heat_map(a, c).at(2, 0)[0], 255);
  EXPECT_EQ(diff_heat_map(a, c).at(2, 0)[2], 0);
}

TEST(Compare, HeatMapRampStopsAndOrder) {
  uint8_t px[4];
  // full_scale 16, log scale: 1 -> blue, 2 -> cyan, 4 -> green, 8 -> yellow, 16 -> red.
  const int want[5][3] = {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
  for (int i = 0; i < 5; ++i) {
    heat_map_colour(1 << i, 16, px);
    EXPECT_EQ(px[0], want[i][0]) << "d=" << (1 << i);
    EXPECT_EQ(px[1], want[i][1]) << "d=" << (1 << i);
    EXPECT_EQ(px[2], want[i][2]) << "d=" << (1 << i);
    EXPECT_EQ(px[3], 255);
  }
  heat_map_colour(100, 8, px);  // above full scale: clamped to red
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
  heat_map_colour(0, 8, px);
  EXPECT_EQ(px[0] | px[1] | px[2], 0);
  // Along the ramp the position (blue 0, cyan 1, green 2, yellow 3, red 4) never goes back,
  // and every non-zero error has a channel at full brightness.
  double previous = -1;
  for (int d = 1; d <= 255; ++d) {
    heat_map_colour(d, 255, px);
    EXPECT_EQ(std::max({px[0], px[1], px[2]}), 255) << "d=" << d;
    double pos;
    if (px[2] == 255 && px[1] < 255) {
      pos = px[1] / 255.0;
    } else if (px[2] > 0) {
      pos = 2 - px[2] / 255.0;
    } else if (px[0] < 255) {
      pos = 2 + px[0] / 255.0;
    } else {
      pos = 4 - px[1] / 255.0;
    }
    EXPECT_GE(pos, previous) << "d=" << d;
    previous = pos;
  }
  EXPECT_EQ(previous, 4.0);
}

TEST(Compare, HeatMapFixedFullScale) {
  const Image a = filled(2, 1, 0, 0, 0);
  Image b = a;
  set_rgb(b, 0, 0, 2, 0, 0);
  set_rgb(b, 1, 0, 0, 0, 4);
  // 2 -> t = 1/4 (cyan), 4 -> t = 1/2 (green): with the default scale 4 would be red.
  const Image m = diff_heat_map(a, b, 16);
  EXPECT_EQ(m.at(0, 0)[0], 0);
  EXPECT_EQ(m.at(0, 0)[1], 255);
  EXPECT_EQ(m.at(0, 0)[2], 255);
  EXPECT_EQ(m.at(1, 0)[0], 0);
  EXPECT_EQ(m.at(1, 0)[1], 255);
  EXPECT_EQ(m.at(1, 0)[2], 0);
  EXPECT_EQ(diff_heat_map(a, b).at(1, 0)[0], 255);
}

}  // namespace
}  // namespace rg1
