#include "sim/golden/samples.h"

#include <algorithm>
#include <cstdint>

namespace rg1::golden {

namespace {

uint64_t mix64(uint64_t z) {
  // splitmix64's finaliser: every input bit reaches every output bit.
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double unit_from(uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace

std::vector<glm::ivec2> pattern_offsets(scene::AAMode mode,
                                        const std::vector<glm::ivec2>& jitter) {
  using scene::AAMode;
  switch (mode) {
    case AAMode::None:
      return {{8, 8}};
    case AAMode::Grid2x2:
      return {{4, 4}, {12, 4}, {4, 12}, {12, 12}};
    case AAMode::Grid4x4: {
      std::vector<glm::ivec2> o;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) o.push_back({2 + 4 * i, 2 + 4 * j});
      return o;
    }
    case AAMode::Rotated4:
      // A 2x2 grid rotated by atan(1/3): every sample has its own row and column, so near
      // horizontal and near vertical edges see four coverage steps instead of two.
      return {{6, 2}, {14, 6}, {2, 10}, {10, 14}};
    case AAMode::Random: {
      if (jitter.empty()) return {{8, 8}};
      std::vector<glm::ivec2> o;
      for (const glm::ivec2& j : jitter) o.push_back(glm::clamp(j, glm::ivec2(0), glm::ivec2(15)));
      return o;
    }
    case AAMode::Quincunx:
      return {{8, 8}, {0, 0}};
  }
  return {{8, 8}};
}

SamplePattern make_pattern(scene::AAMode mode, const std::vector<glm::ivec2>& jitter, int width,
                           int height) {
  SamplePattern p;
  const std::vector<glm::ivec2> offs = pattern_offsets(mode, jitter);
  if (mode == scene::AAMode::Quincunx) {
    SampleLayer centre;
    centre.nx = width;
    centre.ny = height;
    centre.weight = 4;
    SampleLayer corner;
    corner.nx = width;
    corner.ny = height;
    corner.ox16 = 0;
    corner.oy16 = 0;
    corner.weight = 1;
    corner.corner_splat = true;
    p.layers = {centre, corner};
    p.weight_den = 8;  // 4 (centre) + 4 corners x 1
    return p;
  }
  for (const glm::ivec2& o : offs) {
    SampleLayer l;
    l.nx = width;
    l.ny = height;
    l.ox16 = o.x;
    l.oy16 = o.y;
    p.layers.push_back(l);
  }
  p.weight_den = static_cast<int>(p.layers.size());
  return p;
}

SamplePattern make_stratified(int n, int width, int height) {
  n = std::clamp(n, 1, 64);
  SamplePattern p;
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) {
      SampleLayer l;
      l.nx = width;
      l.ny = height;
      l.stratified = true;
      l.sx = sx;
      l.sy = sy;
      l.n = n;
      p.layers.push_back(l);
    }
  }
  p.weight_den = n * n;
  return p;
}

glm::dvec2 stratified_jitter(int i, int j, int sx, int sy) {
  const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(i)) << 40) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(j)) << 16) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(sx)) << 8) ^
                       static_cast<uint64_t>(static_cast<uint32_t>(sy));
  const uint64_t h1 = mix64(key);
  const uint64_t h2 = mix64(h1 ^ 0x5851f42d4c957f2dull);
  return {unit_from(h1), unit_from(h2)};
}

}  // namespace rg1::golden
