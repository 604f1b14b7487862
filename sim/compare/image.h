// Images as the simulator passes them around: 8-bit RGBA, row 0 at the top.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rg1 {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, R G B A

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}
  uint8_t* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  bool operator==(const Image& o) const {
    return width == o.width && height == o.height && rgba == o.rgba;
  }
};

}  // namespace rg1
