// Wall time of the golden model per mode on a demo-like scene (640 x 480, ~2,900 triangles).
// The figures are printed for the record; the assertion holds the spec mode's budget ("well
// under a second") in optimised builds without sanitizers.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/unit/golden_test_util.h"

namespace {

using namespace golden_test;
using rg1::golden::Options;

bool timing_meaningful() {
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG) || !defined(__OPTIMIZE__)
  return false;
#else
  return true;
#endif
}

// RG1_GOLDEN_DUMP=dir writes the four images as binary PPM, to look at.
void dump(const rg1::Image& im, const char* name) {
  const char* dir = std::getenv("RG1_GOLDEN_DUMP");
  if (!dir) return;
  const std::string path = std::string(dir) + "/" + name + ".ppm";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6\n%d %d\n255\n", im.width, im.height);
  for (size_t i = 0; i < im.rgba.size(); i += 4) std::fwrite(&im.rgba[i], 1, 3, f);
  std::fclose(f);
}

TEST(Golden, WallTimeOnADemoLikeScene) {
  const Scene s = demo_like_scene();
  Options spec;
  Options phong;
  phong.shading = rg1::scene::Shading::Phong;
  Options ideal8 = ideal(8);
  Options ideal8_phong = ideal(8);
  ideal8_phong.shading = rg1::scene::Shading::Phong;
  const auto rs = draw(s, spec);
  const auto rp = draw(s, phong);
  const auto ri = draw(s, ideal8);
  const auto rip = draw(s, ideal8_phong);
  std::printf("golden wall time, %lld triangles in, %lld rasterized, %lld fragments (spec):\n",
              static_cast<long long>(rs.counts.triangles_in), static_cast<long long>(rs.counts.rasterized),
              static_cast<long long>(rs.counts.pixels_drawn));
  std::printf("  spec gouraud 1x   %.3f s\n  spec phong 1x     %.3f s\n  ideal 8x8 gouraud %.3f s\n"
              "  ideal 8x8 phong   %.3f s\n",
              rs.wall_seconds, rp.wall_seconds, ri.wall_seconds, rip.wall_seconds);
  dump(rs.image, "spec_gouraud");
  dump(rp.image, "spec_phong");
  dump(ri.image, "ideal8_gouraud");
  dump(rip.image, "ideal8_phong");
  EXPECT_GT(rs.counts.triangles_in, 2500);
  EXPECT_GT(rs.counts.pixels_drawn, 100000);
  EXPECT_GT(rs.counts.back, 1000);
  if (timing_meaningful()) {
    EXPECT_LT(rs.wall_seconds, 0.5);
  }
}

}  // namespace
