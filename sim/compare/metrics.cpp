#include "sim/compare/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rg1 {
namespace {

std::string size_text(const Image& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height);
}

// An Image is a plain struct anyone can fill in, so a buffer that disagrees with the stated size
// is possible; indexing it would read out of bounds.
void check_well_formed(const Image& img, const char* role, const char* fn) {
  if (img.width < 0 || img.height < 0 ||
      img.rgba.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4) {
    throw std::invalid_argument(std::string(fn) + ": the " + role + " image is " +
                                size_text(img) + " but holds " + std::to_string(img.rgba.size()) +
                                " bytes of RGBA data");
  }
}

void check_pair(const Image& a, const Image& b, const char* fn) {
  check_well_formed(a, "reference", fn);
  check_well_formed(b, "test", fn);
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument(std::string(fn) + ": image sizes differ: reference is " +
                                size_text(a) + ", test is " + size_text(b));
  }
}

int channel_error(uint8_t p, uint8_t q) { return std::abs(static_cast<int>(p) - static_cast<int>(q)); }

int pixel_error(const uint8_t* p, const uint8_t* q) {
  return std::max({channel_error(p[0], q[0]), channel_error(p[1], q[1]),
                   channel_error(p[2], q[2])});
}

// 1 for edge pixels of the reference. "Differs from a neighbour" is symmetric, so each pair of
// neighbours is tested once (right, down-left, down, down-right) and both ends are marked.
std::vector<uint8_t> edge_mask(const Image& ref, int edge_threshold) {
  const int w = ref.width, h = ref.height;
  std::vector<uint8_t> mask(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  const int offsets[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (const auto& o : offsets) {
        const int nx = x + o[0], ny = y + o[1];
        if (nx < 0 || nx >= w || ny >= h) continue;
        if (pixel_error(ref.at(x, y), ref.at(nx, ny)) > edge_threshold) {
          mask[static_cast<size_t>(y) * w + x] = 1;
          mask[static_cast<size_t>(ny) * w + nx] = 1;
        }
      }
    }
  }
  return mask;
}

std::vector<double> luma(const Image& img) {
  std::vector<double> y(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
  for (size_t i = 0; i < y.size(); ++i) {
    const uint8_t* p = &img.rgba[i * 4];
    y[i] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  }
  return y;
}

// Wang et al. use an 11-tap Gaussian with sigma 1.5; n < 11 only happens for images smaller than
// the window, where the kernel is cut to fit.
std::vector<double> gaussian_kernel(int n) {
  constexpr double kSigma = 1.5;
  std::vector<double> k(static_cast<size_t>(n));
  const double centre = (n - 1) / 2.0;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double d = i - centre;
    k[static_cast<size_t>(i)] = std::exp(-d * d / (2 * kSigma * kSigma));
    sum += k[static_cast<size_t>(i)];
  }
  for (double& v : k) v /= sum;
  return k;
}

// Separable weighted mean at every window position wholly inside the w x h plane.
std::vector<double> filter_valid(const std::vector<double>& src, int w, int h,
                                 const std::vector<double>& kx, const std::vector<double>& ky) {
  const int kw = static_cast<int>(kx.size()), kh = static_cast<int>(ky.size());
  const int ow = w - kw + 1, oh = h - kh + 1;
  std::vector<double> rows(static_cast<size_t>(h) * ow);
  for (int y = 0; y < h; ++y) {
    const double* in = &src[static_cast<size_t>(y) * w];
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int i = 0; i < kw; ++i) s += kx[static_cast<size_t>(i)] * in[x + i];
      rows[static_cast<size_t>(y) * ow + x] = s;
    }
  }
  std::vector<double> out(static_cast<size_t>(oh) * ow);
  for (int y = 0; y < oh; ++y) {
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int j = 0; j < kh; ++j) s += ky[static_cast<size_t>(j)] * rows[static_cast<size_t>(y + j) * ow + x];
      out[static_cast<size_t>(y) * ow + x] = s;
    }
  }
  return out;
}

std::vector<double> channel(const Image& img, int c) {
  std::vector<double> v(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
  for (size_t i = 0; i < v.size(); ++i) v[i] = img.rgba[i * 4 + static_cast<size_t>(c)];
  return v;
}

// Mean SSIM of two w x h planes of 0..255 values.
double ssim_plane(const std::vector<double>& ya, const std::vector<double>& yb, int w, int h) {
  std::vector<double> aa(ya.size()), bb(ya.size()), ab(ya.size());
  for (size_t i = 0; i < ya.size(); ++i) {
    aa[i] = ya[i] * ya[i];
    bb[i] = yb[i] * yb[i];
    ab[i] = ya[i] * yb[i];
  }
  const std::vector<double> kx = gaussian_kernel(std::min(11, w));
  const std::vector<double> ky = gaussian_kernel(std::min(11, h));
  const std::vector<double> mu_a = filter_valid(ya, w, h, kx, ky);
  const std::vector<double> mu_b = filter_valid(yb, w, h, kx, ky);
  const std::vector<double> e_aa = filter_valid(aa, w, h, kx, ky);
  const std::vector<double> e_bb = filter_valid(bb, w, h, kx, ky);
  const std::vector<double> e_ab = filter_valid(ab, w, h, kx, ky);

  constexpr double kC1 = (0.01 * 255) * (0.01 * 255);
  constexpr double kC2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0;
  for (size_t i = 0; i < mu_a.size(); ++i) {
    const double ma = mu_a[i], mb = mu_b[i];
    // Identical inputs give bit-identical moments here, so the ratio is exactly 1.
    const double var_a = e_aa[i] - ma * ma;
    const double var_b = e_bb[i] - mb * mb;
    const double cov = e_ab[i] - ma * mb;
    sum += ((2 * ma * mb + kC1) * (2 * cov + kC2)) /
           ((ma * ma + mb * mb + kC1) * (var_a + var_b + kC2));
  }
  return sum / static_cast<double>(mu_a.size());
}

double ssim_luma_unchecked(const Image& a, const Image& b) {
  if (a.width == 0 || a.height == 0) return 1.0;
  return ssim_plane(luma(a), luma(b), a.width, a.height);
}

// Luma alone is blind to chroma: two flat images of equal luma (red against a darker green)
// score 1 whatever their colours. Each colour channel is therefore compared on its own.
double ssim_rgb_unchecked(const Image& a, const Image& b) {
  if (a.width == 0 || a.height == 0) return 1.0;
  double sum = 0;
  for (int c = 0; c < 3; ++c) sum += ssim_plane(channel(a, c), channel(b, c), a.width, a.height);
  return sum / 3.0;
}

struct RegionAccumulator {
  uint64_t pixels = 0;
  uint64_t error_sum = 0;
  int max_error = 0;
  uint64_t differing = 0;

  RegionStats stats() const {
    RegionStats s;
    s.pixels = static_cast<int>(pixels);
    s.mean_abs_error = pixels ? static_cast<double>(error_sum) / (3.0 * static_cast<double>(pixels)) : 0.0;
    s.max_abs_error = max_error;
    s.differing_pixels = static_cast<int>(differing);
    return s;
  }
};

int max_pixel_error(const Image& a, const Image& b) {
  int worst = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    worst = std::max(worst, pixel_error(&a.rgba[i], &b.rgba[i]));
  }
  return worst;
}

}  // namespace

Comparison compare(const Image& a, const Image& b, int threshold, int edge_threshold) {
  check_pair(a, b, "compare");
  if (threshold < 0 || edge_threshold < 0) {
    throw std::invalid_argument("compare: thresholds must be >= 0 (threshold " +
                                std::to_string(threshold) + ", edge threshold " +
                                std::to_string(edge_threshold) + ")");
  }
  Comparison c;
  c.width = a.width;
  c.height = a.height;
  c.threshold = threshold;
  c.edge_threshold = edge_threshold;
  const size_t n = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
  if (n == 0) return c;  // nothing differs: defaults say identical

  const std::vector<uint8_t> edge = edge_mask(a, edge_threshold);
  uint64_t channel_sum[3] = {0, 0, 0};
  int channel_max[3] = {0, 0, 0};
  uint64_t squared_sum = 0;
  uint64_t differing = 0, over = 0;
  RegionAccumulator edges, interiors;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = &a.rgba[i * 4];
    const uint8_t* q = &b.rgba[i * 4];
    int worst = 0, sum = 0;
    for (int ch = 0; ch < 3; ++ch) {
      const int e = channel_error(p[ch], q[ch]);
      channel_sum[ch] += static_cast<uint64_t>(e);
      channel_max[ch] = std::max(channel_max[ch], e);
      squared_sum += static_cast<uint64_t>(e * e);
      worst = std::max(worst, e);
      sum += e;
    }
    RegionAccumulator& region = edge[i] ? edges : interiors;
    ++region.pixels;
    region.error_sum += static_cast<uint64_t>(sum);
    region.max_error = std::max(region.max_error, worst);
    if (worst > 0) {
      ++region.differing;
      ++differing;
    }
    if (worst > threshold) ++over;
  }

  const double samples = 3.0 * static_cast<double>(n);
  ChannelStats* stats[3] = {&c.r, &c.g, &c.b};
  for (int ch = 0; ch < 3; ++ch) {
    stats[ch]->max_abs = channel_max[ch];
    stats[ch]->mean_abs = static_cast<double>(channel_sum[ch]) / static_cast<double>(n);
  }
  c.max_abs_error = std::max({channel_max[0], channel_max[1], channel_max[2]});
  c.mean_abs_error =
      static_cast<double>(channel_sum[0] + channel_sum[1] + channel_sum[2]) / samples;
  if (squared_sum != 0) {
    const double mse = static_cast<double>(squared_sum) / samples;
    c.psnr_db = 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  c.ssim = ssim_rgb_unchecked(a, b);
  c.differing_pixels = static_cast<int>(differing);
  c.pixels_over_threshold = static_cast<int>(over);
  c.edges = edges.stats();
  c.interiors = interiors.stats();
  return c;
}

double ssim_luma(const Image& a, const Image& b) {
  check_pair(a, b, "ssim_luma");
  return ssim_luma_unchecked(a, b);
}

double ssim_rgb(const Image& a, const Image& b) {
  check_pair(a, b, "ssim_rgb");
  return ssim_rgb_unchecked(a, b);
}

void heat_map_colour(int d, int full_scale, uint8_t rgba_out[4]) {
  rgba_out[3] = 255;
  if (d <= 0) {
    rgba_out[0] = rgba_out[1] = rgba_out[2] = 0;
    return;
  }
  double t = 1.0;
  if (full_scale > 1) {
    t = std::clamp(std::log(static_cast<double>(d)) / std::log(static_cast<double>(full_scale)),
                   0.0, 1.0);
  }
  // Through cyan rather than straight from blue to green, so that one channel is always at 255:
  // a straight blend passes through a dim (0, 128, 128) that reads as "almost no error".
  static const double kStops[5][3] = {
      {0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
  const double s = t * 4.0;
  const int k = std::min(static_cast<int>(s), 3);
  const double f = s - k;
  for (int ch = 0; ch < 3; ++ch) {
    const double v = kStops[k][ch] + f * (kStops[k + 1][ch] - kStops[k][ch]);
    rgba_out[ch] = static_cast<uint8_t>(std::lround(v));
  }
}

Image diff_heat_map(const Image& a, const Image& b, int full_scale) {
  check_pair(a, b, "diff_heat_map");
  if (full_scale < 0) {
    throw std::invalid_argument("diff_heat_map: full_scale must be >= 0, got " +
                                std::to_string(full_scale));
  }
  const int scale = full_scale > 0 ? full_scale : max_pixel_error(a, b);
  Image out(a.width, a.height);
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    heat_map_colour(pixel_error(&a.rgba[i], &b.rgba[i]), scale, &out.rgba[i]);
  }
  return out;
}

}  // namespace rg1
