#include "sim/compare/metrics.h"

#include "sim/compare/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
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

// Rows per band of the image loops (parallel.h): a 640 x 480 image makes 30 bands, enough for
// two threads to balance.
constexpr int kBandRows = 16;

// 1 for edge pixels of the reference: a pixel is an edge if one of its 8 neighbours inside the
// image differs from it by more than the threshold ("differs" is symmetric, so both ends of
// every such pair are marked). Each pixel looks at its own neighbours, so bands of rows write
// only their own rows.
std::vector<uint8_t> edge_mask(const Image& ref, int edge_threshold, int threads) {
  const int w = ref.width, h = ref.height;
  std::vector<uint8_t> mask(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  for_each_band(Bands{h, kBandRows}, threads, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int ny0 = std::max(0, y - 1), ny1 = std::min(h - 1, y + 1);
      for (int x = 0; x < w; ++x) {
        const int nx0 = std::max(0, x - 1), nx1 = std::min(w - 1, x + 1);
        const uint8_t* p = ref.at(x, y);
        uint8_t edge = 0;
        for (int ny = ny0; ny <= ny1 && !edge; ++ny)
          for (int nx = nx0; nx <= nx1; ++nx)
            if (pixel_error(p, ref.at(nx, ny)) > edge_threshold) {
              edge = 1;
              break;
            }
        mask[static_cast<size_t>(y) * w + x] = edge;
      }
    }
  });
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

std::vector<double> channel(const Image& img, int c) {
  std::vector<double> v(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
  for (size_t i = 0; i < v.size(); ++i) v[i] = img.rgba[i * 4 + static_cast<size_t>(c)];
  return v;
}

// The five moments SSIM filters: the two planes, their squares and their product.
constexpr int kMoments = 5;

// Mean SSIM of two w x h planes of 0..255 values, over every window position wholly inside.
//
// Each filtered value is the same sum in the same order as the textbook separable filter (a
// row pass s = sum_i kx[i] * v[x + i], then a column pass over the row results, both from 0 up),
// so it is the same double bit for bit; the loops run over x innermost so the compiler can do
// several positions at once without reordering any one sum. The windows' values are summed in
// index order at the end, as one serial loop would.
//
// A window whose footprint holds the same values in both planes scores exactly 1: its moments
// are the same doubles, 2 * ma * mb equals ma * ma + mb * mb (both are twice one rounded product)
// and 2 * cov equals var_a + var_b, so numerator and denominator are one number. Such windows
// are not filtered at all.
double ssim_plane(const std::vector<double>& ya, const std::vector<double>& yb, int w, int h, int threads) {
  const std::vector<double> kx = gaussian_kernel(std::min(11, w));
  const std::vector<double> ky = gaussian_kernel(std::min(11, h));
  const int kw = static_cast<int>(kx.size()), kh = static_cast<int>(ky.size());
  const int ow = w - kw + 1, oh = h - kh + 1;
  const size_t wide = static_cast<size_t>(w), owide = static_cast<size_t>(ow);

  // Per window row: the first and one past the last window position whose footprint holds a
  // differing value (first == last: none). Found from per image row the same range of
  // differing pixels, widened by the kernel.
  std::vector<int> diff_lo(static_cast<size_t>(h), w), diff_hi(static_cast<size_t>(h), 0);
  for_each_band(Bands{h, kBandRows}, threads, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const double* a = &ya[static_cast<size_t>(y) * wide];
      const double* b = &yb[static_cast<size_t>(y) * wide];
      int lo = w, hi = 0;
      for (int x = 0; x < w; ++x)
        if (a[x] != b[x]) {
          lo = std::min(lo, x);
          hi = x + 1;
        }
      diff_lo[static_cast<size_t>(y)] = lo;
      diff_hi[static_cast<size_t>(y)] = hi;
    }
  });
  std::vector<int> win_lo(static_cast<size_t>(oh)), win_hi(static_cast<size_t>(oh));
  for (int y = 0; y < oh; ++y) {
    int lo = w, hi = 0;
    for (int j = 0; j < kh; ++j) {
      lo = std::min(lo, diff_lo[static_cast<size_t>(y + j)]);
      hi = std::max(hi, diff_hi[static_cast<size_t>(y + j)]);
    }
    // Window x covers pixels x .. x + kw - 1.
    win_lo[static_cast<size_t>(y)] = hi > lo ? std::max(0, lo - kw + 1) : 0;
    win_hi[static_cast<size_t>(y)] = hi > lo ? std::min(ow, hi) : 0;
  }

  // The row pass, for every image row that some window row below needs, over the columns
  // those windows need: rows[m][y * ow + x] for moment m.
  std::vector<int> row_lo(static_cast<size_t>(h), ow), row_hi(static_cast<size_t>(h), 0);
  for (int y = 0; y < oh; ++y) {
    if (win_hi[static_cast<size_t>(y)] <= win_lo[static_cast<size_t>(y)]) continue;
    for (int j = 0; j < kh; ++j) {
      const size_t r = static_cast<size_t>(y + j);
      row_lo[r] = std::min(row_lo[r], win_lo[static_cast<size_t>(y)]);
      row_hi[r] = std::max(row_hi[r], win_hi[static_cast<size_t>(y)]);
    }
  }
  // Not zeroed: only the entries the ranges above name are written and read.
  std::unique_ptr<double[]> rows[kMoments];
  for (auto& r : rows) r.reset(new double[static_cast<size_t>(h) * owide]);
  for_each_band(Bands{h, kBandRows}, threads, [&](int, int y0, int y1) {
    std::vector<double> v[kMoments];
    for (auto& m : v) m.resize(wide);
    for (int y = y0; y < y1; ++y) {
      const int x0 = row_lo[static_cast<size_t>(y)], x1 = row_hi[static_cast<size_t>(y)];
      if (x1 <= x0) continue;
      const double* a = &ya[static_cast<size_t>(y) * wide];
      const double* b = &yb[static_cast<size_t>(y) * wide];
      for (int x = x0; x < x1 + kw - 1; ++x) {
        v[0][static_cast<size_t>(x)] = a[x];
        v[1][static_cast<size_t>(x)] = b[x];
        v[2][static_cast<size_t>(x)] = a[x] * a[x];
        v[3][static_cast<size_t>(x)] = b[x] * b[x];
        v[4][static_cast<size_t>(x)] = a[x] * b[x];
      }
      for (int m = 0; m < kMoments; ++m) {
        double* out = &rows[m][static_cast<size_t>(y) * owide];
        const double* in = v[m].data();
        for (int x = x0; x < x1; ++x) out[x] = 0;
        for (int i = 0; i < kw; ++i) {
          const double k = kx[static_cast<size_t>(i)];
          for (int x = x0; x < x1; ++x) out[x] += k * in[x + i];
        }
      }
    }
  });

  // The column pass and each window's SSIM; a window with nothing differing is 1.
  constexpr double kC1 = (0.01 * 255) * (0.01 * 255);
  constexpr double kC2 = (0.03 * 255) * (0.03 * 255);
  std::vector<double> score(static_cast<size_t>(oh) * owide, 1.0);
  for_each_band(Bands{oh, kBandRows}, threads, [&](int, int y0, int y1) {
    std::vector<double> mu[kMoments];
    for (auto& m : mu) m.resize(owide);
    for (int y = y0; y < y1; ++y) {
      const int x0 = win_lo[static_cast<size_t>(y)], x1 = win_hi[static_cast<size_t>(y)];
      if (x1 <= x0) continue;
      for (int m = 0; m < kMoments; ++m) {
        double* out = mu[m].data();
        for (int x = x0; x < x1; ++x) out[x] = 0;
        for (int j = 0; j < kh; ++j) {
          const double k = ky[static_cast<size_t>(j)];
          const double* in = &rows[m][static_cast<size_t>(y + j) * owide];
          for (int x = x0; x < x1; ++x) out[x] += k * in[x];
        }
      }
      double* sc = &score[static_cast<size_t>(y) * owide];
      for (int x = x0; x < x1; ++x) {
        const double ma = mu[0][static_cast<size_t>(x)], mb = mu[1][static_cast<size_t>(x)];
        const double var_a = mu[2][static_cast<size_t>(x)] - ma * ma;
        const double var_b = mu[3][static_cast<size_t>(x)] - mb * mb;
        const double cov = mu[4][static_cast<size_t>(x)] - ma * mb;
        sc[x] = ((2 * ma * mb + kC1) * (2 * cov + kC2)) / ((ma * ma + mb * mb + kC1) * (var_a + var_b + kC2));
      }
    }
  });
  double sum = 0;
  for (const double v : score) sum += v;
  return sum / static_cast<double>(score.size());
}

double ssim_luma_unchecked(const Image& a, const Image& b, int threads) {
  if (a.width == 0 || a.height == 0) return 1.0;
  return ssim_plane(luma(a), luma(b), a.width, a.height, threads);
}

// Luma alone is blind to chroma: two flat images of equal luma (red against a darker green)
// score 1 whatever their colours. Each colour channel is therefore compared on its own.
double ssim_rgb_unchecked(const Image& a, const Image& b, int threads) {
  if (a.width == 0 || a.height == 0) return 1.0;
  double sum = 0;
  for (int c = 0; c < 3; ++c) sum += ssim_plane(channel(a, c), channel(b, c), a.width, a.height, threads);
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
  const int threads = worker_threads();

  const std::vector<uint8_t> edge = edge_mask(a, edge_threshold, threads);
  // Integer sums and maxima per band, combined after: the same whatever the bands.
  struct Partial {
    uint64_t channel_sum[3] = {0, 0, 0};
    int channel_max[3] = {0, 0, 0};
    uint64_t squared_sum = 0;
    uint64_t differing = 0, over = 0;
    RegionAccumulator edges, interiors;
  };
  const Bands bands{a.height, kBandRows};
  std::vector<Partial> parts(static_cast<size_t>(bands.count()));
  for_each_band(bands, threads, [&](int band, int y0, int y1) {
    Partial& pt = parts[static_cast<size_t>(band)];
    const size_t i0 = static_cast<size_t>(y0) * static_cast<size_t>(a.width);
    const size_t i1 = static_cast<size_t>(y1) * static_cast<size_t>(a.width);
    for (size_t i = i0; i < i1; ++i) {
      const uint8_t* p = &a.rgba[i * 4];
      const uint8_t* q = &b.rgba[i * 4];
      int worst = 0, sum = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const int e = channel_error(p[ch], q[ch]);
        pt.channel_sum[ch] += static_cast<uint64_t>(e);
        pt.channel_max[ch] = std::max(pt.channel_max[ch], e);
        pt.squared_sum += static_cast<uint64_t>(e * e);
        worst = std::max(worst, e);
        sum += e;
      }
      RegionAccumulator& region = edge[i] ? pt.edges : pt.interiors;
      ++region.pixels;
      region.error_sum += static_cast<uint64_t>(sum);
      region.max_error = std::max(region.max_error, worst);
      if (worst > 0) {
        ++region.differing;
        ++pt.differing;
      }
      if (worst > threshold) ++pt.over;
    }
  });
  Partial all;
  auto merge = [](RegionAccumulator& into, const RegionAccumulator& r) {
    into.pixels += r.pixels;
    into.error_sum += r.error_sum;
    into.max_error = std::max(into.max_error, r.max_error);
    into.differing += r.differing;
  };
  for (const Partial& pt : parts) {
    for (int ch = 0; ch < 3; ++ch) {
      all.channel_sum[ch] += pt.channel_sum[ch];
      all.channel_max[ch] = std::max(all.channel_max[ch], pt.channel_max[ch]);
    }
    all.squared_sum += pt.squared_sum;
    all.differing += pt.differing;
    all.over += pt.over;
    merge(all.edges, pt.edges);
    merge(all.interiors, pt.interiors);
  }

  const double samples = 3.0 * static_cast<double>(n);
  ChannelStats* stats[3] = {&c.r, &c.g, &c.b};
  for (int ch = 0; ch < 3; ++ch) {
    stats[ch]->max_abs = all.channel_max[ch];
    stats[ch]->mean_abs = static_cast<double>(all.channel_sum[ch]) / static_cast<double>(n);
  }
  c.max_abs_error = std::max({all.channel_max[0], all.channel_max[1], all.channel_max[2]});
  c.mean_abs_error =
      static_cast<double>(all.channel_sum[0] + all.channel_sum[1] + all.channel_sum[2]) / samples;
  if (all.squared_sum != 0) {
    const double mse = static_cast<double>(all.squared_sum) / samples;
    c.psnr_db = 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  c.ssim = ssim_rgb_unchecked(a, b, threads);
  c.differing_pixels = static_cast<int>(all.differing);
  c.pixels_over_threshold = static_cast<int>(all.over);
  c.edges = all.edges.stats();
  c.interiors = all.interiors.stats();
  return c;
}

double ssim_luma(const Image& a, const Image& b) {
  check_pair(a, b, "ssim_luma");
  return ssim_luma_unchecked(a, b, worker_threads());
}

double ssim_rgb(const Image& a, const Image& b) {
  check_pair(a, b, "ssim_rgb");
  return ssim_rgb_unchecked(a, b, worker_threads());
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
