#include "rtl_model/core/resolve_unit.h"

#include <cstring>
#include <utility>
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

// The reference: pixel by pixel in raster order, each plane's row found once per row; per pixel,
// the filter of docs/arithmetic.md (Supersampling). `mean[acc]` is the box filter's (acc + n/2) / n for every sum of n samples.
template <bool kRgb565, bool kQuincunx>
void resolve_pixels(const ResolveJob& j, VideoMemory& mem, const ColorTables& ct, const uint8_t* mean) {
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


// The fast path: a row at a time through planar 8-bit channels, so that the filter's sums, the
// rounding and the RGBA8888 packing are loops over arrays the compiler turns into SIMD.
// Quincunx decodes each corner row once and keeps it for the next output row, whose top corners
// it is, and sums the two corner rows per column once, so a pixel costs one centre decode and
// two column sums instead of five sample reads. The integers are the reference's.
struct Rows {
  explicit Rows(uint32_t width) : w(width), buf(size_t{width} * 3 * 4) {}
  uint16_t* chan(int slot, int k) { return &buf[(size_t{static_cast<uint32_t>(slot)} * 3 + static_cast<uint32_t>(k)) * w]; }
  uint32_t w;
  std::vector<uint16_t> buf;  // four rows of three channels
};

// A sample row's channels, added into (kAdd) or written to r, g, b.
template <bool kRgb565, bool kAdd>
void decode_row(const uint8_t* __restrict p, uint32_t w, uint16_t* __restrict r, uint16_t* __restrict g,
                uint16_t* __restrict b) {
  for (size_t x = 0; x < size_t{w}; ++x) {
    uint32_t c0, c1, c2;
    if constexpr (kRgb565) {
      // unpack565's (c·255 + 15) / 31 and (c·255 + 31) / 63 as a multiply by the rounded-up
      // reciprocal and a shift, which vectorises where the tables' lookups do not; the two are
      // the same integer for every 5- and 6-bit c (2^17 and 2^19 are the smallest exact shifts).
      uint16_t v;
      std::memcpy(&v, p + 2 * x, 2);
      // Each numerator is below 2^16, so the product's high half is a 16-bit lane multiply.
      const uint16_t n0 = static_cast<uint16_t>((v >> 11) * 255 + 15);
      const uint16_t n1 = static_cast<uint16_t>(((v >> 5) & 63u) * 255 + 31);
      const uint16_t n2 = static_cast<uint16_t>((v & 31u) * 255 + 15);
      c0 = static_cast<uint16_t>(uint32_t{n0} * 4229u >> 16) >> 1;
      c1 = static_cast<uint16_t>(uint32_t{n1} * 8322u >> 16) >> 3;
      c2 = static_cast<uint16_t>(uint32_t{n2} * 4229u >> 16) >> 1;
    } else {
      c0 = p[4 * x];
      c1 = p[4 * x + 1];
      c2 = p[4 * x + 2];
    }
    if constexpr (kAdd) {
      r[x] = static_cast<uint16_t>(r[x] + c0);
      g[x] = static_cast<uint16_t>(g[x] + c1);
      b[x] = static_cast<uint16_t>(b[x] + c2);
    } else {
      r[x] = static_cast<uint16_t>(c0);
      g[x] = static_cast<uint16_t>(c1);
      b[x] = static_cast<uint16_t>(c2);
    }
  }
}

// Writes one output row of resolved 8-bit channels in the colour format.
template <bool kRgb565>
void encode_row(const uint16_t* r, const uint16_t* g, const uint16_t* b, uint32_t w, uint32_t y, bool dither,
                const ColorTables& ct, uint8_t* dst) {
  for (size_t x = 0; x < size_t{w}; ++x) {
    if constexpr (kRgb565) {
      const uint16_t v = ct.pack565(r[x], g[x], b[x], ColorTables::row(dither, static_cast<int>(x), static_cast<int>(y)));
      std::memcpy(dst + x * 2, &v, 2);
    } else {
      const uint32_t v = pack8888(r[x], g[x], b[x]);
      std::memcpy(dst + x * 4, &v, 4);
    }
  }
}

// The box filter's (a + n/2) / n for every sum a of n samples (a <= 16·255 < 2^12), in place: a
// shift for a power of two, else docs/arithmetic.md's multiply by ceil(2^17 / n) and shift by 17,
// whose multiplier fits 16 bits for n >= 3.
void box_mean_row(uint16_t* __restrict a, size_t w, uint32_t n) {
  const uint32_t half = n / 2;
  if ((n & (n - 1)) == 0) {
    const int shift = __builtin_ctz(n);
    for (size_t x = 0; x < w; ++x) a[x] = static_cast<uint16_t>((a[x] + half) >> shift);
    return;
  }
  const uint32_t m = ((uint32_t{1} << 17) + n - 1) / n;
  for (size_t x = 0; x < w; ++x) {
    const uint16_t num = static_cast<uint16_t>(a[x] + half);
    a[x] = static_cast<uint16_t>(static_cast<uint16_t>(uint32_t{num} * m >> 16) >> 1);
  }
}

template <bool kRgb565>
void resolve_box_rows(const ResolveJob& j, VideoMemory& mem, const ColorTables& ct) {
  const uint32_t W = j.width;
  Rows rows(W);
  uint16_t* acc[3] = {rows.chan(0, 0), rows.chan(0, 1), rows.chan(0, 2)};
  for (uint32_t y = 0; y < j.height; ++y) {
    const uint32_t row = j.sample_base + y * j.sample_pitch;
    decode_row<kRgb565, false>(mem.raw(row), W, acc[0], acc[1], acc[2]);
    for (uint32_t s = 1; s < j.count; ++s) decode_row<kRgb565, true>(mem.raw(row + s * j.plane_bytes), W, acc[0], acc[1], acc[2]);
    for (auto* a : acc) box_mean_row(a, W, j.count);
    encode_row<kRgb565>(acc[0], acc[1], acc[2], W, y, j.dither, ct, mem.raw(j.out_base + y * j.out_pitch));
  }
}

template <bool kRgb565>
void resolve_quincunx_rows(const ResolveJob& j, VideoMemory& mem, const ColorTables& ct) {
  const uint32_t W = j.width, H = j.height;
  Rows rows(W);
  // Slots: 0 the centre (then the result), 1 and 2 the corner rows y and y + 1 (swapped as y
  // advances), 3 the column sums of the two.
  int top = 1, bottom = 2;
  const uint32_t corners = j.sample_base + j.plane_bytes;
  auto decode_corner = [&](int slot, uint32_t y) {
    decode_row<kRgb565, false>(mem.raw(corners + y * j.sample_pitch), W, rows.chan(slot, 0), rows.chan(slot, 1),
                               rows.chan(slot, 2));
  };
  decode_corner(top, 0);
  for (uint32_t y = 0; y < H; ++y) {
    // Corners past the last row repeat it.
    const uint32_t y1 = y + 1 < H ? y + 1 : y;
    if (y1 != y) decode_corner(bottom, y1);
    const int bot = y1 != y ? bottom : top;
    decode_row<kRgb565, false>(mem.raw(j.sample_base + y * j.sample_pitch), W, rows.chan(0, 0), rows.chan(0, 1),
                               rows.chan(0, 2));
    for (int k = 0; k < 3; ++k) {
      uint16_t* c = rows.chan(0, k);
      uint16_t* col = rows.chan(3, k);
      const uint16_t* t = rows.chan(top, k);
      const uint16_t* b = rows.chan(bot, k);
      for (size_t x = 0; x < size_t{W}; ++x) col[x] = static_cast<uint16_t>(t[x] + b[x]);
      // Corners past the last column repeat it.
      for (size_t x = 0; x + 1 < size_t{W}; ++x) c[x] = static_cast<uint16_t>((4 * c[x] + col[x] + col[x + 1] + 4) >> 3);
      c[W - 1] = static_cast<uint16_t>((4 * c[W - 1] + 2 * col[W - 1] + 4) >> 3);
    }
    encode_row<kRgb565>(rows.chan(0, 0), rows.chan(0, 1), rows.chan(0, 2), W, y, j.dither, ct,
                        mem.raw(j.out_base + y * j.out_pitch));
    std::swap(top, bottom);
    if (y1 == y) break;
  }
}

// The box filter's rounded mean of every possible sum of n samples: n*255 + 1 divisions for the
// frame instead of three a pixel.
std::vector<uint8_t> box_means(uint32_t n) {
  std::vector<uint8_t> mean(size_t{255} * n + 1);
  for (uint32_t acc = 0; acc < mean.size(); ++acc) mean[acc] = static_cast<uint8_t>((acc + n / 2) / n);
  return mean;
}

}  // namespace

bool ResolveUnitCore::resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) {
  r = ResolveResult{};
  if (resolve_job_error(j, mem)) return false;
  if (j.width == 0 || j.height == 0) return true;  // nothing to do, and the count is unchecked
  const ColorTables& ct = color_tables();
  if (j.mode == AaMode::Quincunx) {
    j.rgb565 ? resolve_quincunx_rows<true>(j, mem, ct) : resolve_quincunx_rows<false>(j, mem, ct);
  } else {
    j.rgb565 ? resolve_box_rows<true>(j, mem, ct) : resolve_box_rows<false>(j, mem, ct);
  }
  r.pixels = j.width * j.height;
  return true;
}

bool ResolveUnitReference::resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) {
  r = ResolveResult{};
  if (resolve_job_error(j, mem)) return false;
  if (j.width == 0 || j.height == 0) return true;
  const ColorTables& ct = color_tables();
  const bool quincunx = j.mode == AaMode::Quincunx;
  const std::vector<uint8_t> mean = quincunx ? std::vector<uint8_t>{} : box_means(j.count);
  if (j.rgb565) {
    quincunx ? resolve_pixels<true, true>(j, mem, ct, mean.data()) : resolve_pixels<true, false>(j, mem, ct, mean.data());
  } else {
    quincunx ? resolve_pixels<false, true>(j, mem, ct, mean.data()) : resolve_pixels<false, false>(j, mem, ct, mean.data());
  }
  r.pixels = j.width * j.height;
  return true;
}

}  // namespace rg1::core
