// Parallel.*: the golden model and the comparison run in bands of rows on several threads
// (sim/compare/parallel.h); every output must be the serial run's, bit for bit, at any thread
// count, and the comparison's SSIM must be the textbook separable filter's (written out below,
// as the metric was computed before it skipped windows that hold no difference).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/compare/metrics.h"
#include "sim/compare/parallel.h"
#include "sim/golden/golden.h"
#include "sim/golden/setup.h"
#include "sim/scene/loader.h"
#include "tests/unit/compare_test_support.h"

namespace rg1 {
namespace {

using testing_support::Lcg;
using testing_support::random_image;

// Bitwise, so NaN depth entries compare equal to NaN and -0 differs from +0.
template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_result(const golden::Result& serial, const golden::Result& par, const std::string& what) {
  EXPECT_TRUE(serial.image == par.image) << what;
  EXPECT_TRUE(same_bits(serial.depth, par.depth)) << what;
  EXPECT_TRUE(same_bits(serial.ambiguous, par.ambiguous)) << what;
  EXPECT_TRUE(same_bits(serial.edge, par.edge)) << what;
  EXPECT_TRUE(same_bits(serial.linear_rgb, par.linear_rgb)) << what;
  EXPECT_EQ(serial.counts.samples_covered, par.counts.samples_covered) << what;
  EXPECT_EQ(serial.counts.pixels_drawn, par.counts.pixels_drawn) << what;
  EXPECT_EQ(serial.counts.rasterized, par.counts.rasterized) << what;
}

// RG1_THREADS for the duration of one call: the count worker_threads() gives the golden model
// and the comparison (1 is the serial definition).
template <typename Fn>
auto with_threads(int n, Fn fn) {
  const char* old = std::getenv("RG1_THREADS");
  const std::string saved = old ? old : "";
  setenv("RG1_THREADS", std::to_string(n).c_str(), 1);
  auto r = fn();
  if (old) setenv("RG1_THREADS", saved.c_str(), 1); else unsetenv("RG1_THREADS");
  return r;
}

scene::Scene load(const std::string& name) { return scene::load_scene(std::string(RG1_SOURCE_DIR) + "/" + name); }

TEST(Parallel, BandsCoverEveryRowOnce) {
  for (int rows : {0, 1, 7, 8, 9, 480, 1001}) {
    for (int threads : {1, 2, 3, 16}) {
      std::vector<std::atomic<int>> seen(static_cast<size_t>(rows));
      for (auto& s : seen) s = 0;
      for_each_band(Bands{rows, 8}, threads, [&](int b, int y0, int y1) {
        EXPECT_EQ(y0, 8 * b);
        for (int y = y0; y < y1; ++y) ++seen[static_cast<size_t>(y)];
      });
      for (int y = 0; y < rows; ++y) ASSERT_EQ(seen[static_cast<size_t>(y)], 1) << rows << " rows, " << threads << " threads, row " << y;
    }
  }
}

TEST(Parallel, ABandsExceptionReachesTheCaller) {
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(for_each_band(Bands{100, 1}, threads,
                               [&](int b, int, int) {
                                 ++ran;
                                 if (b == 37) throw std::runtime_error("band 37");
                               }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 1);
  }
}

TEST(Parallel, WorkerThreadsFollowsRg1Threads) {
  const char* old = std::getenv("RG1_THREADS");
  const std::string saved = old ? old : "";
  setenv("RG1_THREADS", "3", 1);
  EXPECT_EQ(worker_threads(), 3);
  setenv("RG1_THREADS", "0", 1);  // not a count: the host's
  EXPECT_GE(worker_threads(), 1);
  if (old) setenv("RG1_THREADS", saved.c_str(), 1); else unsetenv("RG1_THREADS");
}

// Every scene of scenes/ (flat, Gouraud, fog, every supersampling pattern including quincunx's
// corner samples, which a pixel reads from the rows below it), spec mode and the dense ideal
// reference, at several frames.
TEST(Parallel, GoldenIsTheSerialRunAtEveryThreadCount) {
  const char* scenes[] = {"scenes/demo.json", "scenes/aa_edges.json", "scenes/fog.json", "scenes/lights.json",
                          "scenes/spin.json", "scenes/z16_artifacts.json"};
  for (const char* name : scenes) {
    scene::Scene s = load(name);
    for (scene::AAMode aa : {scene::AAMode::None, scene::AAMode::Quincunx, scene::AAMode::Rotated4}) {
      for (golden::Mode mode : {golden::Mode::Spec, golden::Mode::Ideal}) {
        golden::Options o;
        o.mode = mode;
        o.want_linear_rgb = true;
        if (mode == golden::Mode::Ideal) o.ideal_samples_per_axis = 2;  // four layers: enough to order
        if (aa != scene::AAMode::None) o.aa = aa;
        const int frame = s.frames > 1 ? s.frames / 2 : 0;
        const golden::Result serial = with_threads(1, [&] { return golden::render(s, o, frame); });
        for (int threads : {2, 3, 7}) {
          expect_same_result(serial, with_threads(threads, [&] { return golden::render(s, o, frame); }),
                             std::string(name) + " aa " + std::to_string(static_cast<int>(aa)) + " mode " +
                                 std::to_string(static_cast<int>(mode)) + ", " + std::to_string(threads) + " threads");
        }
      }
    }
  }
}

// ---- the comparison ------------------------------------------------------------------------

// SSIM as the metric defines it, computed over every window with no shortcut: the separable
// 11-tap Gaussian (sigma 1.5), a row pass then a column pass, each sum from its first tap up.
std::vector<double> kernel(int n) {
  std::vector<double> k(static_cast<size_t>(n));
  const double c = (n - 1) / 2.0;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    k[static_cast<size_t>(i)] = std::exp(-(i - c) * (i - c) / (2 * 1.5 * 1.5));
    sum += k[static_cast<size_t>(i)];
  }
  for (double& v : k) v /= sum;
  return k;
}

std::vector<double> filter(const std::vector<double>& src, int w, int h, const std::vector<double>& kx,
                           const std::vector<double>& ky) {
  const int kw = static_cast<int>(kx.size()), kh = static_cast<int>(ky.size()), ow = w - kw + 1, oh = h - kh + 1;
  std::vector<double> rows(static_cast<size_t>(h * ow)), out(static_cast<size_t>(oh * ow));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int i = 0; i < kw; ++i) s += kx[static_cast<size_t>(i)] * src[static_cast<size_t>(y * w + x + i)];
      rows[static_cast<size_t>(y * ow + x)] = s;
    }
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int j = 0; j < kh; ++j) s += ky[static_cast<size_t>(j)] * rows[static_cast<size_t>((y + j) * ow + x)];
      out[static_cast<size_t>(y * ow + x)] = s;
    }
  return out;
}

double textbook_ssim_plane(const std::vector<double>& a, const std::vector<double>& b, int w, int h) {
  std::vector<double> aa(a.size()), bb(a.size()), ab(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    aa[i] = a[i] * a[i];
    bb[i] = b[i] * b[i];
    ab[i] = a[i] * b[i];
  }
  const std::vector<double> kx = kernel(std::min(11, w)), ky = kernel(std::min(11, h));
  const auto ma = filter(a, w, h, kx, ky), mb = filter(b, w, h, kx, ky), eaa = filter(aa, w, h, kx, ky),
             ebb = filter(bb, w, h, kx, ky), eab = filter(ab, w, h, kx, ky);
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0;
  for (size_t i = 0; i < ma.size(); ++i) {
    const double va = eaa[i] - ma[i] * ma[i], vb = ebb[i] - mb[i] * mb[i], cov = eab[i] - ma[i] * mb[i];
    sum += ((2 * ma[i] * mb[i] + c1) * (2 * cov + c2)) / ((ma[i] * ma[i] + mb[i] * mb[i] + c1) * (va + vb + c2));
  }
  return sum / static_cast<double>(ma.size());
}

double textbook_ssim_rgb(const Image& a, const Image& b) {
  double sum = 0;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> pa(static_cast<size_t>(a.width * a.height)), pb(pa.size());
    for (size_t i = 0; i < pa.size(); ++i) {
      pa[i] = a.rgba[i * 4 + static_cast<size_t>(c)];
      pb[i] = b.rgba[i * 4 + static_cast<size_t>(c)];
    }
    sum += textbook_ssim_plane(pa, pb, a.width, a.height);
  }
  return sum / 3.0;
}

// Pairs with differences everywhere, nowhere, in one pixel, in sparse clusters (as a chip and
// the golden model differ), and in one channel only; sizes below, at and above the window.
std::vector<std::pair<Image, Image>> image_pairs() {
  std::vector<std::pair<Image, Image>> v;
  Lcg rng(2026);
  const int sizes[][2] = {{640, 480}, {97, 61}, {11, 11}, {12, 30}, {5, 40}, {40, 3}, {1, 1}};
  for (const auto& sz : sizes) {
    const int w = sz[0], h = sz[1];
    const Image a = random_image(w, h, rng.next());
    v.emplace_back(a, random_image(w, h, rng.next()));
    v.emplace_back(a, a);
    Image one = a;
    one.at(w / 2, h / 2)[1] ^= 0x10;
    v.emplace_back(a, one);
    Image sparse = a;
    for (int k = 0; k < w * h / 200 + 1; ++k) {
      const int x = static_cast<int>(rng.next() % static_cast<uint32_t>(w)), y = static_cast<int>(rng.next() % static_cast<uint32_t>(h));
      const int len = 1 + static_cast<int>(rng.next() % 6u);
      for (int d = 0; d < len && x + d < w; ++d) sparse.at(x + d, y)[rng.next() % 3u] = rng.byte();
    }
    v.emplace_back(a, sparse);
    Image corner = a;
    corner.at(w - 1, h - 1)[2] ^= 1;
    corner.at(0, 0)[0] ^= 1;
    v.emplace_back(a, corner);
  }
  return v;
}

TEST(Parallel, CompareIsTheSerialRunAndSsimTheTextbookOne) {
  for (const auto& [a, b] : image_pairs()) {
    const std::string what = std::to_string(a.width) + "x" + std::to_string(a.height);
    const Comparison serial = with_threads(1, [&] { return compare(a, b); });
    EXPECT_TRUE(same_bits(serial.ssim, textbook_ssim_rgb(a, b)))
        << what << ": " << serial.ssim << " against " << textbook_ssim_rgb(a, b);
    for (int threads : {2, 3, 8}) {
      const Comparison p = with_threads(threads, [&] { return compare(a, b); });
      EXPECT_TRUE(same_bits(serial.ssim, p.ssim)) << what;
      EXPECT_TRUE(same_bits(serial.psnr_db, p.psnr_db)) << what;
      EXPECT_TRUE(same_bits(serial.mean_abs_error, p.mean_abs_error)) << what;
      EXPECT_EQ(serial.max_abs_error, p.max_abs_error) << what;
      EXPECT_EQ(serial.differing_pixels, p.differing_pixels) << what;
      EXPECT_EQ(serial.pixels_over_threshold, p.pixels_over_threshold) << what;
      EXPECT_EQ(serial.edges.pixels, p.edges.pixels) << what;
      EXPECT_EQ(serial.edges.differing_pixels, p.edges.differing_pixels) << what;
      EXPECT_EQ(serial.edges.max_abs_error, p.edges.max_abs_error) << what;
      EXPECT_TRUE(same_bits(serial.edges.mean_abs_error, p.edges.mean_abs_error)) << what;
      EXPECT_EQ(serial.interiors.pixels, p.interiors.pixels) << what;
      EXPECT_EQ(serial.interiors.differing_pixels, p.interiors.differing_pixels) << what;
      EXPECT_TRUE(same_bits(serial.interiors.mean_abs_error, p.interiors.mean_abs_error)) << what;
      EXPECT_TRUE(same_bits(serial.r.mean_abs, p.r.mean_abs) && same_bits(serial.g.mean_abs, p.g.mean_abs) &&
                  same_bits(serial.b.mean_abs, p.b.mean_abs))
          << what;
      EXPECT_TRUE(same_bits(with_threads(1, [&] { return ssim_luma(a, b); }),
                            with_threads(threads, [&] { return ssim_luma(a, b); })))
          << what;
    }
  }
}

// The edge split: a pixel is an edge when one of its eight neighbours differs from it by more
// than the threshold, counted here pixel by pixel.
TEST(Parallel, EdgeSplitIsTheNeighbourRule) {
  Lcg rng(7);
  Image a(53, 37), b(53, 37);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      // Flat blocks with steps between them, so both classes are populated.
      const uint8_t v = static_cast<uint8_t>(((x / 7) + (y / 5)) % 3 * 40 + (rng.next() % 3u));
      for (int c = 0; c < 3; ++c) a.at(x, y)[c] = v;
      a.at(x, y)[3] = 255;
      for (int c = 0; c < 4; ++c) b.at(x, y)[c] = a.at(x, y)[c];
      if (rng.next() % 4u == 0) b.at(x, y)[0] = static_cast<uint8_t>(v + 1);
    }
  int edge_pixels = 0, edge_differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
          for (int c = 0; c < 3; ++c) edge = edge || std::abs(a.at(x, y)[c] - a.at(nx, ny)[c]) > kDefaultEdgeThreshold;
        }
      edge_pixels += edge;
      edge_differing += edge && a.at(x, y)[0] != b.at(x, y)[0];
    }
  for (int threads : {1, 2, 5}) {
    const Comparison c = with_threads(threads, [&] { return compare(a, b); });
    EXPECT_EQ(c.edges.pixels, edge_pixels);
    EXPECT_EQ(c.edges.differing_pixels, edge_differing);
    EXPECT_EQ(c.edges.pixels + c.interiors.pixels, a.width * a.height);
  }
}

}  // namespace
}  // namespace rg1

namespace rg1 {
namespace {

// round_plane divides in 64 bits when its operands allow: the same result as the 128-bit
// floor division on random operands of every size and on the boundaries of the fast path.
TEST(Parallel, GoldenRoundPlaneFastPathIsThe128BitDivision) {
  using golden::i128;
  auto reference = [](i128 num, int64_t den) {
    const i128 d = den, a = 2 * num + 256 * d, b = 512 * d;
    const i128 q = a / b;
    return static_cast<int64_t>((a % b != 0 && a < 0) ? q - 1 : q);
  };
  Lcg rng(99);
  auto r64 = [&] { return (static_cast<uint64_t>(rng.next()) << 40) ^ (static_cast<uint64_t>(rng.next()) << 16) ^ rng.next(); };
  const i128 edge = static_cast<i128>(1) << 62;
  std::vector<std::pair<i128, int64_t>> cases;
  for (int k = 0; k < 200000; ++k) {
    const int bits_n = static_cast<int>(rng.next() % 100u), bits_d = 1 + static_cast<int>(rng.next() % 52u);
    i128 n = static_cast<i128>(r64()) << 36 ^ static_cast<i128>(r64());
    n >>= (127 - bits_n);
    if (rng.next() & 1) n = -n;
    int64_t d = static_cast<int64_t>(r64() >> (64 - bits_d));
    if (d == 0) d = 1;
    if (rng.next() & 1) d = -d;
    cases.emplace_back(n, d);
  }
  for (i128 n : {edge / 2 - 1, edge / 2, -edge / 2, -edge / 2 + 1, edge, -edge, i128{0}, i128{-1}, i128{1}})
    for (int64_t d : {int64_t{1}, int64_t{-1}, int64_t{3}, (int64_t{1} << 52) - 1, -(int64_t{1} << 52), int64_t{1} << 53})
      cases.emplace_back(n, d);
  for (const auto& [n, d] : cases)
    ASSERT_EQ(golden::round_plane(n, d), reference(n, d))
        << static_cast<long long>(n >> 64) << ":" << static_cast<unsigned long long>(n) << " / " << d;
}

}  // namespace
}  // namespace rg1
