#include "rtl_model/core/resolve_unit.h"

#include <cstring>

#include "rtl_model/core/color.h"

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

bool ResolveUnitCore::resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) {
  r = ResolveResult{};
  if (resolve_job_error(j, mem)) return false;
  const uint32_t cb = color_bytes(j.rgb565);
  auto sample = [&](uint32_t s, uint32_t x, uint32_t y, uint32_t rgb[3]) {
    const uint8_t* p = mem.raw(j.sample_base + s * j.plane_bytes + y * j.sample_pitch + x * cb);
    if (j.rgb565) {
      uint16_t v;
      std::memcpy(&v, p, 2);
      uint8_t c8[3];
      unpack565(v, c8);
      for (int k = 0; k < 3; ++k) rgb[k] = c8[k];
    } else {
      for (int k = 0; k < 3; ++k) rgb[k] = p[k];
    }
  };
  const bool quincunx = j.mode == AaMode::Quincunx;
  const uint32_t W = j.width, H = j.height, n = j.count;
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      uint32_t acc[3] = {0, 0, 0}, c[3], out[3];
      if (quincunx) {
        // 1/2 centre + 1/8 for each of the four corners; corners past the last row or column
        // repeat the edge (docs/arithmetic.md, Supersampling).
        sample(0, x, y, c);
        for (int k = 0; k < 3; ++k) acc[k] = 4 * c[k];
        const uint32_t xs[2] = {x, x + 1 < W ? x + 1 : x}, ys[2] = {y, y + 1 < H ? y + 1 : y};
        for (int jy = 0; jy < 2; ++jy)
          for (int ix = 0; ix < 2; ++ix) {
            sample(1, xs[ix], ys[jy], c);
            for (int k = 0; k < 3; ++k) acc[k] += c[k];
          }
        for (int k = 0; k < 3; ++k) out[k] = (acc[k] + 4) / 8;
      } else {
        for (uint32_t s = 0; s < n; ++s) {
          sample(s, x, y, c);
          for (int k = 0; k < 3; ++k) acc[k] += c[k];
        }
        for (int k = 0; k < 3; ++k) out[k] = (acc[k] + n / 2) / n;
      }
      uint8_t* dst = mem.raw(j.out_base + y * j.out_pitch + x * cb);
      if (j.rgb565) {
        const uint16_t v = pack565(out[0], out[1], out[2], j.dither, static_cast<int>(x), static_cast<int>(y));
        std::memcpy(dst, &v, 2);
      } else {
        const uint32_t v = pack8888(out[0], out[1], out[2]);
        std::memcpy(dst, &v, 4);
      }
    }
  }
  r.pixels = W * H;
  return true;
}

}  // namespace rg1::core
