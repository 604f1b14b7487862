#include "sim/golden/resolve.h"

#include <algorithm>

#include "sim/golden/color.h"
#include "sim/golden/numeric.h"

namespace rg1::golden {

void accumulator_init(Accumulator& acc, int width, int height) {
  acc.width = width;
  acc.height = height;
  acc.sum.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 3, 0.0);
}

void accumulate(const SampleLayer& layer, const LayerBuffers& buf, Accumulator& acc) {
  accumulate(layer, buf, acc, 0, acc.height);
}

void accumulate(const SampleLayer& layer, const LayerBuffers& buf, Accumulator& acc, int y0, int y1) {
  const double w = layer.weight;
  auto add = [&](int px, int py, const double* c) {
    if (px < 0 || py < 0 || px >= acc.width || py >= acc.height) return;
    double* s = &acc.sum[(static_cast<size_t>(py) * static_cast<size_t>(acc.width) + static_cast<size_t>(px)) * 3];
    for (int ch = 0; ch < 3; ++ch) s[ch] += w * c[ch];
  };
  if (layer.corner_splat) {
    // Pixel (x, y) owns the corner sample at its top-left and reads the three of its right and
    // lower neighbours; the last column and row have no neighbour there and reuse their own
    // column or row (clamp to the edge), so a quincunx buffer is exactly 2 samples per pixel.
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < acc.width; ++x)
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int i = std::min(x + dx, acc.width - 1), j = std::min(y + dy, acc.height - 1) - buf.j_base;
            add(x, y, &buf.color[(static_cast<size_t>(j) * static_cast<size_t>(buf.nx) + static_cast<size_t>(i)) * 3]);
          }
    return;
  }
  for (int j = y0; j < std::min(y1, buf.ny); ++j) {
    for (int i = 0; i < buf.nx; ++i) {
      const double* c =
          &buf.color[(static_cast<size_t>(j - buf.j_base) * static_cast<size_t>(buf.nx) + static_cast<size_t>(i)) * 3];
      add(i, j, c);
    }
  }
}

void resolve_output(const Accumulator& acc, int weight_den, const OutputFormat& fmt, Image& image,
                    std::vector<float>* linear) {
  image = Image(acc.width, acc.height);
  if (linear) linear->assign(static_cast<size_t>(acc.width) * static_cast<size_t>(acc.height) * 3, 0.0f);
  const int64_t den = weight_den;
  for (int y = 0; y < acc.height; ++y) {
    for (int x = 0; x < acc.width; ++x) {
      const size_t p = static_cast<size_t>(y) * static_cast<size_t>(acc.width) + static_cast<size_t>(x);
      int rgb[3];
      for (int ch = 0; ch < 3; ++ch) {
        const double s = acc.sum[p * 3 + ch];
        if (fmt.spec) {
          // The sums are exact integers: round half up, (sum + den/2) / den.
          const int64_t si = static_cast<int64_t>(s);
          rgb[ch] = static_cast<int>(std::clamp<int64_t>((si + den / 2) / den, 0, 255));
          if (linear) (*linear)[p * 3 + ch] = static_cast<float>(s / static_cast<double>(den) / 255.0);
        } else {
          const double v = clamp01(s / static_cast<double>(den));
          rgb[ch] = static_cast<int>(round_half_up(v * 255.0));
          if (linear) (*linear)[p * 3 + ch] = static_cast<float>(v);
        }
      }
      if (fmt.color565) through_565(rgb, fmt.dither, x, y);
      uint8_t* o = image.at(x, y);
      for (int ch = 0; ch < 3; ++ch) o[ch] = static_cast<uint8_t>(rgb[ch]);
      o[3] = 255;
    }
  }
}

}  // namespace rg1::golden
