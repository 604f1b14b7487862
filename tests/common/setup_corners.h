// Setup's directed corner triangles, vertex positions in 1/16 pixel: the guard band's and the
// port's extremes, 1 x 4096 slivers, area-1 triangles, triangles on pixel edges and around the
// viewport, and zero-area ones (each such name starts "zero area"). The C++ core's fast paths
// (tests/unit/test_core_setup64.cpp) and the setup RTL (tests/rtl/test_setup_rtl.cpp) both run
// them; each adds values of its own.
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/core/setup_if.h"

namespace rg1::test {

// A triangle at these positions, its attribute values left to the test.
inline core::SetupInput tri(int64_t x0, int64_t y0, int64_t x1, int64_t y1, int64_t x2, int64_t y2) {
  core::SetupInput in;
  const int64_t x[3] = {x0, x1, x2}, y[3] = {y0, y1, y2};
  for (int i = 0; i < 3; ++i) {
    in.xs[i] = static_cast<int32_t>(x[i]);
    in.ys[i] = static_cast<int32_t>(y[i]);
  }
  return in;
}

struct CornerTriangle {
  const char* name;
  core::SetupInput in;
};

// `port`: the largest coordinate the setup RTL's input takes (SetupRtl::kMaxCoord).
inline std::vector<CornerTriangle> setup_corner_triangles(int32_t port) {
  const int32_t G = 4096 * 16, M = 98304, R = port;  // guard band, contract, port
  return {
      {"guard band, full", tri(-G, -G, G, -G, -G, G)},
      {"guard band, far corner", tri(G, G, -G, G, G, -G)},
      {"guard band, all four corners' half", tri(-G, -G, G, G, G, -G)},
      {"contract range corners", tri(-M, -M, M, -M, -M, M)},
      {"port range corners", tri(-R, -R, R, -R, -R, R)},
      {"port range, opposite", tri(R, R, -R, R, R, -R)},
      {"vertical sliver 1 x 4096", tri(488, -32000, 504, -32000, 488, 33536)},
      {"horizontal sliver 4096 x 1", tri(-32000, 328, 33536, 328, -32000, 344)},
      {"diagonal sliver", tri(-24000, -24000, 41536, 41536, -23984, -24000)},
      {"sliver 1/16 wide", tri(4800, -32000, 4801, -32000, 4800, 33536)},
      {"long sliver across the guard band", tri(-G, -G, G, G, G, G + 1)},
      {"area 1, short", tri(0, 0, 1, 0, 0, 1)},
      {"area 1, long", tri(0, 0, G, 1, G - 1, 1)},
      {"area 1, at the port range", tri(-R, -R, R, -R + 1, R - 1, -R + 1)},
      {"one pixel on pixel edges", tri(160, 160, 176, 160, 160, 176)},
      {"edges through pixel centres", tri(72, 72, 808, 72, 72, 648)},
      {"bbox at the origin, negative coordinates", tri(-1, -1, 15, -1, -1, 15)},
      {"left of the viewport", tri(-200, 10, -17, 10, -200, 300)},
      {"above the viewport", tri(10, -300, 200, -300, 10, -17)},
      {"right of the viewport", tri(640 * 16, 10, 650 * 16, 10, 640 * 16, 200)},
      {"just inside the right edge", tri(640 * 16 - 1, 10, 650 * 16, 10, 640 * 16 - 1, 200)},
      {"zero area: coincident", tri(100, 100, 100, 100, 100, 100)},
      {"zero area: two coincident", tri(100, 100, 100, 100, 300, 500)},
      {"zero area: collinear", tri(0, 0, 1000, 500, 2000, 1000)},
      {"zero area: collinear, other order", tri(2000, 1000, 1000, 500, 0, 0)},
      {"zero area: collinear at the port range", tri(-R, -R, 0, 0, R, R)},
  };
}

}  // namespace rg1::test
