#include "rtl_model/core/resolve_unit.h"

#include <cstring>
#include <vector>

#include "rtl_model/core/color.h"
#include "rtl_model/core/color_tables.h"

namespace rg1::core {

namespace {

// Bytes from the first sample byte to one past the last: [base, base + extent).
uint64_t sample_extent(const ResolveJob& j, uint32_t cb, uint32_t planes) {
  return uint64_t{planes - 1} * j.plane_bytes + uint64_t{j.height - 1} * j.sample_pitch + uint64_t{j.width} * cb;
}

uint64_t out_extent(const ResolveJob& j, uint32_t cb) {
  return uint64_t{j.height - 1} * j.out_pitch + uint64_t{j.width} * cb;
}

bool inside(const VideoMemory& mem, uint32_t base, uint64_t bytes) {
  return bytes <= mem.size() && base <= mem.size() - bytes;
}

uint32_t planes_of(const ResolveJob& j) { return j.mode == AaMode::Quincunx ? 2u : j.count; }

}  // namespace

const char* resolve_job_error(const ResolveJob& j, const VideoMemory& mem) {
  if (j.width == 0 || j.height == 0) return nullptr;  // nothing to read or write
  if (j.mode != AaMode::Quincunx && (j.count < 1 || j.count > 16)) return "box resolve needs 1..16 samples";
  const uint32_t cb = color_bytes(j.rgb565);
  if (j.sample_base % cb || j.plane_bytes % cb || j.sample_pitch % cb || j.out_base % cb || j.out_pitch % cb)
    return "resolve address not a multiple of the sample size";
  const uint64_t in = sample_extent(j, cb, planes_of(j)), out = out_extent(j, cb);
  if (!inside(mem, j.sample_base, in) || !inside(mem, j.out_base, out)) return "resolve outside video memory";
  if (uint64_t{j.out_base} < j.sample_base + in && uint64_t{j.sample_base} < j.out_base + out)
    return "resolve output overlaps the sample planes";
  return nullptr;
}

namespace {

// One sample's 8-bit channels, from a sample-plane pointer.
template <bool kRgb565>
inline void read_sample(const uint8_t* p, const ColorTables& ct, uint32_t c[3]) {
  if constexpr (kRgb565) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    ct.unpack565(v, c);
  } else {
    for (int k = 0; k < 3; ++k) c[k] = p[k];
  }
}

// The frame row by row, each plane's row found once; per pixel, the filter of docs/arithmetic.md
// (Supersampling). `mean[acc]` is the box filter's (acc + n/2) / n for every sum of n samples.
template <bool kRgb565, bool kQuincunx>
void resolve_rows(const ResolveJob& j, VideoMemory& mem, const ColorTables& ct, const uint8_t* mean) {
  constexpr uint32_t cb = kRgb565 ? 2 : 4;
  const uint32_t W = j.width, H = j.height, n = j.count;
  const uint8_t* planes[16];
  for (uint32_t y = 0; y < H; ++y) {
    const uint32_t row = j.sample_base + y * j.sample_pitch;
    if constexpr (kQuincunx) {
      // Corners past the last row or column repeat the edge.
      const uint32_t y1 = y + 1 < H ? y + 1 : y;
      planes[0] = mem.raw(row);
      planes[1] = mem.raw(j.sample_base + j.plane_bytes + y * j.sample_pitch);
      planes[2] = mem.raw(j.sample_base + j.plane_bytes + y1 * j.sample_pitch);
    } else {
      for (uint32_t s = 0; s < n; ++s) planes[s] = mem.raw(row + s * j.plane_bytes);
    }
    uint8_t* dst = mem.raw(j.out_base + y * j.out_pitch);
    for (uint32_t x = 0; x < W; ++x) {
      uint32_t acc[3] = {0, 0, 0}, c[3], out[3];
      if constexpr (kQuincunx) {
        // 1/2 centre + 1/8 for each of the four corners.
        read_sample<kRgb565>(planes[0] + x * cb, ct, c);
        for (int k = 0; k < 3; ++k) acc[k] = 4 * c[k];
        const uint32_t xs[2] = {x, x + 1 < W ? x + 1 : x};
        for (int jy = 0; jy < 2; ++jy)
          for (int ix = 0; ix < 2; ++ix) {
            read_sample<kRgb565>(planes[1 + jy] + xs[ix] * cb, ct, c);
            for (int k = 0; k < 3; ++k) acc[k] += c[k];
          }
        for (int k = 0; k < 3; ++k) out[k] = (acc[k] + 4) / 8;
      } else {
        for (uint32_t s = 0; s < n; ++s) {
          read_sample<kRgb565>(planes[s] + x * cb, ct, c);
          for (int k = 0; k < 3; ++k) acc[k] += c[k];
        }
        for (int k = 0; k < 3; ++k) out[k] = mean[acc[k]];
      }
      if constexpr (kRgb565) {
        const uint16_t v = ct.pack565(out[0], out[1], out[2], ColorTables::row(j.dither, static_cast<int>(x), static_cast<int>(y)));
        std::memcpy(dst + x * 2, &v, 2);
      } else {
        const uint32_t v = pack8888(out[0], out[1], out[2]);
        std::memcpy(dst + x * 4, &v, 4);
      }
    }
  }
}

}  // namespace

bool ResolveUnitCore::resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) {
  r = ResolveResult{};
  if (resolve_job_error(j, mem)) return false;
  if (j.width == 0 || j.height == 0) return true;  // nothing to do, and the count is unchecked
  const ColorTables& ct = color_tables();
  const bool quincunx = j.mode == AaMode::Quincunx;
  // The box filter's rounded mean of every possible sum: n*255 + 1 divisions for the frame
  // instead of three a pixel.
  std::vector<uint8_t> mean;
  if (!quincunx) {
    const uint32_t n = j.count;
    mean.resize(size_t{255} * n + 1);
    for (uint32_t acc = 0; acc < mean.size(); ++acc) mean[acc] = static_cast<uint8_t>((acc + n / 2) / n);
  }
  if (j.rgb565) {
    quincunx ? resolve_rows<true, true>(j, mem, ct, mean.data()) : resolve_rows<true, false>(j, mem, ct, mean.data());
  } else {
    quincunx ? resolve_rows<false, true>(j, mem, ct, mean.data()) : resolve_rows<false, false>(j, mem, ct, mean.data());
  }
  r.pixels = j.width * j.height;
  return true;
}

}  // namespace rg1::core
